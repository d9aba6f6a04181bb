# Multi-process tests: real component processes over real DDS on loopback, a unique domain per test.
add_executable(integration_tests integration/run_mission_test.cpp integration/cli_test.cpp integration/paper_missions_test.cpp)
target_compile_options(integration_tests PRIVATE ${CF_WARNINGS})
target_link_libraries(integration_tests PRIVATE GTest::gtest_main cf_test_support nlohmann_json::nlohmann_json)
add_dependencies(integration_tests cinefleet)
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS integration TIMEOUT 240)
