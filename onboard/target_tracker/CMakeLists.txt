cf_add_component(target_tracker EXE target-tracker
  LOGIC src/target_filter.cpp
  ADAPTER src/main.cpp src/target_tracker_component.cpp
  TESTS tests/target_filter_test.cpp)
