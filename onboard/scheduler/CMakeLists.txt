cf_add_component(scheduler EXE scheduler
  LOGIC src/scheduler.cpp src/landing_site.cpp src/contingency_monitor.cpp
  ADAPTER src/scheduler_component.cpp src/component_spec.cpp
  MAIN src/main.cpp
  TESTS tests/scheduler_test.cpp tests/landing_site_test.cpp tests/contingency_test.cpp tests/restart_test.cpp
  LOGIC_LIBS cf_path_planning)
