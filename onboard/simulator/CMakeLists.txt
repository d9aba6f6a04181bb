cf_add_component(simulator EXE simulator
  LOGIC src/multirotor.cpp src/gimbal.cpp src/targets.cpp src/world.cpp src/truth_recorder.cpp src/camera_renderer.cpp
        src/mavlink_vehicle_server.cpp src/gimbal_manager.cpp
  ADAPTER src/simulator_component.cpp src/component_spec.cpp
  MAIN src/main.cpp
  TESTS tests/multirotor_test.cpp tests/gimbal_test.cpp tests/targets_test.cpp tests/world_test.cpp tests/camera_renderer_test.cpp
        tests/gimbal_manager_test.cpp
  LOGIC_LIBS cf_opencv cf_mavlink)
