add_library(cf_report STATIC src/truth.cpp src/metrics.cpp src/conflicts.cpp src/report.cpp src/picture.cpp)
target_include_directories(cf_report PUBLIC include)
target_compile_options(cf_report PRIVATE ${CF_WARNINGS} -Wno-conversion)
target_link_libraries(cf_report PUBLIC cf_common nlohmann_json::nlohmann_json PRIVATE cf_opencv)

cf_add_test(report_tests tests/report_test.cpp)
target_link_libraries(report_tests PRIVATE cf_report)

# The adapter: the report's inputs from a run's folder, or decoded from a recording (cf_components' raw
# samples, cf_mcap).
add_executable(cinefleet-report src/main.cpp src/recording_input.cpp)
target_compile_options(cinefleet-report PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-report PRIVATE cf_report cf_components cf_mcap CLI11::CLI11)
