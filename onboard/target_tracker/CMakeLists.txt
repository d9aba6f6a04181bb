cf_add_component(target_tracker EXE target-tracker
  LOGIC src/target_filter.cpp
  ADAPTER src/target_tracker_component.cpp src/component_spec.cpp
  MAIN src/main.cpp
  TESTS tests/target_filter_test.cpp)
