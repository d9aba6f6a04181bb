cf_add_component(mission_controller EXE mission-controller
  LOGIC src/mission_controller.cpp src/flown_plans.cpp src/conflict_log.cpp src/hand_log.cpp src/take_out.cpp
  ADAPTER src/mission_controller_component.cpp src/component_spec.cpp
  MAIN src/main.cpp
  TESTS tests/mission_controller_test.cpp tests/conflict_log_test.cpp tests/hand_log_test.cpp
  LOGIC_LIBS cf_planner nlohmann_json::nlohmann_json)
