# What `cinefleet alarm` waits for: pure logic, unit-tested (no DDS).
add_library(cf_cli_logic STATIC src/alarm_confirmation.cpp)
target_include_directories(cf_cli_logic PUBLIC src)
target_compile_options(cf_cli_logic PRIVATE ${CF_WARNINGS})
cf_add_test(cli_tests tests/alarm_confirmation_test.cpp)
target_link_libraries(cli_tests PRIVATE cf_cli_logic)

add_executable(cinefleet src/main.cpp src/run_command.cpp src/process_group.cpp src/dds_tools.cpp src/alarm_command.cpp src/cli_participant.cpp src/dds_json.cpp src/run_settings.cpp src/host_layout.cpp src/import_command.cpp)
target_compile_options(cinefleet PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet PRIVATE cf_cli_logic cf_common cf_components nlohmann_json::nlohmann_json)
# `cinefleet run` starts these; build them with it.
add_dependencies(cinefleet cinefleet-report cinefleet-simulator cinefleet-mission-controller cinefleet-ual cinefleet-shot-executor cinefleet-scheduler
  cinefleet-target-tracker cinefleet-event-detector cinefleet-visual-detector cinefleet-collision-avoidance cinefleet-discovery-server)
