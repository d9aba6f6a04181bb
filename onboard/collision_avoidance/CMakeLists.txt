cf_add_component(collision_avoidance EXE collision-avoidance
  LOGIC src/orca.cpp src/collision_avoider.cpp
  ADAPTER src/main.cpp src/collision_avoidance_component.cpp
  TESTS tests/orca_test.cpp tests/collision_avoider_test.cpp)
