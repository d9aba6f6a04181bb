cf_add_component(ual EXE ual
  LOGIC src/vehicle.cpp
  ADAPTER src/main.cpp src/ual_component.cpp
  TESTS tests/vehicle_test.cpp)
