add_subdirectory(simulator)
add_subdirectory(ual)
add_subdirectory(shot_executor)
add_subdirectory(scheduler)
