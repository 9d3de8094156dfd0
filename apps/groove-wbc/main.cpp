// groove-wbc: the whole-body controller as a process. Answers every hal/state tick k with a
// wbc/command for tick k (and wbc/grf), computed from hal/state k, the base state of tick k
// (estimator/state, or sim/ground_truth with --state-source ground-truth: simulation only) and
// planner/reference k. While its inputs are not usable (estimator not converged, planner idle)
// it answers with joint damping, so a lockstep bridge never waits on it.

#include <chrono>

#include "groove/control/whole_body_controller.hpp"
#include "groove/model/urdf.hpp"
#include "groove/runtime/command_line.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/hal_rate_check.hpp"
#include "groove/runtime/heartbeat.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/reject_counter.hpp"
#include "groove/runtime/shutdown.hpp"
#include "groove/runtime/tick_sync.hpp"

namespace {

using namespace groove;
using namespace std::chrono_literals;

struct ShellConfig {
  std::string urdf;
  std::string joint_map;
  control::WbcConfig wbc;
  double hal_rate_hz = 0.0;      // the bridge's: this process answers every hal/state tick
  std::uint64_t decimation = 1;  // the controller steps every decimation-th tick
  std::chrono::nanoseconds input_timeout{};
  std::uint64_t input_slack_ticks = 0;
  double idle_damping = 0.0;
};

ShellConfig load_config(const runtime::Parameters& p) {
  ShellConfig c;
  c.urdf = p.get_existing_path("robot.urdf");
  c.joint_map = p.get_existing_path("robot.joint_map");
  const runtime::Range gain{0.0, 1e6};
  c.hal_rate_hz = runtime::load_hal_rate_hz(p);
  c.decimation = static_cast<std::uint64_t>(p.get_int("wbc.decimation", 1, 100));
  // The controller's own rate: its fallback blend counts its steps, not the HAL's ticks.
  c.wbc.rate_hz = c.hal_rate_hz / static_cast<double>(c.decimation);
  c.input_timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(p.get_double("wbc.input_timeout_s", {1e-3, 60.0})));
  c.input_slack_ticks = static_cast<std::uint64_t>(p.get_int("wbc.input_slack_ticks", 0, 100));
  c.wbc.kp_com = p.get_vector3("wbc.kp_com", gain);
  c.wbc.kd_com = p.get_vector3("wbc.kd_com", gain);
  c.wbc.kp_base = p.get_vector3("wbc.kp_base", gain);
  c.wbc.kd_base = p.get_vector3("wbc.kd_base", gain);
  const auto s = p.get_doubles("wbc.s_diag", 6, {0.0, 1e6});
  c.wbc.s_diag = Eigen::Map<const qp::Vector6d>(s.data());
  c.wbc.alpha = p.get_double("wbc.alpha", {1e-12, 1e3});
  c.wbc.w_diag = p.get_vector3("wbc.w_diag", {1e-9, 1e6});
  c.wbc.f_min_N = p.get_double("wbc.f_min_N", {0.0, 1e4});
  c.wbc.f_max_N = p.get_double("wbc.f_max_N", {0.0, 1e5});
  if (c.wbc.f_min_N > c.wbc.f_max_N) {
    throw runtime::ParameterError(p.source() + ": key 'wbc.f_min_N': value " + std::to_string(c.wbc.f_min_N) +
                                  " is above wbc.f_max_N");
  }
  c.wbc.kp_swing = p.get_vector3("wbc.kp_swing", gain);
  c.wbc.kd_swing = p.get_vector3("wbc.kd_swing", gain);
  c.wbc.base_com_approximation = p.get_bool("wbc.base_com_approximation");
  c.wbc.torque_limits_in_qp = p.get_bool("wbc.torque_limits_in_qp");
  c.wbc.torque_limit_margin = p.get_double("wbc.torque_limit_margin", {0.01, 1.0});
  c.wbc.fallback_blend_s = p.get_double("wbc.fallback_blend_s", {0.0, 10.0});
  c.idle_damping = p.get_double("wbc.idle_damping_Nm_s_rad", {0.0, 1e3});
  c.wbc.joint_kp_Nm_rad = p.get_vector3("wbc.joint_kp_Nm_rad", gain);
  c.wbc.joint_kd_Nm_s_rad = p.get_vector3("wbc.joint_kd_Nm_s_rad", gain);
  c.wbc.joint_impedance_in_swing = p.get_bool("wbc.joint_impedance_in_swing");
  p.require_all_used();
  return c;
}

int wbc_main(const runtime::CommandLine& command_line) {
  const auto source = command_line.value("state-source").value_or("estimator");
  if (source != "estimator" && source != "ground-truth") {
    throw runtime::UsageError("--state-source must be 'estimator' or 'ground-truth'");
  }
  const auto parameters = command_line.parameters();
  const ShellConfig config = load_config(parameters);
  GROOVE_LOG_INFO("parameters (%s):\n%s", parameters.source().c_str(), parameters.describe().c_str());
  GROOVE_LOG_INFO("HAL %.1f Hz, controller every %llu tick(s): %.1f Hz", config.hal_rate_hz,
                  static_cast<unsigned long long>(config.decimation), config.wbc.rate_hz);
  if (source == "ground-truth") GROOVE_LOG_WARN("state source: sim/ground_truth (simulation only)");

  const model::Model model = model::load_urdf(config.urdf);
  control::WholeBodyController controller(model, model::load_joint_map(config.joint_map), config.wbc);

  runtime::Participant participant(command_line.dds_options(), "groove-wbc");
  runtime::HeartbeatPublisher heartbeat(participant, "groove-wbc", 1.0 / config.hal_rate_hz);
  runtime::Subscriber<msg::HalState> hal_reader(participant, runtime::topics::kHalState);
  runtime::Subscriber<msg::PlannerReference> reference_reader(participant, runtime::topics::kPlannerReference);
  std::optional<runtime::Subscriber<msg::EstimatorState>> estimate_reader;
  std::optional<runtime::Subscriber<msg::GroundTruth>> truth_reader;
  if (source == "estimator") {
    estimate_reader.emplace(participant, runtime::topics::kEstimatorState);
  } else {
    truth_reader.emplace(participant, runtime::topics::kGroundTruth);
  }
  runtime::Publisher<msg::WbcCommand> command_writer(participant, runtime::topics::kWbcCommand);
  runtime::Publisher<msg::WbcGrf> grf_writer(participant, runtime::topics::kWbcGrf);

  // Messages and plain values live here for the whole run: nothing is allocated per tick.
  msg::HalState hal_msg;
  msg::PlannerReference reference_msg;
  msg::EstimatorState estimate_msg;
  msg::GroundTruth truth_msg;
  msg::WbcCommand command_msg;
  msg::WbcGrf grf_msg;
  HalState hal;
  PlannerReference reference;
  BaseState base;
  GroundTruth truth;
  JointCommand command;
  GrfReport report;
  runtime::RejectCounter hal_rejects("hal/state"), reference_rejects("planner/reference"), base_rejects("base state");

  runtime::TickSynchronizer<HalState, BaseState, PlannerReference> sync({0, 0, 0}, config.input_timeout, config.input_slack_ticks);
  // Torques and forces computed at the controller's rate would act for another length of time
  // behind a bridge at another rate: the wbc stops instead.
  runtime::HalRateCheck rate_check(config.hal_rate_hz);
  std::uint64_t computed = 0, idle = 0, skipped = 0;
  std::uint64_t ticks_since_step = config.decimation;  // the first usable tick steps the controller
  heartbeat.set_state(ProcessState::kReady);

  while (!runtime::shutdown_requested()) {
    // Sleep on the reader that holds the pending tick back, so the tick goes out as soon as its
    // last input arrives (in lockstep the whole robot waits for this process).
    const std::size_t missing = sync.pending() ? sync.first_missing(*sync.pending()) : 0;
    if (missing == 1 && estimate_reader) {
      estimate_reader->wait(20ms);
    } else if (missing == 1) {
      truth_reader->wait(20ms);
    } else if (missing == 2) {
      reference_reader.wait(20ms);
    } else {
      hal_reader.wait(20ms);
    }
    if (runtime::reset_if_clock_lost(sync, hal_reader)) {
      controller.reset();
      rate_check.reset();
    }
    runtime::drain(hal_reader, hal_msg, hal, hal_rejects, [&](const HalState& sample) {
      rate_check.observe(sample.tick, sample.stamp_ns);
      return sync.offer<0>(sample.tick, sample);
    });
    if (rate_check.status() == runtime::HalRateStatus::kMismatch) break;
    runtime::drain(reference_reader, reference_msg, reference, reference_rejects,
                   [&](const PlannerReference& sample) { return sync.offer<2>(sample.tick, sample); });
    if (estimate_reader) {
      runtime::drain(*estimate_reader, estimate_msg, base, base_rejects,
                     [&](const BaseState& sample) { return sync.offer<1>(sample.tick, sample); });
    } else {
      runtime::drain(*truth_reader, truth_msg, truth, base_rejects, [&](const GroundTruth& sample) {
        return sync.offer<1>(sample.tick, base_state_from_ground_truth(sample));
      });
    }
    // Answer the ticks in order; a tick whose inputs never come is skipped after the timeout
    // (the bridge's safety layer handles the missing command).
    while (const auto pending = sync.pending()) {
      const std::uint64_t k = *pending;
      const auto status = sync.poll(k, std::chrono::steady_clock::now());
      if (status == runtime::SyncStatus::kWaiting) break;
      if (status == runtime::SyncStatus::kTimedOut) {
        if (++skipped == 1 || skipped % 1000 == 0) {
          GROOVE_LOG_WARN("tick %llu: no input on input %zu within the timeout (%llu ticks skipped)",
                          static_cast<unsigned long long>(k), sync.first_missing(k),
                          static_cast<unsigned long long>(skipped));
        }
        sync.answered(k);
        continue;
      }
      const HalState& hal_k = sync.get<0>();
      const std::uint64_t tick = hal_k.tick;  // k, or newer when hal/state k itself was lost
      const BaseState& base_k = sync.get<1>();
      const PlannerReference& reference_k = sync.get<2>();
      const bool usable = base_k.status != EstimatorStatus::kNotConverged && reference_k.mode != PlannerMode::kIdle;
      if (!usable) {
        // Joint damping until the estimator and the planner are running.
        command = JointCommand{};
        command.kd_Nm_s_rad.setConstant(config.idle_damping);
        report = GrfReport{};
        controller.reset();
        ticks_since_step = config.decimation;
        ++idle;
      } else {
        // Every decimation-th tick, and the tick after a lost one, steps the controller; the ticks
        // between hold its last command (the bridge's joint loop still runs every tick).
        if (ticks_since_step >= config.decimation || command.tick + 1 < tick) {
          controller.step(hal_k, base_k, reference_k, command, report);
          ticks_since_step = 0;
        }
        ++ticks_since_step;
        ++computed;
      }
      command.tick = tick;
      report.tick = tick;
      runtime::to_msg(command, command_msg);
      command_msg.header().stamp_ns(static_cast<std::uint64_t>(hal_k.stamp_ns));
      command_writer.publish(command_msg);
      runtime::to_msg(report, grf_msg);
      grf_msg.header().stamp_ns(static_cast<std::uint64_t>(hal_k.stamp_ns));
      grf_writer.publish(grf_msg);
      heartbeat.set_last_tick(tick);
      heartbeat.set_state(usable ? ProcessState::kRunning : ProcessState::kReady);
      // A lost or rejected hal/state leaves a newer sample in the slot: continue after it.
      sync.answered(sync.tick<0>());
    }
  }
  const bool wrong_rate = rate_check.status() == runtime::HalRateStatus::kMismatch;
  if (wrong_rate) {
    heartbeat.set_state(ProcessState::kFault);
    GROOVE_LOG_ERROR("%s", rate_check.mismatch_message(parameters.source()).c_str());
  }
  GROOVE_LOG_INFO("stopping: %llu ticks controlled, %llu idle, %llu skipped; rejected %llu hal/state, %llu reference, "
                  "%llu base state",
                  static_cast<unsigned long long>(computed), static_cast<unsigned long long>(idle),
                  static_cast<unsigned long long>(skipped), static_cast<unsigned long long>(hal_rejects.count()),
                  static_cast<unsigned long long>(reference_rejects.count()),
                  static_cast<unsigned long long>(base_rejects.count()));
  return wrong_rate ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "groove-wbc", argc, argv, "groove-wbc --config FILE [--state-source estimator|ground-truth] [options]",
      {{"state-source", groove::runtime::OptionKind::kValue,
        "base state from 'estimator' (default) or 'ground-truth' (sim/ground_truth, simulation only)"}},
      wbc_main);
}
