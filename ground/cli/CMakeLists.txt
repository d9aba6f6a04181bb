add_executable(cinefleet src/main.cpp src/run_command.cpp src/process_group.cpp src/dds_tools.cpp src/dds_json.cpp src/run_settings.cpp src/host_layout.cpp src/import_command.cpp)
target_compile_options(cinefleet PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet PRIVATE cf_report cf_components nlohmann_json::nlohmann_json)
# `cinefleet run` starts these; build them with it.
add_dependencies(cinefleet cinefleet-simulator cinefleet-mission-controller cinefleet-ual cinefleet-shot-executor cinefleet-scheduler
  cinefleet-target-tracker cinefleet-event-detector cinefleet-visual-detector cinefleet-collision-avoidance cinefleet-discovery-server)
