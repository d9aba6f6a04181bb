# The director's dashboard: DDS in, HTTP out. The logic (what the page is sent, who may use it,
# which commands go out) without DDS or HTTP; the adapter with Debian's cpp-httplib; the page from web/,
# copied into the build's share/cinefleet/dashboard.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET GLOBAL sqlite3)  # MBTiles map tiles
cf_add_component(dashboard EXE dashboard
  LOGIC src/fleet_view.cpp src/access.cpp src/commands.cpp src/replay_timeline.cpp src/mission_text_edit.cpp
    src/tile_source.cpp
  ADAPTER src/dashboard_component.cpp src/web_server.cpp src/component_spec.cpp src/view_feed.cpp
    src/replay_loader.cpp src/studio.cpp
  MAIN src/main.cpp
  TESTS tests/dashboard_test.cpp tests/replay_timeline_test.cpp tests/mission_text_edit_test.cpp
    tests/tile_source_test.cpp
  LOGIC_LIBS nlohmann_json::nlohmann_json cf_planner yaml-cpp PkgConfig::SQLITE3)
target_link_libraries(cf_dashboard_component PRIVATE PkgConfig::HTTPLIB cf_mcap)
# Copied at configure time; CMake configures again when one of them changes.
file(GLOB DASHBOARD_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
foreach(f ${DASHBOARD_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${CMAKE_BINARY_DIR}/share/cinefleet/dashboard/${name} COPYONLY)
endforeach()
