# The command line's logic, unit-tested without DDS: what `cinefleet alarm` waits for, which processes a
# host runs and in which layout, how settings are routed.
add_library(cf_cli_logic STATIC src/alarm_confirmation.cpp src/host_layout.cpp src/run_settings.cpp)
target_include_directories(cf_cli_logic PUBLIC src)
target_compile_options(cf_cli_logic PRIVATE ${CF_WARNINGS})
target_link_libraries(cf_cli_logic PUBLIC cf_common yaml-cpp)
cf_add_test(cli_tests tests/alarm_confirmation_test.cpp tests/host_layout_test.cpp)
target_link_libraries(cli_tests PRIVATE cf_cli_logic)

add_executable(cinefleet src/main.cpp src/run_command.cpp src/process_group.cpp src/dds_tools.cpp src/alarm_command.cpp src/cli_participant.cpp src/dds_json.cpp src/import_command.cpp
  src/record_command.cpp src/replay_command.cpp)
target_compile_options(cinefleet PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet PRIVATE cf_cli_logic cf_common cf_components cf_recorder_logic nlohmann_json::nlohmann_json)
# `cinefleet run` starts these; build them with it.
add_dependencies(cinefleet cinefleet-report cinefleet-host cinefleet-simulator cinefleet-mission-controller cinefleet-ual cinefleet-shot-executor cinefleet-scheduler
  cinefleet-target-tracker cinefleet-event-detector cinefleet-visual-detector cinefleet-collision-avoidance cinefleet-discovery-server
  cinefleet-dashboard)
