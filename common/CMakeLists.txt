add_library(cf_common STATIC
  src/config.cpp src/geodesy.cpp src/clock.cpp src/geometry.cpp src/log.cpp
  # the mission format: its model, loader and rules, the XML and KML imports, the plan
  src/mission/mission.cpp src/mission/plan.cpp src/mission/mission_loader.cpp src/mission/mission_rules.cpp
  src/mission/yaml_reader.cpp src/mission/kml_map.cpp src/mission/mission_xml_import.cpp src/mission/vehicle_timing.cpp
  # shot geometry: rails, the trailer, target motion, the camera
  src/shots/rail.cpp src/shots/shot_geometry.cpp src/shots/trailer_reference.cpp src/shots/target_motion.cpp
  src/shots/camera_model.cpp)
target_include_directories(cf_common PUBLIC include)
target_compile_options(cf_common PRIVATE ${CF_WARNINGS})
target_link_libraries(cf_common PUBLIC Eigen3::Eigen yaml-cpp spdlog::spdlog ${GeographicLib_LIBRARIES} PRIVATE tinyxml2::tinyxml2 nlohmann_json::nlohmann_json)
target_include_directories(cf_common SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})
set_target_properties(cf_common PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Path planning is its own library: only the planners need FCL.
add_library(cf_path_planning STATIC src/planning/path_planner.cpp src/planning/transit_3d.cpp src/planning/transit.cpp)
target_include_directories(cf_path_planning PUBLIC include)
target_include_directories(cf_path_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_compile_options(cf_path_planning PRIVATE ${CF_WARNINGS})
target_link_libraries(cf_path_planning PUBLIC cf_common PRIVATE fcl ${CF_OMPL_LIBRARY})
set_target_properties(cf_path_planning PROPERTIES POSITION_INDEPENDENT_CODE ON)

# MAVLink 2 framing: no DDS, no mission; the vehicle layer's and the simulator's MAVLink ends.
add_library(cf_mavlink STATIC src/mavlink/crc.cpp src/mavlink/message_table.cpp src/mavlink/frame.cpp
            src/mavlink/signing.cpp src/mavlink/ned.cpp src/mavlink/payload.cpp src/mavlink/message.cpp
            src/mavlink/link.cpp src/mavlink/autopilot_modes.cpp)
target_include_directories(cf_mavlink PUBLIC include)
target_link_libraries(cf_mavlink PUBLIC Eigen3::Eigen PRIVATE cf_common OpenSSL::Crypto)
target_compile_options(cf_mavlink PRIVATE ${CF_WARNINGS})
set_target_properties(cf_mavlink PROPERTIES POSITION_INDEPENDENT_CODE ON)
cf_add_test(mavlink_tests tests/mavlink_frame_test.cpp tests/mavlink_ned_test.cpp tests/mavlink_payload_test.cpp)
target_link_libraries(mavlink_tests PRIVATE cf_mavlink)
# The parser's random-input test, the codec's sources compiled into it under ASan and UBSan.
cf_add_test(mavlink_fuzz_tests tests/mavlink_fuzz_test.cpp src/mavlink/crc.cpp src/mavlink/message_table.cpp
            src/mavlink/frame.cpp src/mavlink/signing.cpp)
target_include_directories(mavlink_fuzz_tests PRIVATE include)
target_compile_options(mavlink_fuzz_tests PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all
                                                  -fno-omit-frame-pointer)
target_link_options(mavlink_fuzz_tests PRIVATE -fsanitize=address,undefined)
target_link_libraries(mavlink_fuzz_tests PRIVATE OpenSSL::Crypto)

# MCAP recordings: no DDS; the recorder, replay, info and the report from a recording use it.
add_library(cf_mcap STATIC src/mcap/mcap_records.cpp src/mcap/mcap_writer.cpp src/mcap/mcap_reader.cpp)
target_include_directories(cf_mcap PUBLIC include)
target_link_libraries(cf_mcap PRIVATE zstd::libzstd_shared ZLIB::ZLIB)
target_compile_options(cf_mcap PRIVATE ${CF_WARNINGS})
set_target_properties(cf_mcap PROPERTIES POSITION_INDEPENDENT_CODE ON)
cf_add_test(mcap_tests tests/mcap_test.cpp)
target_link_libraries(mcap_tests PRIVATE cf_mcap)

cf_add_test(common_tests tests/geometry_test.cpp tests/geodesy_test.cpp tests/config_test.cpp tests/rail_test.cpp
  tests/shot_geometry_test.cpp tests/trailer_test.cpp tests/curved_rt_test.cpp tests/target_motion_test.cpp tests/camera_model_test.cpp tests/kml_map_test.cpp tests/mission_xml_import_test.cpp tests/mission_loader_test.cpp tests/mission_format_doc_test.cpp tests/clock_test.cpp
  tests/log_test.cpp)
target_link_libraries(common_tests PRIVATE cf_common)
target_compile_definitions(common_tests PRIVATE CF_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures"
                                                 CF_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs" CF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

cf_add_test(path_planner_tests tests/path_planner_test.cpp tests/transit_3d_test.cpp)
target_link_libraries(path_planner_tests PRIVATE cf_path_planning)
