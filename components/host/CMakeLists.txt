# cinefleet-host: components hosted together (ADR 0010); it links every component's adapter.
add_executable(cinefleet-host main.cpp)
target_compile_options(cinefleet-host PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-host PRIVATE cf_mission_controller_component cf_event_detector_component
  cf_simulator_component cf_ual_component cf_target_tracker_component cf_shot_executor_component
  cf_scheduler_component cf_collision_avoidance_component cf_visual_detector_component)
