cf_add_component(ual EXE ual
  LOGIC src/vehicle.cpp src/radio_impairment.cpp src/mavlink_vehicle.cpp src/mavlink/command_sender.cpp
        src/mavlink/telemetry.cpp src/mavlink/fence_upload.cpp src/mavlink/arming_readiness.cpp src/mavlink/drag_compensation.cpp src/mavlink/estimate_disagreement.cpp
        src/mavlink/px4_events.cpp
        src/mavlink_payload.cpp
  LOGIC_LIBS cf_mavlink nlohmann_json::nlohmann_json LibLZMA::LibLZMA
  ADAPTER src/ual_component.cpp src/mavlink_settings.cpp src/timing_settings.cpp src/component_spec.cpp
  MAIN src/main.cpp
  TESTS tests/vehicle_test.cpp tests/radio_impairment_test.cpp
        tests/mavlink_backend_test.cpp tests/mavlink_readiness_test.cpp tests/px4_events_test.cpp
        tests/estimate_disagreement_test.cpp)
