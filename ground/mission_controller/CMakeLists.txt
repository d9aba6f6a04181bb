cf_add_component(mission_controller EXE mission-controller
  LOGIC src/mission_controller.cpp src/flown_plans.cpp
  ADAPTER src/main.cpp src/mission_controller_component.cpp
  TESTS tests/mission_controller_test.cpp
  LOGIC_LIBS cf_planner nlohmann_json::nlohmann_json)
