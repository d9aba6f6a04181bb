# Multi-process tests: real component processes over real DDS on loopback, a unique domain per test.
add_executable(integration_tests integration/avoidance_test.cpp integration/run_mission_test.cpp integration/cli_test.cpp integration/paper_missions_test.cpp
  integration/vision_test.cpp integration/contingency_test.cpp integration/multi_host_test.cpp
  integration/event_delivery_test.cpp integration/ground_restart_test.cpp integration/security_test.cpp
  integration/interop_test.cpp integration/wire_fuzz_test.cpp integration/component_host_test.cpp
  integration/bends_scene_test.cpp integration/mavlink_backend_test.cpp integration/mavlink_faults_test.cpp
  integration/recording_test.cpp integration/dashboard_http_test.cpp)
target_compile_options(integration_tests PRIVATE ${CF_WARNINGS})
target_link_libraries(integration_tests PRIVATE GTest::gtest_main cf_test_support cf_components nlohmann_json::nlohmann_json
                      PkgConfig::HTTPLIB)
add_dependencies(integration_tests cinefleet)
# ctest runs 2 tests per core (deploy/test.sh: -j 2*nproc): a slot is half a core. A mission test waits on
# mission time far more than it computes (CPU over wall, each test alone on the 2-core VM: contingencies
# 0.11-0.56 cores, the several-host runs 0.10, the avoidance pairs 0.34-0.64, parkour and rowing 0.26), so
# each takes one slot; a test that needs more declares it (PROCESSORS, in slots), from the same
# measurement (docs/testing.md has the table).
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES
                     TEST_FILTER "-*EightConverging*:*FourCornersSwap:Missions/PaperMission.*/regatta:VisionAgainstGps.*:Xml/OriginalMission.*/mission05:EveryShotType.*:BendsScene.*:MultiHost.*:Security.*:*MavlinkBackend.*:Recording.*"
                     PROPERTIES LABELS integration TIMEOUT 240)
# COST orders ctest's start (a clone has no timings of earlier runs): regatta, which takes the machine,
# first, while it is empty anyway (last, it would wait for every slot to drain and leave three idle); then
# the other missions that film (every shot type, mission 05) and the longest (the several-host runs, 74
# and 120 s); then those of two slots.
# Regatta films with vision: camera images rendered and searched (1.50 cores alone). It takes the machine
# (4 slots): beside another camera pipeline its boats were once in the central third 79 % of the time,
# beside a several-host run 90 % (bar 95 %, 100 % alone).
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES TEST_FILTER "Missions/PaperMission.*/regatta"
                     PROPERTIES LABELS integration TIMEOUT 240 PROCESSORS 4 COST 20000)
# The recording test loads the host itself (two busy loops beside the recorded run: the recorder must keep
# every sample all the same); it takes the machine, so that its load is the only one and falls on no
# other test's figures.
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES TEST_FILTER "Recording.*"
                     PROPERTIES LABELS integration TIMEOUT 240 PROCESSORS 4 COST 900)
# Every shot type is held to the controllers' bar (0.3 m, 1 deg RMS) at 4x real time, where each wall
# millisecond a control tick waits for the CPU is four of mission time. In the single layout it needs
# 0.12 cores alone (worst shot 0.13 m / 0.15 deg) and kept the bar even beside regatta and mission 05 (3.2
# cores of demand on 2) at 8x (worst 0.25 m / 0.29 deg): a slot. (In the per-drone layout, beside another
# mission on CI's 2 cores, the orbit and flyby were once 43 and 51 deg off at worst.) A miss lists the
# components whose timer ticks came late.
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES TEST_FILTER "EveryShotType.*"
                     PROPERTIES LABELS integration TIMEOUT 240 COST 10000)
# The bends scene flew a 1 s give-way the plan had not foreseen (two drones between shots, 14 m apart) in
# each of three runs beside a firmware test, in none of three alone or beside a busy core: not yet
# understood, so it runs alone.
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES TEST_FILTER "BendsScene.*"
                     PROPERTIES LABELS integration TIMEOUT 240 RUN_SERIAL TRUE)
# Mission 05 tracks its target visually (1.72 cores alone at 8x) but is held to completion only (every shot
# done, every drone landed), which it kept beside regatta and every shot type: a core.
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES TEST_FILTER "Xml/OriginalMission.*/mission05"
                     PROPERTIES LABELS integration TIMEOUT 240 PROCESSORS 2 COST 10000)
# The vision test (one camera pipeline, 0.70 cores), the eight- and four-drone avoidance runs (0.86-0.89
# and 0.62-0.64 cores) and the DDS Security runs (0.34-0.35 on average, but every participant's
# DH-2048 handshake with every other comes in one burst at start-up) take a core each.
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES TEST_FILTER "VisionAgainstGps.*:*EightConverging*:*FourCornersSwap:Security.*"
                     PROPERTIES LABELS integration TIMEOUT 240 PROCESSORS 2 COST 500)
# Parkour through MAVLink with each dialect beside the same mission on the simulator backend, at 2x (65 s):
# the two flights' footage is compared, so both fly at once under the same load (0.2-0.4 cores each).
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES TEST_FILTER "*MavlinkBackend.*"
                     PROPERTIES LABELS integration TIMEOUT 240 PROCESSORS 2 COST 5000)
# Several hosts in network namespaces: real-time runs (the emulated link's delays are real time), 0.10
# cores; skipped where namespaces cannot be made.
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES TEST_FILTER "MultiHost.*"
                     PROPERTIES LABELS integration TIMEOUT 400 COST 1000)

# The real autopilot firmware (ArduPilot and PX4 SITL from CF_FIRMWARE_DIR): whole missions at real time
# (the faults at 2x), a SITL vehicle per drone; skipped, saying why, where the firmware is not there.
# Each holds its vehicles' SITL instances (lock files) and takes 0.3-0.45 cores alone. Four at once (eight
# SITL vehicles and four drone stacks at real time) flew ArduPilot's final orbit of parkour 0.64 m and
# 2.7 deg off (0.03 m, 0.1 deg alone); a core each, two at a time, made the suite 1042 s. So two at a
# time, a slot each: two resource locks, each a queue of about 540 s (their lengths measured).
add_executable(firmware_tests firmware/firmware_mission_test.cpp firmware/firmware_fault_test.cpp firmware/firmware_run.cpp)
target_compile_options(firmware_tests PRIVATE ${CF_WARNINGS})
target_link_libraries(firmware_tests PRIVATE GTest::gtest_main cf_test_firmware cf_common nlohmann_json::nlohmann_json)
target_compile_definitions(firmware_tests PRIVATE CF_NPM_PEERS_DIR="${CMAKE_BINARY_DIR}/npm-peers")
add_dependencies(firmware_tests cinefleet)
set(CF_FIRMWARE_QUEUE_A "Firmware/FirmwareMission.*/ardupilot_demo:Firmware/FirmwareMission.*/px4_parkour:FirmwareFaults.APreArm*:Firmware/FirmwareLinkCut.*/px4:Firmware/FirmwareBatteryFailsafe.*/px4:Firmware/FirmwareFence.*/px4:FirmwareFaults.APx4PreArm*")
gtest_discover_tests(firmware_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES TEST_FILTER "${CF_FIRMWARE_QUEUE_A}"
                     PROPERTIES LABELS "firmware" TIMEOUT 400 RESOURCE_LOCK firmware_a COST 15000)
gtest_discover_tests(firmware_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES TEST_FILTER "-${CF_FIRMWARE_QUEUE_A}:FirmwareMixedFleet.*"
                     PROPERTIES LABELS "firmware" TIMEOUT 400 RESOURCE_LOCK firmware_b COST 15000)
# Four vehicles at once (two of each firmware): alone.
gtest_discover_tests(firmware_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES TEST_FILTER "FirmwareMixedFleet.*"
                     PROPERTIES LABELS "firmware" TIMEOUT 400 RUN_SERIAL TRUE COST 20000)

# A participant that tries to read and inject, for the DDS Security tests.
add_executable(cinefleet-rogue tools/rogue/rogue_participant.cpp)
target_compile_options(cinefleet-rogue PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-rogue PRIVATE cf_components CLI11::CLI11 nlohmann_json::nlohmann_json)
add_dependencies(integration_tests cinefleet-rogue)
# A foreign participant that writes bad bytes on every topic (the wire fuzz test).
add_executable(cinefleet-wire-fuzzer tools/fuzz/wire_fuzzer.cpp)
target_compile_options(cinefleet-wire-fuzzer PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-wire-fuzzer PRIVATE cf_components CLI11::CLI11 nlohmann_json::nlohmann_json)
add_dependencies(integration_tests cinefleet-wire-fuzzer)
# Another vendor's DDS on cinefleet's topics: Cyclone DDS, its types generated by idlc from the
# same idl/ files (final extensibility, XCDR1, as fastddsgen's).
enable_language(C)
find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET cf_cyclone_idl FILES ${PROJECT_SOURCE_DIR}/idl/geometry.idl ${PROJECT_SOURCE_DIR}/idl/event.idl
              ${PROJECT_SOURCE_DIR}/idl/drone_state.idl DEFAULT_EXTENSIBILITY final
              INCLUDES ${PROJECT_SOURCE_DIR}/idl)
add_executable(cinefleet-cyclone-peer tools/cyclone_peer/cyclone_peer.cpp)
target_compile_options(cinefleet-cyclone-peer PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-cyclone-peer PRIVATE cf_cyclone_idl CycloneDDS::ddsc CLI11::CLI11
                      nlohmann_json::nlohmann_json)
add_dependencies(integration_tests cinefleet-cyclone-peer)
# The latency cost of DDS Security (docs/security.md), run by hand.
add_executable(cinefleet-security-bench bench/security_latency_bench.cpp)
target_compile_options(cinefleet-security-bench PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-security-bench PRIVATE cf_components CLI11::CLI11)
# Fast DDS 2.9.1's abort when participants stop together, per discovery variant (ADR 0010), by hand.
add_executable(cinefleet-shutdown-bench bench/shutdown_race_bench.cpp)
target_compile_options(cinefleet-shutdown-bench PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-shutdown-bench PRIVATE cf_components CLI11::CLI11)
# The director's abort: request to emergency on an idle and a loaded machine (docs/benchmarks.md), by hand.
add_executable(cinefleet-alarm-bench bench/alarm_latency_bench.cpp)
target_compile_options(cinefleet-alarm-bench PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-alarm-bench PRIVATE cf_test_support CLI11::CLI11)
add_dependencies(cinefleet-alarm-bench cinefleet)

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
  add_executable(transit_3d_bench bench/transit_3d_bench.cpp)
  target_compile_options(transit_3d_bench PRIVATE ${CF_WARNINGS})
  target_link_libraries(transit_3d_bench PRIVATE cf_path_planning)
  add_executable(avoidance_bench bench/avoidance_bench.cpp)
  target_compile_options(avoidance_bench PRIVATE ${CF_WARNINGS})
  target_link_libraries(avoidance_bench PRIVATE cf_collision_avoidance_logic benchmark::benchmark)
endif()

# The link emulator (multi-host tests): a test tool, tested on its own.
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
# Formation offsets on a GPS-tracked target: tracker and trailer variants side by side (docs/benchmarks.md).
add_executable(tracker_bench bench/tracker_bench.cpp)
target_compile_options(tracker_bench PRIVATE ${CF_WARNINGS})
target_link_libraries(tracker_bench PRIVATE cf_shot_executor_logic cf_target_tracker_logic)
# cinefleet's MAVLink codec against npm's node-mavlink (installed at test time into the build
# folder; skipped where npm cannot be reached).
add_executable(mavlink_peer_tests peers/mavlink/mavlink_peer_test.cpp)
target_compile_options(mavlink_peer_tests PRIVATE ${CF_WARNINGS})
target_compile_definitions(mavlink_peer_tests PRIVATE CF_NPM_PEERS_DIR="${CMAKE_BINARY_DIR}/npm-peers")
target_link_libraries(mavlink_peer_tests PRIVATE GTest::gtest_main cf_mavlink cf_ual_logic cf_test_support
                      nlohmann_json::nlohmann_json)
gtest_discover_tests(mavlink_peer_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES PROPERTIES LABELS integration TIMEOUT 300)
# cinefleet's recordings read by npm's @mcap/core and decoded by @foxglove/omgidl-serialization
# (installed at test time into the build folder; skipped where npm cannot be reached).
add_executable(mcap_peer_tests peers/mcap/mcap_peer_test.cpp)
target_compile_options(mcap_peer_tests PRIVATE ${CF_WARNINGS})
target_compile_definitions(mcap_peer_tests PRIVATE CF_NPM_PEERS_DIR="${CMAKE_BINARY_DIR}/npm-peers")
target_link_libraries(mcap_peer_tests PRIVATE GTest::gtest_main cf_test_support nlohmann_json::nlohmann_json)
add_dependencies(mcap_peer_tests cinefleet)
gtest_discover_tests(mcap_peer_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES PROPERTIES LABELS integration TIMEOUT 300)
# The vehicle layer's MAVLink backend against the simulator's MAVLink autopilot, one process.
cf_add_test(mavlink_flight_tests mavlink/mavlink_flight_test.cpp)
target_link_libraries(mavlink_flight_tests PRIVATE cf_ual_logic cf_simulator_logic)
# The MAVLink setpoint stream's rate and latency over UDP loopback (docs/benchmarks.md).
add_executable(mavlink_stream_bench bench/mavlink_stream_bench.cpp)
target_compile_options(mavlink_stream_bench PRIVATE ${CF_WARNINGS})
target_link_libraries(mavlink_stream_bench PRIVATE cf_ual_logic cf_components cf_test_support)
# The dashboard in Debian's headless Chromium (python3-selenium), against a live run at 2x: the
# browser renders the page ten times a second beside the run's processes, a core's worth (2 slots).
add_executable(dashboard_browser_tests peers/browser/dashboard_browser_test.cpp)
target_compile_options(dashboard_browser_tests PRIVATE ${CF_WARNINGS})
target_link_libraries(dashboard_browser_tests PRIVATE GTest::gtest_main cf_test_support nlohmann_json::nlohmann_json)
add_dependencies(dashboard_browser_tests cinefleet)
gtest_discover_tests(dashboard_browser_tests DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES
                     PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2 COST 500)
# The dashboard's load bench (tests/bench/dashboard_load.py): a fleet's telemetry without a fleet.
add_executable(cinefleet-fleet-load bench/fleet_load.cpp)
target_compile_options(cinefleet-fleet-load PRIVATE ${CF_WARNINGS})
target_link_libraries(cinefleet-fleet-load PRIVATE cf_components CLI11::CLI11)
