add_subdirectory(planner)
add_subdirectory(report)
add_subdirectory(mission_controller)
add_subdirectory(cli)
