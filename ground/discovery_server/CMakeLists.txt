cf_add_component(discovery_server EXE discovery-server
  LOGIC src/participant_roster.cpp
  MAIN src/main.cpp
  TESTS tests/participant_roster_test.cpp)
