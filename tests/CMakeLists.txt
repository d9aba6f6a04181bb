# Multi-process tests: real component processes over real DDS on loopback, a unique domain per test.
add_executable(integration_tests integration/avoidance_test.cpp integration/run_mission_test.cpp integration/cli_test.cpp integration/paper_missions_test.cpp
  integration/vision_test.cpp integration/contingency_test.cpp integration/multi_host_test.cpp
  integration/event_delivery_test.cpp integration/ground_restart_test.cpp integration/security_test.cpp)
target_compile_options(integration_tests PRIVATE ${CF_WARNINGS})
target_link_libraries(integration_tests PRIVATE GTest::gtest_main cf_test_support cf_components nlohmann_json::nlohmann_json)
add_dependencies(integration_tests cinefleet)
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30
                     TEST_FILTER "-*EightConverging*:Missions/PaperMission.*:VisionAgainstGps.*:MultiHost.*:Security.*"
                     PROPERTIES LABELS integration TIMEOUT 240)
# The paper's missions (regatta renders and searches camera images) and the vision test never run beside
# each other: two camera pipelines on 2 cores once kept regatta's boats in the central third only 79 %
# of the time (100 % alone).
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 TEST_FILTER "Missions/PaperMission.*:VisionAgainstGps.*"
                     PROPERTIES LABELS integration TIMEOUT 240 RESOURCE_LOCK camera_pipelines)
# Eight drones are 42 processes that take both cores: alone, so neither they nor the test beside them
# run on a starved machine (a 2-drone scenario beside them once started its shots 3.7 s apart).
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 TEST_FILTER "*EightConverging*"
                     PROPERTIES LABELS integration TIMEOUT 240 RUN_SERIAL TRUE)

# DDS Security runs: 16 processes that each authenticate with every other (DH-2048 per pair) and then
# encrypt everything, and rogues beside them, took both cores: beside them other runs started late (load
# average 20; five fault tests and three missions failed on timing). Alone.
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 TEST_FILTER "Security.*"
                     PROPERTIES LABELS integration TIMEOUT 240 RUN_SERIAL TRUE)

# Several hosts in network namespaces: real-time runs (the emulated link's delays are real time) of 14
# processes, skipped where namespaces cannot be made. They hold the camera lock too: beside one, regatta's
# boats were in the central third 90 % of the time (bar 95 %, 100 % alone).
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 TEST_FILTER "MultiHost.*"
                     PROPERTIES LABELS integration TIMEOUT 400 RESOURCE_LOCK camera_pipelines)

# A participant that tries to read and inject, for the DDS Security tests.
add_executable(cinefleet-rogue tools/rogue/rogue_participant.cpp)
target_compile_options(cinefleet-rogue PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-rogue PRIVATE cf_components CLI11::CLI11 nlohmann_json::nlohmann_json)
add_dependencies(integration_tests cinefleet-rogue)
# The latency cost of DDS Security (docs/security.md), run by hand.
add_executable(cinefleet-security-bench bench/security_latency_bench.cpp)
target_compile_options(cinefleet-security-bench PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-security-bench PRIVATE cf_components CLI11::CLI11)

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

# The link emulator (multi-host tests, issue 7): a test tool, tested on its own.
add_library(cf_link_emulator_logic STATIC tools/link_emulator/link_model.cpp tools/link_emulator/ipv4_router.cpp)
target_compile_options(cf_link_emulator_logic PRIVATE ${CF_WARNINGS})
add_executable(cinefleet-link-emulator tools/link_emulator/main.cpp)
target_compile_options(cinefleet-link-emulator PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-link-emulator PRIVATE cf_link_emulator_logic CLI11::CLI11)
cf_add_test(link_emulator_tests tools/link_emulator/link_emulator_test.cpp)
target_link_libraries(link_emulator_tests PRIVATE cf_link_emulator_logic)
add_executable(cinefleet-udp-probe tools/link_emulator/udp_probe.cpp)
target_compile_options(cinefleet-udp-probe PRIVATE ${CF_WARNINGS})
add_test(NAME LinkEmulator.BetweenTwoNetworkNamespaces
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/link_emulator/netns_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(LinkEmulator.BetweenTwoNetworkNamespaces PROPERTIES SKIP_RETURN_CODE 77 LABELS integration
                     TIMEOUT 120)
