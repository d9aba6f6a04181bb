cf_add_component(shot_executor EXE shot-executor
  LOGIC src/controllers.cpp src/behaviours.cpp src/shot_executor.cpp src/manual_gimbal.cpp
  ADAPTER src/shot_executor_component.cpp src/component_spec.cpp
  MAIN src/main.cpp
  TESTS tests/controllers_test.cpp tests/shot_closed_loop_test.cpp tests/avoidance_test.cpp tests/take_off_test.cpp
    tests/manual_gimbal_test.cpp tests/closed_loop.cpp)
