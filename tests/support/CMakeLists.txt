add_library(cf_test_support STATIC src/support.cpp src/emulated_network.cpp src/background_mission.cpp src/npm_peer.cpp)
target_include_directories(cf_test_support PUBLIC include)
target_compile_options(cf_test_support PRIVATE ${CF_WARNINGS})
target_compile_definitions(cf_test_support PUBLIC CF_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  CF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(cf_test_support PUBLIC GTest::gtest)
