cf_add_component(visual_detector EXE visual-detector
  LOGIC src/blob_detector.cpp
  ADAPTER src/visual_detector_component.cpp src/component_spec.cpp
  MAIN src/main.cpp
  TESTS tests/blob_detector_test.cpp
  LOGIC_LIBS cf_opencv)
