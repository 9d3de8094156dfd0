// The whole-body controller's compute per HAL tick: WholeBodyController::step (model update, CoM
// and orientation PD, GRF QP, torque map) with the shipped gains (WbcConfig's defaults are those
// of deploy/config/wbc.yaml). Target (issue 6): median <= 20 us on the project's 2-core machine.
//
// The inputs are real stance states: before timing, each scenario runs the simulated HyQ
// (deploy/config/bridge.yaml, lockstep, no DDS) under the controller from the bridge's standing
// start and records 512 consecutive ticks (hal/state, ground-truth base state, reference):
//   flat4     4 feet on flat ground, constant stand reference, mu 0.5;
//   vgroove4  4 feet on the 50° walls of the V-groove, wall normals, mu 0.5;
//   flat3     3-foot stance: the CoM moved over the centroid of the RF-LH-RH triangle in 0.5 s,
//             then LF lifted 5 cm by the swing impedance; recorded once LF is up.
// Each iteration steps a controller (warm-started on the recording) on the next recorded tick, as
// at 1 kHz. The *_cold variants reset() the controller before every step, so every QP starts from
// an empty active set (the first tick after a mode change): the controller's worst case.
//
// Counters: step_p50_us / step_p99_us / step_max_us (each step timed on its own, over the last
// 65536 steps), qp_us (the QP solve alone, as the controller times it), qp_iterations,
// allocations (heap allocations per step: must be 0), qp_optimal (fraction of optimal QPs).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "groove/bridge/bridge_config.hpp"
#include "groove/control/whole_body_controller.hpp"
#include "groove/sim/sim_driver.hpp"
#include "groove/testing/allocation_counter.hpp"

namespace groove::control {
namespace {

constexpr double kPeriod_s = 1e-3;
constexpr int kRecordedTicks = 512;
constexpr std::size_t kTimedSteps = 65536;

struct Tick {
  HalState hal;
  BaseState base;
  PlannerReference reference;
};

struct Recording {
  model::Model model;
  model::JointMapSpec joint_map;
  std::vector<Tick> ticks;
};

enum class Scenario { kFlat4, kVGroove4, kFlat3 };

// 0 -> 1 with zero slope at both ends over [0, 1], and its first two derivatives.
struct Smoothstep {
  double s, ds, dds;
};
Smoothstep smoothstep(double tau) {
  if (tau <= 0.0) return {0.0, 0.0, 0.0};
  if (tau >= 1.0) return {1.0, 0.0, 0.0};
  return {tau * tau * (3.0 - 2.0 * tau), 6.0 * tau * (1.0 - tau), 6.0 - 12.0 * tau};
}

Recording record(Scenario scenario) {
  const std::string terrain = scenario == Scenario::kVGroove4 ? "terrain_vgroove50.yaml" : "terrain_flat.yaml";
  bridge::LoadedBridge loaded = bridge::load_bridge_file(std::string(GROOVE_SOURCE_DIR) + "/deploy/config/bridge.yaml",
                                                         {"sim.terrain=" + terrain});
  sim::SimDriver driver(loaded.model, loaded.joint_map, loaded.config.sim);
  if (driver.configure({kPeriod_s, ""}) != driver::DriverStatus::kOk || driver.activate() != driver::DriverStatus::kOk) {
    throw std::runtime_error("sim driver: " + std::string(driver.last_error()));
  }
  WholeBodyController wbc(loaded.model, loaded.joint_map, WbcConfig{});
  const terrain::Terrain& ground = loaded.config.sim.terrain;
  const double foot_radius_m = loaded.model.collision_spheres().front().radius;

  // The 3-foot scenario: CoM shift 0..0.5 s, LF lift 0.6..0.8 s, recording from 1.0 s.
  constexpr double kShiftEnd_s = 0.5, kLiftStart_s = 0.6, kLiftDuration_s = 0.2, kLift_m = 0.05;
  const double record_from_s = scenario == Scenario::kFlat3 ? 1.0 : 0.5;
  const auto total_ticks = static_cast<int>(std::lround(record_from_s / kPeriod_s)) + kRecordedTicks;

  Recording out{loaded.model, loaded.joint_map, {}};
  PlannerReference reference;
  Eigen::Vector3d com_start = Eigen::Vector3d::Zero(), com_shift = Eigen::Vector3d::Zero();
  Eigen::Vector3d lf_foothold = Eigen::Vector3d::Zero();
  HalState hal;
  JointCommand command;
  GrfReport report;
  for (int k = 0; k < total_ticks; ++k) {
    if (driver.read(hal) != driver::DriverStatus::kOk) throw std::runtime_error(std::string(driver.last_error()));
    hal.tick = static_cast<std::uint64_t>(k);
    GroundTruth truth = driver.ground_truth();
    truth.tick = hal.tick;
    if (k == 0) {
      reference.mode = PlannerMode::kStand;
      reference.stance = {true, true, true, true};
      reference.p_WC = truth.p_WC;
      reference.q_WB = truth.q_WB;
      for (std::size_t i = 0; i < kNumLegs; ++i) {
        terrain::SphereContacts contacts;
        ground.contacts(truth.p_WF[i], foot_radius_m + 1e-3, contacts);
        if (contacts.count == 0) throw std::runtime_error("foot " + std::to_string(i) + " is not on the terrain");
        reference.n_W[i] = contacts.contacts[0].n_W;
        reference.mu[i] = 0.5;
        reference.p_WF[i] = truth.p_WF[i];
      }
      com_start = truth.p_WC;
      const auto lf = static_cast<std::size_t>(index(Leg::LF));
      lf_foothold = truth.p_WF[lf];
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const Leg leg : {Leg::RF, Leg::LH, Leg::RH}) centroid += truth.p_WF[static_cast<std::size_t>(index(leg))] / 3.0;
      com_shift = Eigen::Vector3d(centroid.x() - com_start.x(), centroid.y() - com_start.y(), 0.0);
    }
    const double t = k * kPeriod_s;
    if (scenario == Scenario::kFlat3) {
      const Smoothstep shift = smoothstep(t / kShiftEnd_s);
      reference.p_WC = com_start + shift.s * com_shift;
      reference.v_WC = shift.ds / kShiftEnd_s * com_shift;
      reference.a_WC = shift.dds / (kShiftEnd_s * kShiftEnd_s) * com_shift;
      const auto lf = static_cast<std::size_t>(index(Leg::LF));
      if (t >= kLiftStart_s) {
        const Smoothstep lift = smoothstep((t - kLiftStart_s) / kLiftDuration_s);
        reference.stance[lf] = false;
        reference.p_WF[lf] = lf_foothold + Eigen::Vector3d(0.0, 0.0, lift.s * kLift_m);
        reference.v_WF[lf] = Eigen::Vector3d(0.0, 0.0, lift.ds / kLiftDuration_s * kLift_m);
        reference.a_WF[lf] = Eigen::Vector3d(0.0, 0.0, lift.dds / (kLiftDuration_s * kLiftDuration_s) * kLift_m);
      }
    }
    reference.tick = hal.tick;
    const BaseState base = base_state_from_ground_truth(truth);
    wbc.step(hal, base, reference, command, report);
    if (t >= record_from_s - 0.5 * kPeriod_s) {
      if (report.qp_status != QpStatus::kOptimal) throw std::runtime_error("the recorded stance has no optimal QP");
      if (scenario == Scenario::kFlat3 && truth.foot_contact[static_cast<std::size_t>(index(Leg::LF))]) {
        throw std::runtime_error("the lifted LF foot still touches the ground");
      }
      out.ticks.push_back({hal, base, reference});
    }
    if (driver.write({hal.tick, command.tau_ff_Nm}) != driver::DriverStatus::kOk) {
      throw std::runtime_error(std::string(driver.last_error()));
    }
  }
  // The recording must be a stance, not a fall: the CoM within 2 cm of its reference at the end.
  const GroundTruth& end = driver.ground_truth();
  if ((end.p_WC - reference.p_WC).norm() > 0.02) throw std::runtime_error("the robot did not hold its stance");
  return out;
}

const Recording& recording(Scenario scenario) {
  static const Recording flat4 = record(Scenario::kFlat4);
  static const Recording vgroove4 = record(Scenario::kVGroove4);
  static const Recording flat3 = record(Scenario::kFlat3);
  switch (scenario) {
    case Scenario::kFlat4: return flat4;
    case Scenario::kVGroove4: return vgroove4;
    case Scenario::kFlat3: return flat3;
  }
  return flat4;
}

void wbc_step(benchmark::State& state, Scenario scenario, bool cold) {
  const Recording* rec = nullptr;
  try {
    rec = &recording(scenario);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  WholeBodyController wbc(rec->model, rec->joint_map, WbcConfig{});
  JointCommand command;
  GrfReport report;
  for (const Tick& tick : rec->ticks) wbc.step(tick.hal, tick.base, tick.reference, command, report);

  const auto n = rec->ticks.size();
  std::size_t k = 0, steps = 0, optimal = 0, iterations = 0;
  double qp_us = 0.0;
  std::vector<double> step_us(kTimedSteps);
  const testing::AllocationCounter allocations;
  for (auto _ : state) {
    const Tick& tick = rec->ticks[k];
    const auto start = std::chrono::steady_clock::now();
    if (cold) wbc.reset();
    benchmark::DoNotOptimize(wbc.step(tick.hal, tick.base, tick.reference, command, report));
    benchmark::DoNotOptimize(command.tau_ff_Nm.data());
    step_us[steps % kTimedSteps] = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    qp_us += report.qp_solve_time_us;
    iterations += report.qp_iterations;
    optimal += report.qp_status == QpStatus::kOptimal ? 1 : 0;
    ++steps;
    k = k + 1 == n ? 0 : k + 1;
  }
  const double count = static_cast<double>(steps);
  state.counters["allocations"] = static_cast<double>(allocations.count()) / count;
  step_us.resize(std::min(steps, kTimedSteps));
  const auto percentile = [&](double p) {
    const auto at = step_us.begin() + static_cast<std::ptrdiff_t>(p * static_cast<double>(step_us.size() - 1));
    std::nth_element(step_us.begin(), at, step_us.end());
    return *at;
  };
  state.counters["step_p50_us"] = percentile(0.5);
  state.counters["step_p99_us"] = percentile(0.99);
  state.counters["step_max_us"] = percentile(1.0);
  state.counters["qp_us"] = qp_us / count;
  state.counters["qp_iterations"] = static_cast<double>(iterations) / count;
  state.counters["qp_optimal"] = static_cast<double>(optimal) / count;
}

BENCHMARK_CAPTURE(wbc_step, flat4, Scenario::kFlat4, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(wbc_step, vgroove4, Scenario::kVGroove4, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(wbc_step, flat3, Scenario::kFlat3, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(wbc_step, flat4_cold, Scenario::kFlat4, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(wbc_step, vgroove4_cold, Scenario::kVGroove4, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(wbc_step, flat3_cold, Scenario::kFlat3, true)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace groove::control

BENCHMARK_MAIN();
