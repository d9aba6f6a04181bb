cf_add_component(event_detector EXE event-detector
  LOGIC src/event_detector.cpp
  ADAPTER src/event_detector_component.cpp src/component_spec.cpp
  MAIN src/main.cpp
  TESTS tests/event_detector_test.cpp)
