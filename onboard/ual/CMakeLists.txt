add_library(cf_ual_logic STATIC src/vehicle.cpp)
target_include_directories(cf_ual_logic PUBLIC include)
target_compile_options(cf_ual_logic PRIVATE ${CF_WARNINGS})
target_link_libraries(cf_ual_logic PUBLIC cf_common)

add_executable(cinefleet-ual src/main.cpp src/ual_component.cpp)
target_compile_options(cinefleet-ual PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-ual PRIVATE cf_ual_logic cf_components)
cf_embed_text(cinefleet-ual ual_defaults ${CMAKE_CURRENT_SOURCE_DIR}/config/default.yaml)

cf_add_test(ual_tests tests/vehicle_test.cpp)
target_link_libraries(ual_tests PRIVATE cf_ual_logic)
