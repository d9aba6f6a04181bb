add_library(cf_planner STATIC src/planner.cpp src/assignment.cpp src/replan.cpp src/conflict_check.cpp src/conflict_resolution.cpp
  src/plan_json.cpp)
target_include_directories(cf_planner PUBLIC include)
target_compile_options(cf_planner PRIVATE ${CF_WARNINGS})
target_link_libraries(cf_planner PUBLIC cf_common nlohmann_json::nlohmann_json PRIVATE cf_path_planning)

cf_add_test(planner_tests tests/planner_test.cpp tests/replan_test.cpp tests/conflict_check_test.cpp)
target_link_libraries(planner_tests PRIVATE cf_planner)
target_compile_definitions(planner_tests PRIVATE CF_MULTIDRONE_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures/multidrone/missions")
