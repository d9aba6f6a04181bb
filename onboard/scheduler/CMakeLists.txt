add_library(cf_scheduler_logic STATIC src/scheduler.cpp)
target_include_directories(cf_scheduler_logic PUBLIC include)
target_compile_options(cf_scheduler_logic PRIVATE ${CF_WARNINGS})
target_link_libraries(cf_scheduler_logic PUBLIC cf_common)

add_executable(cinefleet-scheduler src/main.cpp src/scheduler_component.cpp)
target_compile_options(cinefleet-scheduler PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-scheduler PRIVATE cf_scheduler_logic cf_components)
cf_embed_text(cinefleet-scheduler scheduler_defaults ${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml)

cf_add_test(scheduler_tests tests/scheduler_test.cpp)
target_link_libraries(scheduler_tests PRIVATE cf_scheduler_logic)
