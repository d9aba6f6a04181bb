add_subdirectory(simulator)
add_subdirectory(ual)
add_subdirectory(shot_executor)
