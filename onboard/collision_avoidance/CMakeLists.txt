cf_add_component(collision_avoidance EXE collision-avoidance
  LOGIC src/orca.cpp src/collision_avoider.cpp
  ADAPTER src/collision_avoidance_component.cpp src/component_spec.cpp
  MAIN src/main.cpp
  TESTS tests/orca_test.cpp tests/collision_avoider_test.cpp)
