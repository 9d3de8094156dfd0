# The point-mass contact system under each integrator choice (the contact model's reference).
groove_add_benchmark(sim_contact_bench
  SOURCES contact_integration_bench.cpp
  DEPS groove::sim)

# The real-time factor of the HyQ plant standing under joint PD at a 1 kHz HAL rate, with the
# shipped settings (deploy/config/bridge.yaml) and the alternatives they were chosen against.
groove_add_benchmark(sim_plant_bench
  SOURCES plant_bench.cpp
  DEPS groove::sim groove::bridge)
