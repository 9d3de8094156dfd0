groove_add_unit_test(driver_test
  SOURCES robot_driver_test.cpp safety_layer_test.cpp bridge_loop_test.cpp
  DEPS groove::driver groove::test_support)
