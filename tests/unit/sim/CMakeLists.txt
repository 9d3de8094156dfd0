groove_add_unit_test(sim_test
  SOURCES
    terrain_test.cpp
    contact_model_test.cpp
    integrator_test.cpp
    sensor_model_test.cpp
    actuator_model_test.cpp
  DEPS groove::sim groove::test_support)

groove_add_benchmark(sim_contact_bench
  SOURCES contact_integration_bench.cpp
  DEPS groove::sim)
