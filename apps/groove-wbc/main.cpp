// groove-wbc: the whole-body controller as a process. Answers every hal/state tick k with a
// wbc/command for tick k (and wbc/grf), computed from hal/state k, the base state of tick k
// (estimator/state, or sim/ground_truth with --state-source ground-truth: simulation only) and
// planner/reference k. While its inputs are not usable (estimator not converged, planner idle)
// it answers with joint damping, so a lockstep bridge never waits on it.

#include <chrono>

#include "groove/control/control_schedule.hpp"
#include "groove/control/whole_body_controller.hpp"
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

// The wbc's inputs, one per port of its shell, in this order.
std::array<runtime::InputDecl, 3> inputs(StateSource source) {
  return {{{runtime::topics::kHalState.name, 0},
           {runtime::BaseStatePort::topic(source), 0},
           {runtime::topics::kPlannerReference.name, 0}}};
}

int wbc_main(const runtime::CommandLine& command_line) {
  const StateSource source = runtime::parse_state_source(command_line.value("state-source"));
  const auto declared = inputs(source);
  if (command_line.has("print-ports")) {
    runtime::print_ports(stdout, {declared[0], declared[1], declared[2]},
                         {runtime::topics::kWbcCommand.name, runtime::topics::kWbcGrf.name});
    return 0;
  }
  const auto parameters = command_line.parameters();
  const ShellConfig config = load_config(parameters);
  GROOVE_LOG_INFO("parameters (%s):\n%s", parameters.source().c_str(), parameters.describe().c_str());
  GROOVE_LOG_INFO("HAL %.1f Hz, controller every %llu tick(s): %.1f Hz", config.hal_rate_hz,
                  static_cast<unsigned long long>(config.decimation), config.wbc.rate_hz);
  if (source == StateSource::kGroundTruth) GROOVE_LOG_WARN("state source: sim/ground_truth (simulation only)");

  const model::Model model = model::load_urdf(config.urdf);
  control::WholeBodyController controller(model, model::load_joint_map(config.joint_map), config.wbc);
  control::ControlSchedule schedule(controller, {config.decimation, config.idle_damping});

  runtime::Participant participant(command_line.dds_options(), "groove-wbc");
  runtime::HeartbeatPublisher heartbeat(participant, "groove-wbc", 1.0 / config.hal_rate_hz);
  runtime::Port<msg::HalState, HalState> hal_port(participant, runtime::topics::kHalState);
  runtime::BaseStatePort base_port(participant, source);
  runtime::Port<msg::PlannerReference, PlannerReference> reference_port(participant, runtime::topics::kPlannerReference);
  runtime::Publisher<msg::WbcCommand> command_writer(participant, runtime::topics::kWbcCommand);
  runtime::Publisher<msg::WbcGrf> grf_writer(participant, runtime::topics::kWbcGrf);
  // Torques and forces computed at the controller's rate would act for another length of time
  // behind a bridge at another rate: the shell stops the wbc instead (its HAL rate check).
  runtime::TickedNode node({config.input_timeout, config.input_slack_ticks, config.hal_rate_hz}, declared, heartbeat,
                           hal_port, base_port, reference_port);

  // Messages and plain values live here for the whole run: nothing is allocated per tick.
  msg::WbcCommand command_msg;
  msg::WbcGrf grf_msg;
  JointCommand command;
  GrfReport report;
  const bool rate_ok = node.run(
      [&](std::uint64_t, const auto& sync, bool) {
        // hal/state of tick k, or newer when hal/state k itself was lost: the answer carries its tick.
        const HalState& hal = sync.template get<0>();
        const bool usable = schedule.answer(hal, sync.template get<1>(), sync.template get<2>(), command, report) !=
                            control::ControlAction::kDamp;
        runtime::to_msg(command, command_msg);
        command_msg.header().stamp_ns(static_cast<std::uint64_t>(hal.stamp_ns));
        command_writer.publish(command_msg);
        runtime::to_msg(report, grf_msg);
        grf_msg.header().stamp_ns(static_cast<std::uint64_t>(hal.stamp_ns));
        grf_writer.publish(grf_msg);
        return usable ? ProcessState::kRunning : ProcessState::kReady;
      },
      [&] { schedule.reset(); }, parameters.source());
  GROOVE_LOG_INFO("stopping: %llu ticks controlled, %llu idle, %llu skipped; rejected %llu hal/state, %llu reference, "
                  "%llu base state",
                  static_cast<unsigned long long>(schedule.controlled_ticks()),
                  static_cast<unsigned long long>(schedule.idle_ticks()),
                  static_cast<unsigned long long>(node.skipped()), static_cast<unsigned long long>(node.rejected<0>()),
                  static_cast<unsigned long long>(node.rejected<2>()), static_cast<unsigned long long>(node.rejected<1>()));
  return rate_ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "groove-wbc", argc, argv, "groove-wbc --config FILE [--state-source estimator|ground-truth] [options]",
      {{"state-source", groove::runtime::OptionKind::kValue,
        "base state from 'estimator' (default) or 'ground-truth' (sim/ground_truth, simulation only)"},
       {"print-ports", groove::runtime::OptionKind::kFlag,
        "print the inputs (topic, lag, kind) and outputs of this process's per-tick chain and exit"}},
      wbc_main);
}
