// groove-estimator: the base state estimator as a process. For every hal/state tick k it publishes
// estimator/state k, using the planner's stance schedule and terrain normals of tick k−1
// (planner/reference flows backwards in the per-tick chain). No ground truth is read anywhere.

#include <chrono>
#include <cmath>

#include "groove/estimation/base_estimator.hpp"
#include "groove/model/urdf.hpp"
#include "groove/runtime/command_line.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/heartbeat.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/ticked_node.hpp"

namespace {

using namespace groove;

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

// The estimator's inputs, one per port of its shell: hal/state of tick k; the stance schedule and
// terrain normals of tick k−1 (they flow backwards in the chain), answered without after the timeout.
const std::array<runtime::InputDecl, 2> kInputs{{{runtime::topics::kHalState.name, 0},
                                                 {runtime::topics::kPlannerReference.name, 1, runtime::InputKind::kLatest}}};

estimation::ContactSchedule schedule_of(const PlannerReference& reference) {
  return estimation::ContactSchedule{reference.stance, reference.n_W};
}

int estimator_main(const runtime::CommandLine& command_line) {
  if (command_line.has("print-ports")) {
    runtime::print_ports(stdout, {kInputs[0], kInputs[1]}, {runtime::topics::kEstimatorState.name});
    return 0;
  }
  const auto parameters = command_line.parameters();
  const ShellConfig config = load_config(parameters);
  GROOVE_LOG_INFO("parameters (%s):\n%s", parameters.source().c_str(), parameters.describe().c_str());
  const model::Model model = model::load_urdf(config.urdf);
  estimation::BaseEstimator estimator(model, model::load_joint_map(config.joint_map), config.estimator);

  runtime::Participant participant(command_line.dds_options(), "groove-estimator");
  runtime::HeartbeatPublisher heartbeat(participant, "groove-estimator", 1.0 / config.estimator.rate_hz);
  runtime::Port<msg::HalState, HalState> hal_port(participant, runtime::topics::kHalState);
  runtime::Port<msg::PlannerReference, PlannerReference, estimation::ContactSchedule> schedule_port(
      participant, runtime::topics::kPlannerReference, &schedule_of);
  runtime::Publisher<msg::EstimatorState> state_writer(participant, runtime::topics::kEstimatorState);
  // The filter integrates at its configured rate: the shell stops it rather than run behind a
  // bridge at another rate.
  runtime::TickedNode node({config.input_timeout, config.input_slack_ticks, config.estimator.rate_hz}, kInputs,
                           heartbeat, hal_port, schedule_port);

  msg::EstimatorState state_msg;
  EstimatorStatus last_status = EstimatorStatus::kNotConverged;
  const bool rate_ok = node.run(
      [&](std::uint64_t k, const auto& sync, bool complete) {
        const bool have_schedule = sync.template has<1>() && complete;
        const BaseState& state = estimator.step(sync.template get<0>(), have_schedule ? &sync.template get<1>() : nullptr);
        if (state.status != last_status) {
          GROOVE_LOG_INFO("tick %llu: status %s", static_cast<unsigned long long>(k),
                          state.status == EstimatorStatus::kOk ? "ok"
                          : state.status == EstimatorStatus::kDegraded ? "degraded (a stance foot slips)"
                                                                        : "not converged");
          last_status = state.status;
        }
        runtime::to_msg(state, state_msg);
        state_msg.header().stamp_ns(static_cast<std::uint64_t>(sync.template get<0>().stamp_ns));
        state_writer.publish(state_msg);
        return state.status == EstimatorStatus::kNotConverged ? ProcessState::kReady
               : state.status == EstimatorStatus::kOk          ? ProcessState::kRunning
                                                               : ProcessState::kDegraded;
      },
      [&] { estimator.reset(); }, parameters.source());
  GROOVE_LOG_INFO("stopping: %llu ticks estimated, %llu without schedule; rejected %llu hal/state, %llu reference",
                  static_cast<unsigned long long>(node.answered()), static_cast<unsigned long long>(node.incomplete()),
                  static_cast<unsigned long long>(node.rejected<0>()),
                  static_cast<unsigned long long>(node.rejected<1>()));
  return rate_ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "groove-estimator", argc, argv, "groove-estimator --config FILE [options]",
      {{"print-ports", groove::runtime::OptionKind::kFlag,
        "print the inputs (topic, lag, kind) and outputs of this process's per-tick chain and exit"}},
      estimator_main);
}
