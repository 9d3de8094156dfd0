// groove-planner: the crawl planner (components/planning/.../crawl_planner.hpp) as a process.
// Answers every hal/state tick k with planner/reference k, computed from hal/state k, the base
// state of tick k (estimator/state, or sim/ground_truth with --state-source ground-truth:
// simulation only) and the latest operator/command (latched; each new sample is submitted once).
// While idle it still publishes every tick (mode kIdle), so a lockstep chain never waits on it.
// When hal/status shows the bridge leaving active (watchdog trip, damping or e-stop request,
// fault) the planner goes back to idle, keeping its terrain planes: its reference is then the
// measured robot, and a later stand rises from wherever the damped robot came to rest instead of
// resuming a plan the robot did not follow (README "Faults"). While hal/status shows the bridge not active, a stand or crawl
// command is held and submitted once it shows it active: the stand-up then starts from the robot
// the activation hands over, not from a plan that ran on while nothing followed it.

#include <chrono>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "groove/model/urdf.hpp"
#include "groove/planning/bridge_gate.hpp"
#include "groove/planning/contact_source.hpp"
#include "groove/planning/crawl_planner.hpp"
#include "groove/runtime/command_line.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/heartbeat.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/reject_counter.hpp"
#include "groove/runtime/ticked_node.hpp"
#include "groove/terrain/terrain_yaml.hpp"

namespace {

using namespace groove;

struct ShellConfig {
  std::string urdf;
  std::string joint_map;
  std::string terrain_file;  // empty: the planner estimates the terrain planes
  std::string contact_source;
  planning::CrawlConfig planner;
  std::chrono::nanoseconds input_timeout{};
  std::uint64_t input_slack_ticks = 0;
  double scenario_step_length_m = 0.0;
  double scenario_yaw_rate_rad_s = 0.0;
};

ShellConfig load_config(const runtime::Parameters& p) {
  ShellConfig c;
  planning::CrawlConfig& g = c.planner;
  c.urdf = p.get_existing_path("robot.urdf");
  c.joint_map = p.get_existing_path("robot.joint_map");
  g.rate_hz = runtime::load_hal_rate_hz(p);
  c.input_timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(p.get_double("planner.input_timeout_s", {1e-3, 60.0})));
  c.input_slack_ticks = static_cast<std::uint64_t>(p.get_int("planner.input_slack_ticks", 0, 100));
  g.max_step_length_m = p.get_double("gait.max_step_length_m", {0.01, 0.5});
  g.max_yaw_rate_rad_s = p.get_double("gait.max_yaw_rate_rad_s", {0.0, 2.0});
  g.step_height_m = p.get_double("gait.step_height_m", {0.01, 0.3});
  g.swing_duration_s = p.get_double("gait.swing_duration_s", {0.1, 10.0});
  g.shift_duration_s = p.get_double("gait.shift_duration_s", {0.1, 10.0});
  g.stability_margin_m = p.get_double("gait.stability_margin_m", {0.0, 0.3});
  g.foot_offset_x_m = p.get_double("gait.foot_offset_x_m", {0.05, 1.0});
  g.foot_offset_y_m = p.get_double("gait.foot_offset_y_m", {0.05, 1.0});
  g.follow_slope = p.get_bool("gait.follow_slope");
  g.com_height_m = p.get_double("stand.com_height_m", {0.0, 1.0});
  g.sit_com_height_m = p.get_double("stand.sit_com_height_m", {0.05, 1.0});
  g.stand_up_duration_s = p.get_double("stand.stand_up_duration_s", {0.1, 60.0});
  g.sit_down_duration_s = p.get_double("stand.sit_down_duration_s", {0.1, 60.0});
  c.contact_source = p.get_choice("touch_down.contact_source", {"auto", "probability", "joint_torque"});
  g.contact_probability_threshold = p.get_double("touch_down.contact_probability_threshold", {0.01, 1.0});
  g.contact_force_threshold_N = p.get_double("touch_down.contact_force_threshold_N", {1.0, 1000.0});
  g.early_contact_fraction = p.get_double("touch_down.early_contact_fraction", {0.0, 0.99});
  g.search_depth_m = p.get_double("touch_down.search_depth_m", {0.0, 0.3});
  g.search_speed_m_s = p.get_double("touch_down.search_speed_m_s", {0.005, 1.0});
  g.unload_duration_s = p.get_double("handover.unload_duration_s", {0.0, 10.0});
  g.load_duration_s = p.get_double("handover.load_duration_s", {0.0, 10.0});
  g.max_orientation_error_rad = p.get_double("safe_stop.max_orientation_error_deg", {0.1, 45.0}) * std::numbers::pi / 180.0;
  g.max_slip_duration_s = p.get_double("safe_stop.max_slip_duration_s", {0.001, 10.0});
  g.landing_duration_s = p.get_double("safe_stop.landing_duration_s", {0.01, 10.0});
  if (const std::string file = p.get_string("terrain.file"); !file.empty()) {
    c.terrain_file = p.get_existing_path("terrain.file");
  }
  g.mu = p.get_double("terrain.mu", {0.01, 2.0});
  g.plane_window = static_cast<int>(p.get_int("terrain.plane_window", 3, planning::SidePlaneEstimator::kMaxWindow));
  g.plane_min_spread_m = p.get_double("terrain.plane_min_spread_m", {1e-4, 0.5});
  g.lateral_probe_m = p.get_double("terrain.lateral_probe_m", {0.0, 0.15});
  g.plane_sample_spacing_m = p.get_double("terrain.plane_sample_spacing_m", {1e-3, 0.2});
  g.plane_sample_settle_s = p.get_double("terrain.plane_sample_settle_s", {0.0, 10.0});
  g.prior_force_threshold_N = p.get_double("terrain.prior_force_threshold_N", {1.0, 1e4});
  c.scenario_step_length_m = p.get_double("scenario.step_length_m", {0.0, 0.5});
  c.scenario_yaw_rate_rad_s = p.get_double("scenario.yaw_rate_rad_s", {-2.0, 2.0});
  g.stop_after_distance_m = p.get_double("scenario.distance_m", {0.0, 1000.0});
  p.require_all_used();
  return c;
}

const char* action_name(OperatorAction action) {
  switch (action) {
    case OperatorAction::kStand: return "stand";
    case OperatorAction::kCrawl: return "crawl";
    case OperatorAction::kStop: return "stop";
    case OperatorAction::kSitDown: return "sit down";
  }
  return "unknown";
}

void submit(planning::CrawlPlanner& planner, const OperatorCommand& command, const char* origin) {
  const planning::CommandStatus status = planner.submit(command);
  const auto level =
      status == planning::CommandStatus::kRejected ? runtime::LogLevel::kWarn : runtime::LogLevel::kInfo;
  runtime::log(level, "%s command '%s' (step %.3f m, speed %.3f m/s, yaw rate %.3f rad/s): %s in mode %s", origin,
               action_name(command.action), command.step_length_m, command.forward_speed_m_s, command.yaw_rate_rad_s,
               planning::to_string(status), to_string(planner.mode()));
}

// The planner's tick inputs, one per port of its shell (operator/command and hal/status are events).
std::array<runtime::InputDecl, 2> inputs(StateSource source) {
  return {{{runtime::topics::kHalState.name, 0}, {runtime::BaseStatePort::topic(source), 0}}};
}

int planner_main(const runtime::CommandLine& command_line) {
  const StateSource source = runtime::parse_state_source(command_line.value("state-source"));
  const auto declared = inputs(source);
  if (command_line.has("print-ports")) {
    runtime::print_ports(stdout, {declared[0], declared[1]}, {runtime::topics::kPlannerReference.name});
    return 0;
  }
  const auto auto_start = command_line.value("auto-start");
  if (auto_start && *auto_start != "stand" && *auto_start != "crawl") {
    throw runtime::UsageError("--auto-start must be 'stand' or 'crawl'");
  }
  const auto parameters = command_line.parameters();
  ShellConfig config = load_config(parameters);
  const planning::ContactSourceChoice contact = planning::choose_contact_source(config.contact_source, source);
  config.planner.contact_source = contact.source;
  const bool torque_contact = contact.source == planning::ContactSource::kJointTorque;
  if (contact.blind_to_touch_down) {
    GROOVE_LOG_WARN("touch_down.contact_source 'probability' with the estimator: its contact flags follow the "
                    "planner's schedule, so a swing foot may never report its touch-down");
  }
  GROOVE_LOG_INFO("parameters (%s):\n%s", parameters.source().c_str(), parameters.describe().c_str());
  if (source == StateSource::kGroundTruth) GROOVE_LOG_WARN("state source: sim/ground_truth (simulation only)");

  const model::Model model = model::load_urdf(config.urdf);
  planning::CrawlPlanner planner(model, model::load_joint_map(config.joint_map));
  std::optional<terrain::Terrain> terrain;
  if (!config.terrain_file.empty()) terrain.emplace(terrain::load_terrain_file(config.terrain_file));
  try {
    planner.configure(config.planner, terrain ? &*terrain : nullptr);
  } catch (const std::invalid_argument& error) {
    throw runtime::ParameterError(parameters.source() + ": " + error.what());
  }
  GROOVE_LOG_INFO("terrain: %s; touch-down from %s",
                  terrain ? config.terrain_file.c_str() : "none, planes estimated from the footholds",
                  torque_contact ? "joint torques" : "contact probability");

  runtime::Participant participant(command_line.dds_options(), "groove-planner");
  runtime::HeartbeatPublisher heartbeat(participant, "groove-planner", 1.0 / config.planner.rate_hz);
  runtime::Port<msg::HalState, HalState> hal_port(participant, runtime::topics::kHalState);
  runtime::BaseStatePort base_port(participant, source);
  // Events, not inputs of a tick: taken as they come.
  runtime::Subscriber<msg::OperatorCommand> command_reader(participant, runtime::topics::kOperatorCommand);
  runtime::Subscriber<msg::HalStatus> status_reader(participant, runtime::topics::kHalStatus);
  runtime::Publisher<msg::PlannerReference> reference_writer(participant, runtime::topics::kPlannerReference);
  // Plan time is tick / rate_hz: the shell stops the planner rather than run behind a bridge at
  // another rate.
  runtime::TickedNode node({config.input_timeout, config.input_slack_ticks, config.planner.rate_hz}, declared,
                           heartbeat, hal_port, base_port);

  if (auto_start) {
    OperatorCommand start;
    start.action = *auto_start == "crawl" ? OperatorAction::kCrawl : OperatorAction::kStand;
    start.step_length_m = config.scenario_step_length_m;
    start.yaw_rate_rad_s = config.scenario_yaw_rate_rad_s;
    submit(planner, start, "--auto-start");
  }

  // Messages and plain values live here for the whole run: nothing is allocated per tick.
  msg::OperatorCommand command_msg;
  msg::PlannerReference reference_msg;
  OperatorCommand command;
  PlannerReference reference;
  msg::HalStatus status_msg;
  HalStatus bridge_status;
  planning::BridgeGate gate;
  runtime::RejectCounter command_rejects("operator/command"), status_rejects("hal/status");
  PlannerMode last_mode = planner.mode();
  // Operator commands and the bridge's mode, drained before each tick is answered.
  const auto take_events = [&] {
    runtime::drain(command_reader, command_msg, command, command_rejects, [&](const OperatorCommand& sample) {
      if (gate.on_command(sample) == planning::BridgeGate::CommandDecision::kHold) {
        GROOVE_LOG_INFO("operator command '%s': held until the bridge is active (it is %s)",
                        action_name(sample.action), to_string(bridge_status.mode));
        return;
      }
      submit(planner, sample, "operator");
    });
    runtime::drain(status_reader, status_msg, bridge_status, status_rejects, [&](const HalStatus& status) {
      const auto actions = gate.on_status(status.mode, planner.mode() == PlannerMode::kIdle);
      if (actions.abandon_plan) {
        GROOVE_LOG_WARN("tick %llu: the bridge left active (%s): %s -> idle", static_cast<unsigned long long>(status.tick),
                        status.last_event.data(), to_string(planner.mode()));
        planner.abandon_plan();
        last_mode = planner.mode();
      }
      if (actions.release) submit(planner, *actions.release, "held operator");
    });
  };
  const bool rate_ok = node.run(
      [&](std::uint64_t k, const auto& sync, bool) {
        const HalState& hal_k = sync.template get<0>();
        planner.step(sync.template get<1>(), hal_k, k, reference);
        runtime::to_msg(reference, reference_msg);
        reference_msg.header().stamp_ns(static_cast<std::uint64_t>(hal_k.stamp_ns));
        reference_writer.publish(reference_msg);
        if (planner.mode() != last_mode) {
          if (planner.mode() == PlannerMode::kHalted) {
            GROOVE_LOG_ERROR("tick %llu: halted (%s) after %llu steps", static_cast<unsigned long long>(k),
                             planning::to_string(planner.halt_reason()),
                             static_cast<unsigned long long>(planner.steps_completed()));
          } else {
            GROOVE_LOG_INFO("tick %llu: %s -> %s (%llu steps, %.3f m)", static_cast<unsigned long long>(k),
                            to_string(last_mode), to_string(planner.mode()),
                            static_cast<unsigned long long>(planner.steps_completed()), planner.distance_travelled());
          }
          last_mode = planner.mode();
        }
        return planner.mode() == PlannerMode::kIdle     ? ProcessState::kReady
               : planner.mode() == PlannerMode::kHalted ? ProcessState::kDegraded
                                                        : ProcessState::kRunning;
      },
      [&] { planner.reset(); }, parameters.source(), take_events);
  GROOVE_LOG_INFO("stopping: %llu references published, %llu ticks skipped, %llu steps, %.3f m; rejected %llu "
                  "hal/state, %llu base state, %llu operator/command",
                  static_cast<unsigned long long>(node.answered()), static_cast<unsigned long long>(node.skipped()),
                  static_cast<unsigned long long>(planner.steps_completed()), planner.distance_travelled(),
                  static_cast<unsigned long long>(node.rejected<0>()), static_cast<unsigned long long>(node.rejected<1>()),
                  static_cast<unsigned long long>(command_rejects.count()));
  return rate_ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "groove-planner", argc, argv,
      "groove-planner --config FILE [--state-source estimator|ground-truth] [--auto-start stand|crawl] [options]",
      {{"state-source", groove::runtime::OptionKind::kValue,
        "base state from 'estimator' (default) or 'ground-truth' (sim/ground_truth, simulation only)"},
       {"auto-start", groove::runtime::OptionKind::kValue,
        "act as if the operator had commanded 'stand' or 'crawl' (scenario.step_length_m) at start-up"},
       {"print-ports", groove::runtime::OptionKind::kFlag,
        "print the inputs (topic, lag, kind) and outputs of this process's per-tick chain and exit"}},
      planner_main);
}
