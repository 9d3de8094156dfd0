// Real-time factor of the simulated HyQ standing on its four feet under joint PD at a 1 kHz HAL
// rate, on one core: the bridge's per-tick path without DDS — SimDriver::read (sensors, ground
// truth), SafetyLayer::step resolving a joint-PD command (kp 400 N m/rad, kd 10 N m s/rad,
// the standing posture of deploy/config/bridge.yaml), SimDriver::write (integration to the next
// tick). The shipped settings and the alternatives they were chosen against, each a set of
// overrides of bridge.yaml. The robot settles for 1 s before timing; each iteration simulates 1 s.
//
// Counters: realtime_factor (simulated seconds per CPU second of this one thread: on the shared
// VM the CPU time, not the wall time, is what one core delivers), rhs_per_tick (right-hand side evaluations,
// finite-difference Jacobians included, plus the one read() makes), steps_per_tick.
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "groove/bridge/bridge_config.hpp"
#include "groove/driver/safety_layer.hpp"
#include "groove/sim/sim_driver.hpp"

namespace groove::sim {
namespace {

constexpr double kPeriod = 1e-3;
constexpr int kTicksPerIteration = 1000;

void standing_under_pd(benchmark::State& state, const std::vector<std::string>& sets) {
  const bridge::LoadedBridge loaded =
      bridge::load_bridge_file(std::string(GROOVE_SOURCE_DIR) + "/deploy/config/bridge.yaml", sets);
  SimDriver driver(loaded.model, loaded.joint_map, loaded.config.sim);
  if (driver.configure({kPeriod, ""}) != driver::DriverStatus::kOk || driver.activate() != driver::DriverStatus::kOk) {
    state.SkipWithError(std::string(driver.last_error()).c_str());
    return;
  }
  driver::SafetyLayer safety(loaded.config.safety);
  JointCommand command;
  command.q_des_rad = loaded.config.standing_q_rad;
  command.kp_Nm_rad.setConstant(400.0);
  command.kd_Nm_s_rad.setConstant(10.0);
  const ModeRequest activate = ModeRequest::kActivate;
  HalState hal;
  std::uint64_t k = 0;
  const auto tick = [&] {
    if (driver.read(hal) != driver::DriverStatus::kOk) return false;
    hal.tick = k;
    command.tick = k;
    driver::SafetyInputs inputs{&command, {}, false};
    if (k == 0) inputs.mode_requests = {&activate, 1};
    const driver::SafetyOutput& out = safety.step(hal, inputs);
    ++k;
    return driver.write(out.torque) == driver::DriverStatus::kOk;
  };
  for (int i = 0; i < 1000; ++i) {
    if (!tick()) {
      state.SkipWithError(std::string(driver.last_error()).c_str());
      return;
    }
  }
  const IntegratorStats before = driver.integrator_stats();
  std::uint64_t ticks = 0;
  for (auto _ : state) {
    for (int i = 0; i < kTicksPerIteration; ++i) {
      if (!tick()) {
        state.SkipWithError(std::string(driver.last_error()).c_str());
        return;
      }
    }
    ticks += kTicksPerIteration;
  }
  const IntegratorStats after = driver.integrator_stats();
  const auto per_tick = [&](std::uint64_t a, std::uint64_t b) {
    return static_cast<double>(b - a) / static_cast<double>(ticks);
  };
  state.counters["realtime_factor"] = benchmark::Counter(static_cast<double>(ticks) * kPeriod, benchmark::Counter::kIsRate);
  state.counters["rhs_per_tick"] = per_tick(before.rhs_evals, after.rhs_evals) + 1.0;  // + read()'s evaluation
  state.counters["steps_per_tick"] = per_tick(before.steps, after.steps);
  state.counters["stand_height_m"] = driver.ground_truth().p_WB.z();
}

// The shipped settings: BDF, Newton with Eigen's dense LU, finite-difference Jacobian kept up to
// 500 steps, no restart at the torque steps, relative tolerance 1e-4.
BENCHMARK_CAPTURE(standing_under_pd, shipped_flat, {})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(standing_under_pd, shipped_vgroove, {"sim.terrain=terrain_vgroove50.yaml"})
    ->Unit(benchmark::kMillisecond);
// The alternatives.
BENCHMARK_CAPTURE(standing_under_pd, bdf_restart_every_tick, {"sim.integrator.restart_on_input_change=true"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(standing_under_pd, bdf_cvode_default_jacobian_and_setup_policy,
                  {"sim.integrator.jacobian_max_age_steps=0", "sim.integrator.lsetup_max_age_steps=0",
                   "sim.integrator.lsetup_max_gamma_change=0"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(standing_under_pd, bdf_rtol_1e-3,
                  {"sim.tolerances.relative=1e-3", "sim.tolerances.position=1e-5", "sim.tolerances.velocity=1e-3"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(standing_under_pd, adams_fixed_point,
                  {"sim.integrator.method=adams", "sim.integrator.iteration=fixed_point"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(standing_under_pd, adams_newton, {"sim.integrator.method=adams"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(standing_under_pd, rk4_0_5ms, {"sim.rk4_step_s=5e-4"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(standing_under_pd, rk4_0_1ms, {"sim.rk4_step_s=1e-4"})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace groove::sim

BENCHMARK_MAIN();
