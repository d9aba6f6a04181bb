add_library(cf_simulator_logic STATIC src/multirotor.cpp src/gimbal.cpp src/targets.cpp src/world.cpp src/truth_recorder.cpp)
target_include_directories(cf_simulator_logic PUBLIC include)
target_compile_options(cf_simulator_logic PRIVATE ${CF_WARNINGS})
target_link_libraries(cf_simulator_logic PUBLIC cf_common)

add_executable(cinefleet-simulator src/main.cpp src/simulator_component.cpp)
target_compile_options(cinefleet-simulator PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-simulator PRIVATE cf_simulator_logic cf_components)
cf_embed_text(cinefleet-simulator simulator_defaults ${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml)

cf_add_test(simulator_tests tests/multirotor_test.cpp tests/gimbal_test.cpp tests/targets_test.cpp)
target_link_libraries(simulator_tests PRIVATE cf_simulator_logic)
