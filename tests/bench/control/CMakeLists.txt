# WholeBodyController::step on HyQ stance states recorded from the simulated robot (issue 6:
# median <= 20 us), with heap allocations per step counted (groove::test_support).
groove_add_benchmark(control_bench
  SOURCES wbc_bench.cpp
  DEPS groove::control groove::bridge groove::sim groove::test_support)
