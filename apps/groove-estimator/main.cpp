// groove-estimator: the base state estimator as a process. For every hal/state tick k it publishes
// estimator/state k, using the planner's stance schedule and terrain normals of tick k−1
// (planner/reference flows backwards in the per-tick chain). No ground truth is read anywhere.

#include <chrono>
#include <cmath>

#include "groove/estimation/base_estimator.hpp"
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
  estimation::EstimatorConfig estimator;
  std::chrono::nanoseconds input_timeout{};
  std::uint64_t input_slack_ticks = 0;
};

ShellConfig load_config(const runtime::Parameters& p) {
  ShellConfig c;
  c.urdf = p.get_existing_path("robot.urdf");
  c.joint_map = p.get_existing_path("robot.joint_map");
  auto& e = c.estimator;
  const runtime::Range sigma{1e-9, 1e3};
  e.rate_hz = runtime::load_hal_rate_hz(p);
  c.input_timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(p.get_double("estimator.input_timeout_s", {1e-3, 60.0})));
  c.input_slack_ticks = static_cast<std::uint64_t>(p.get_int("estimator.input_slack_ticks", 0, 100));
  e.initial_base_position_W = p.get_vector3("estimator.initial_base_position_W", {-1e4, 1e4});
  e.initial_base_yaw_rad = p.get_double("estimator.initial_base_yaw_rad", {-M_PI, M_PI});
  e.gyro_noise_rad_s = p.get_double("estimator.gyro_noise_rad_s", sigma);
  e.gyro_bias_prior_rad_s = p.get_double("estimator.gyro_bias_prior_rad_s", sigma);
  e.gyro_bias_walk_rad_s_sqrt_s = p.get_double("estimator.gyro_bias_walk_rad_s_sqrt_s", sigma);
  e.orientation_noise_rad = p.get_double("estimator.orientation_noise_rad", sigma);
  e.accel_noise_m_s2 = p.get_double("estimator.accel_noise_m_s2", sigma);
  e.accel_bias_prior_m_s2 = p.get_double("estimator.accel_bias_prior_m_s2", sigma);
  e.accel_bias_walk_m_s2_sqrt_s = p.get_double("estimator.accel_bias_walk_m_s2_sqrt_s", sigma);
  e.position_process_noise_m_sqrt_s = p.get_double("estimator.position_process_noise_m_sqrt_s", sigma);
  e.stance_foot_noise_m_sqrt_s = p.get_double("estimator.stance_foot_noise_m_sqrt_s", sigma);
  e.swing_foot_noise_m_sqrt_s = p.get_double("estimator.swing_foot_noise_m_sqrt_s", sigma);
  e.initial_velocity_noise_m_s = p.get_double("estimator.initial_velocity_noise_m_s", sigma);
  e.kinematic_position_noise_m = p.get_double("estimator.kinematic_position_noise_m", sigma);
  e.kinematic_velocity_noise_m_s = p.get_double("estimator.kinematic_velocity_noise_m_s", sigma);
  e.no_contact_noise_scale = p.get_double("estimator.no_contact_noise_scale", {1.0, 1e9});
  e.contact_force_N = p.get_double("estimator.contact_force_N", {0.0, 1e4});
  e.slip_velocity_m_s = p.get_double("estimator.slip_velocity_m_s", {1e-6, 100.0});
  e.slip_filter_time_s = p.get_double("estimator.slip_filter_time_s", {0.0, 10.0});
  p.require_all_used();
  return c;
}

int estimator_main(const runtime::CommandLine& command_line) {
  const auto parameters = command_line.parameters();
  const ShellConfig config = load_config(parameters);
  GROOVE_LOG_INFO("parameters (%s):\n%s", parameters.source().c_str(), parameters.describe().c_str());
  const model::Model model = model::load_urdf(config.urdf);
  estimation::BaseEstimator estimator(model, model::load_joint_map(config.joint_map), config.estimator);

  runtime::Participant participant(command_line.dds_options(), "groove-estimator");
  runtime::HeartbeatPublisher heartbeat(participant, "groove-estimator", 1.0 / config.estimator.rate_hz);
  runtime::Subscriber<msg::HalState> hal_reader(participant, runtime::topics::kHalState);
  runtime::Subscriber<msg::PlannerReference> reference_reader(participant, runtime::topics::kPlannerReference);
  runtime::Publisher<msg::EstimatorState> state_writer(participant, runtime::topics::kEstimatorState);

  msg::HalState hal_msg;
  msg::PlannerReference reference_msg;
  msg::EstimatorState state_msg;
  HalState hal;
  PlannerReference reference;
  runtime::RejectCounter hal_rejects("hal/state"), reference_rejects("planner/reference");
  // Slot 0: hal/state of tick k; slot 1: the stance schedule and terrain normals of tick k−1.
  runtime::TickSynchronizer<HalState, estimation::ContactSchedule> sync({0, 1}, config.input_timeout, config.input_slack_ticks);
  // The filter integrates at its configured rate: it stops rather than run behind a bridge at another rate.
  runtime::HalRateCheck rate_check(config.estimator.rate_hz);
  std::uint64_t estimated = 0, skipped = 0;
  EstimatorStatus last_status = EstimatorStatus::kNotConverged;
  heartbeat.set_state(ProcessState::kReady);

  while (!runtime::shutdown_requested()) {
    // Sleep on the reader that holds the pending tick back (see groove-wbc).
    const bool schedule_missing = sync.pending() && sync.first_missing(*sync.pending()) == 1;
    if (schedule_missing) {
      reference_reader.wait(20ms);
    } else {
      hal_reader.wait(20ms);
    }
    if (runtime::reset_if_clock_lost(sync, hal_reader)) {
      estimator.reset();
      rate_check.reset();
    }
    runtime::drain(hal_reader, hal_msg, hal, hal_rejects, [&](const HalState& sample) {
      rate_check.observe(sample.tick, sample.stamp_ns);
      return sync.offer<0>(sample.tick, sample);
    });
    if (rate_check.status() == runtime::HalRateStatus::kMismatch) break;
    runtime::drain(reference_reader, reference_msg, reference, reference_rejects,
                   [&](const PlannerReference& sample) {
                     return sync.offer<1>(sample.tick, estimation::ContactSchedule{sample.stance, sample.n_W});
                   });
    while (const auto pending = sync.pending()) {
      const std::uint64_t k = *pending;
      const auto status = sync.poll(k, std::chrono::steady_clock::now());
      if (status == runtime::SyncStatus::kWaiting) break;
      if (status == runtime::SyncStatus::kTimedOut && ++skipped % 1000 == 1) {
        GROOVE_LOG_WARN("tick %llu: no planner schedule of tick %llu within the timeout: estimating without it",
                        static_cast<unsigned long long>(k), static_cast<unsigned long long>(k - 1));
      }
      const bool have_schedule = sync.has<1>() && status == runtime::SyncStatus::kReady;
      const BaseState& state = estimator.step(sync.get<0>(), have_schedule ? &sync.get<1>() : nullptr);
      if (state.status != last_status) {
        GROOVE_LOG_INFO("tick %llu: status %s", static_cast<unsigned long long>(k),
                        state.status == EstimatorStatus::kOk ? "ok"
                        : state.status == EstimatorStatus::kDegraded ? "degraded (a stance foot slips)"
                                                                      : "not converged");
        last_status = state.status;
      }
      runtime::to_msg(state, state_msg);
      state_msg.header().stamp_ns(static_cast<std::uint64_t>(sync.get<0>().stamp_ns));
      state_writer.publish(state_msg);
      ++estimated;
      heartbeat.set_last_tick(k);
      heartbeat.set_state(state.status == EstimatorStatus::kNotConverged ? ProcessState::kReady
                          : state.status == EstimatorStatus::kOk          ? ProcessState::kRunning
                                                                          : ProcessState::kDegraded);
      // A lost or rejected hal/state leaves a newer sample in the slot: continue after it.
      sync.answered(sync.tick<0>());
    }
  }
  const bool wrong_rate = rate_check.status() == runtime::HalRateStatus::kMismatch;
  if (wrong_rate) {
    heartbeat.set_state(ProcessState::kFault);
    GROOVE_LOG_ERROR("%s", rate_check.mismatch_message(parameters.source()).c_str());
  }
  GROOVE_LOG_INFO("stopping: %llu ticks estimated, %llu without schedule; rejected %llu hal/state, %llu reference",
                  static_cast<unsigned long long>(estimated), static_cast<unsigned long long>(skipped),
                  static_cast<unsigned long long>(hal_rejects.count()),
                  static_cast<unsigned long long>(reference_rejects.count()));
  return wrong_rate ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main("groove-estimator", argc, argv, "groove-estimator --config FILE [options]", {},
                                   estimator_main);
}
