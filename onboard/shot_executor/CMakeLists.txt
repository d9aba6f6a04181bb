add_library(cf_shot_executor_logic STATIC src/trailer_reference.cpp src/controllers.cpp src/behaviours.cpp src/shot_executor.cpp)
target_include_directories(cf_shot_executor_logic PUBLIC include)
target_compile_options(cf_shot_executor_logic PRIVATE ${CF_WARNINGS})
target_link_libraries(cf_shot_executor_logic PUBLIC cf_common)

add_executable(cinefleet-shot-executor src/main.cpp src/shot_executor_component.cpp)
target_compile_options(cinefleet-shot-executor PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-shot-executor PRIVATE cf_shot_executor_logic cf_components)
cf_embed_text(cinefleet-shot-executor shot_executor_defaults ${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml)

cf_add_test(shot_executor_tests tests/trailer_test.cpp tests/controllers_test.cpp tests/shot_closed_loop_test.cpp)
target_link_libraries(shot_executor_tests PRIVATE cf_shot_executor_logic)
