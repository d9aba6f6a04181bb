cf_add_component(event_detector EXE event-detector
  LOGIC src/event_detector.cpp
  ADAPTER src/main.cpp src/event_detector_component.cpp
  TESTS tests/event_detector_test.cpp)
