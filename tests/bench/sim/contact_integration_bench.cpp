// Cost of integrating the point-mass contact system (SphereOnTerrain) tick by tick at a 1 kHz
// HAL rate, for the integrator choices of CvodeConfig and the RK4 oracle. Each benchmark
// iteration simulates 1 s; the input (an external push) changes at every tick like the joint
// torques of the plant do, so CVODE restarts at every tick unless told not to.
//
// Counters: sim_s_per_wall_s (real-time factor), steps and rhs evaluations per tick, steps per
// wall-clock second.
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <string>

#include <benchmark/benchmark.h>

#include "groove/sim/cvode_integrator.hpp"
#include "groove/sim/sphere_on_terrain.hpp"

namespace groove::sim {
namespace {

constexpr double kTick = 1e-3;
constexpr int kTicks = 1000;
constexpr double kMass = 85.0 / 4.0;
constexpr double kRadius = 0.02175;

enum class Scene { kStandOnSlope, kSlideOnSlope, kDropOnFlat };

Terrain terrain_for(Scene scene) {
  const double theta = 30.0 * std::numbers::pi / 180.0;
  switch (scene) {
    case Scene::kStandOnSlope: return Terrain({make_incline("slope", theta, 0.0, {0, 0, 0}, 0.7)});
    case Scene::kSlideOnSlope: return Terrain({make_incline("slope", theta, 0.0, {0, 0, 0}, 0.3)});
    case Scene::kDropOnFlat: return Terrain({make_flat("ground", 0.0, 0.8)});
  }
  return {};
}

std::vector<double> start_state(const SphereOnTerrain& sys, Scene scene) {
  const Surface& s = sys.contact().terrain().surface(0);
  if (scene == Scene::kDropOnFlat) return sys.make_state({0, 0, kRadius + 0.05}, {0.3, 0, 0});
  const double depth = std::pow(kMass * 9.81 * s.n_W.z() / ContactParameters{}.stiffness, 1 / 1.5);
  return sys.make_state(s.p_WS + (kRadius - depth) * s.n_W);
}

void run(benchmark::State& state, Scene scene, const std::function<std::unique_ptr<OdeIntegrator>(
                                                    ContinuousSystem&)>& make) {
  SphereOnTerrain sys(TerrainContactModel(terrain_for(scene), ContactParameters{}, {kRadius}), kMass);
  std::unique_ptr<OdeIntegrator> integrator = make(sys);
  const std::vector<double> x0 = start_state(sys, scene);
  std::array<double, 3> u{0.0, 0.0, 0.0};
  std::uint64_t steps = 0;
  std::uint64_t rhs = 0;
  std::uint64_t ticks = 0;
  for (auto _ : state) {
    integrator->initialize(0.0, x0, u);
    const IntegratorStats before = integrator->stats();
    for (int k = 1; k <= kTicks; ++k) {
      u[1] = 2.0 * std::sin(0.02 * k);  // a small sideways push, new every tick
      if (integrator->advance_to(k * kTick, u) != IntegratorStatus::kOk) {
        state.SkipWithError(std::string(integrator->last_error()).c_str());
        return;
      }
    }
    const IntegratorStats after = integrator->stats();
    steps += after.steps - before.steps;
    rhs += after.rhs_evals - before.rhs_evals;
    ticks += kTicks;
    benchmark::DoNotOptimize(integrator->state().data());
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(static_cast<double>(ticks) * kTick, benchmark::Counter::kIsRate);
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["steps_per_tick"] = static_cast<double>(steps) / static_cast<double>(ticks);
  state.counters["rhs_per_tick"] = static_cast<double>(rhs) / static_cast<double>(ticks);
}

CvodeConfig cvode(CvodeConfig::Method method, CvodeConfig::Iteration iteration, bool restart) {
  CvodeConfig c;
  c.method = method;
  c.iteration = iteration;
  c.restart_on_input_change = restart;
  return c;
}

void register_all() {
  using M = CvodeConfig::Method;
  using I = CvodeConfig::Iteration;
  const std::pair<const char*, Scene> scenes[] = {{"stand_slope30_mu07", Scene::kStandOnSlope},
                                                  {"slide_slope30_mu03", Scene::kSlideOnSlope},
                                                  {"drop_flat", Scene::kDropOnFlat}};
  struct Variant {
    std::string name;
    std::function<std::unique_ptr<OdeIntegrator>(ContinuousSystem&)> make;
  };
  const auto cv = [](CvodeConfig c) {
    return [c](ContinuousSystem& s) -> std::unique_ptr<OdeIntegrator> {
      return std::make_unique<CvodeIntegrator>(s, c);
    };
  };
  const auto rk4 = [](double h) {
    return [h](ContinuousSystem& s) -> std::unique_ptr<OdeIntegrator> {
      return std::make_unique<Rk4Integrator>(s, h);
    };
  };
  const Variant variants[] = {
      {"cvode_bdf_dense_restart", cv(cvode(M::kBdf, I::kNewtonDense, true))},
      {"cvode_bdf_dense_norestart", cv(cvode(M::kBdf, I::kNewtonDense, false))},
      {"cvode_adams_fixedpoint_restart", cv(cvode(M::kAdams, I::kFixedPoint, true))},
      {"cvode_adams_fixedpoint_norestart", cv(cvode(M::kAdams, I::kFixedPoint, false))},
      {"cvode_adams_dense_restart", cv(cvode(M::kAdams, I::kNewtonDense, true))},
      {"rk4_h1ms", rk4(1e-3)},
      {"rk4_h250us", rk4(2.5e-4)},
  };
  for (const auto& [scene_name, scene] : scenes) {
    for (const Variant& v : variants) {
      benchmark::RegisterBenchmark((std::string(scene_name) + "/" + v.name).c_str(),
                                   [scene, make = v.make](benchmark::State& st) { run(st, scene, make); })
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace
}  // namespace groove::sim

int main(int argc, char** argv) {
  groove::sim::register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
