# The recorder's logic, without DDS: samples into an MCAP recording with their schemas and the
# channels Foxglove draws; what a recording holds. `cinefleet record` and `cinefleet info` are its adapters.
add_library(cf_recorder_logic STATIC src/recording.cpp src/recording_info.cpp src/replay_selection.cpp)
target_include_directories(cf_recorder_logic PUBLIC include)
target_compile_options(cf_recorder_logic PRIVATE ${CF_WARNINGS})
target_link_libraries(cf_recorder_logic PUBLIC cf_common cf_mcap PRIVATE nlohmann_json::nlohmann_json)
cf_add_test(recorder_tests tests/recording_test.cpp tests/replay_selection_test.cpp)
target_link_libraries(recorder_tests PRIVATE cf_recorder_logic nlohmann_json::nlohmann_json)
