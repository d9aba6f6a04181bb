# Multi-process tests: real component processes over real DDS on loopback, a unique domain per test.
add_executable(integration_tests integration/avoidance_test.cpp integration/run_mission_test.cpp integration/cli_test.cpp integration/paper_missions_test.cpp
  integration/vision_test.cpp integration/contingency_test.cpp)
target_compile_options(integration_tests PRIVATE ${CF_WARNINGS})
target_link_libraries(integration_tests PRIVATE GTest::gtest_main cf_test_support nlohmann_json::nlohmann_json)
add_dependencies(integration_tests cinefleet)
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS integration TIMEOUT 240)

# Benchmarks: built with the tests, run by hand (docs/benchmarks.md), never timed in ctest.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(executor_bench bench/executor_bench.cpp)
  target_compile_options(executor_bench PRIVATE ${CF_WARNINGS})
  target_link_libraries(executor_bench PRIVATE cf_shot_executor_logic cf_target_tracker_logic benchmark::benchmark)
  add_executable(planner_bench bench/planner_bench.cpp)
  target_compile_options(planner_bench PRIVATE ${CF_WARNINGS})
  target_include_directories(planner_bench PRIVATE ${PROJECT_SOURCE_DIR}/ground/planner/tests)
  target_link_libraries(planner_bench PRIVATE cf_planner benchmark::benchmark)
  add_executable(avoidance_bench bench/avoidance_bench.cpp)
  target_compile_options(avoidance_bench PRIVATE ${CF_WARNINGS})
  target_link_libraries(avoidance_bench PRIVATE cf_collision_avoidance_logic benchmark::benchmark)
endif()
