groove_add_unit_test(sim_test
  SOURCES
    contact_model_test.cpp
    integrator_test.cpp
    sensor_model_test.cpp
    actuator_model_test.cpp
  DEPS groove::sim groove::test_support)

# The simulated HyQ with the shipped settings (deploy/config/bridge.yaml): physics, driver, the
# plant's differences from the controllers' model and the bridge's status report.
groove_add_unit_test(sim_plant_test
  SOURCES plant_physics_test.cpp sim_driver_test.cpp plant_mismatch_test.cpp bridge_status_test.cpp
  DEPS groove::sim groove::bridge groove::test_support)
