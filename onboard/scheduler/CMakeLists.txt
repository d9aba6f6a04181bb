cf_add_component(scheduler EXE scheduler
  LOGIC src/scheduler.cpp
  ADAPTER src/main.cpp src/scheduler_component.cpp
  TESTS tests/scheduler_test.cpp)
