add_library(cf_test_support STATIC src/support.cpp src/emulated_network.cpp src/background_mission.cpp src/npm_peer.cpp)
target_include_directories(cf_test_support PUBLIC include)
target_compile_options(cf_test_support PRIVATE ${CF_WARNINGS})
target_compile_definitions(cf_test_support PUBLIC CF_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  CF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(cf_test_support PUBLIC GTest::gtest)

# The real autopilot firmware (ArduPilot and PX4 SITL) for tests, judged ready as the vehicle layer judges.
add_library(cf_test_firmware STATIC src/firmware.cpp)
target_include_directories(cf_test_firmware PUBLIC include)
target_compile_options(cf_test_firmware PRIVATE ${CF_WARNINGS})
set(CF_FIRMWARE_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "where ardupilot/arducopter and px4/bin/px4 are")
target_compile_definitions(cf_test_firmware PRIVATE CF_FIRMWARE_DIR="${CF_FIRMWARE_DIR}")
target_link_libraries(cf_test_firmware PUBLIC cf_test_support PRIVATE cf_ual_logic cf_mavlink)
