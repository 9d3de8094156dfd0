// groove-scenario: drives a simulated run and judges it as it goes. It requests the bridge's
// activation until hal/status reports it active (the operator's step in a real start-up), feeds every sample of
// sim/ground_truth, planner/reference, wbc/grf, wbc/command, hal/state and estimator/state to
// the RunEvaluator (components/evaluation) — the hal/state → wbc/command latency from the DDS
// source timestamps (when the bridge and the wbc wrote them: the scenario's own scheduling does
// not enter it) — prints a progress line, and ends the run when the
// crawl is over (the planner is back in stand after crawling), the planner halted, the robot fell
// or the sim time limit passed. At the end it prints the verdict against the limits of its
// parameter file and writes it with the summary to --summary FILE. Simulation only.
//
// Exit 0 when the run ended (whatever the verdict) unless scenario.fail_on_limits is set, then
// exit 1 when a limit is violated; exit 1 when the bridge never appears.

#include <chrono>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "groove/evaluation/run_evaluator.hpp"
#include "groove/runtime/command_line.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/hal_rate_check.hpp"
#include "groove/runtime/heartbeat.hpp"
#include "groove/runtime/json.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/reject_counter.hpp"
#include "groove/runtime/shutdown.hpp"
#include "groove/types/mode_names.hpp"

namespace {

using namespace groove;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct Limits {
  double min_distance_m = 0.0;
  double max_stance_slip_m = 0.0;
  double min_grf_inside_percent = 0.0;
  std::int64_t max_qp_failures = 0;
  double max_com_error_m = 0.0;
  bool require_crawl_end = false;
  double max_velocity_rmse_m_s = 0.0;
  double max_height_error_m = 0.0;
  double max_roll_pitch_error_deg = 0.0;
  double max_drift_percent = 0.0;
};

// Checked like the limits, reported as warnings: the honest limits, failing from Step 14 on.
struct WarningLimits {
  double min_actual_grf_in_controller_cone_percent = 0.0;
  double max_stance_slip_from_touchdown_m = 0.0;
};

struct ScenarioConfig {
  evaluation::EvaluationConfig evaluation;
  bool activate = true;
  double time_limit_s = 0.0;
  double end_hold_s = 0.0;
  double halt_hold_s = 0.0;
  double progress_interval_s = 0.0;
  double discovery_timeout_s = 0.0;
  bool fail_on_limits = false;
  Limits limits;
  WarningLimits warnings;
};

ScenarioConfig load_config(const runtime::Parameters& p) {
  ScenarioConfig c;
  c.evaluation.rate_hz = runtime::load_hal_rate_hz(p);
  c.activate = p.get_bool("scenario.activate");
  c.evaluation.settle_s = p.get_double("scenario.settle_s", {0.0, 60.0});
  c.time_limit_s = p.get_double("scenario.time_limit_s", {0.1, 1e5});
  c.end_hold_s = p.get_double("scenario.end_hold_s", {0.0, 60.0});
  c.halt_hold_s = p.get_double("scenario.halt_hold_s", {0.0, 600.0});
  c.progress_interval_s = p.get_double("scenario.progress_interval_s", {0.1, 1e4});
  c.discovery_timeout_s = p.get_double("scenario.discovery_timeout_s", {0.1, 600.0});
  c.evaluation.fall_tilt_deg = p.get_double("scenario.fall_tilt_deg", {1.0, 90.0});
  c.evaluation.fall_drop_m = p.get_double("scenario.fall_drop_m", {0.01, 2.0});
  c.evaluation.loaded_force_N = p.get_double("scenario.loaded_force_N", {1e-3, 1e4});
  c.fail_on_limits = p.get_bool("scenario.fail_on_limits");
  Limits& l = c.limits;
  l.min_distance_m = p.get_double("limits.min_distance_m", {0.0, 1e3});
  l.max_stance_slip_m = p.get_double("limits.max_stance_slip_m", {0.0, 10.0});
  l.min_grf_inside_percent = p.get_double("limits.min_grf_inside_percent", {0.0, 100.0});
  l.max_qp_failures = p.get_int("limits.max_qp_failures", 0, 1 << 30);
  l.max_com_error_m = p.get_double("limits.max_com_error_m", {0.0, 10.0});
  l.require_crawl_end = p.get_bool("limits.require_crawl_end");
  l.max_velocity_rmse_m_s = p.get_double("limits.max_velocity_rmse_m_s", {0.0, 10.0});
  l.max_height_error_m = p.get_double("limits.max_height_error_m", {0.0, 10.0});
  l.max_roll_pitch_error_deg = p.get_double("limits.max_roll_pitch_error_deg", {0.0, 180.0});
  l.max_drift_percent = p.get_double("limits.max_drift_percent", {0.0, 1e3});
  WarningLimits& w = c.warnings;
  w.min_actual_grf_in_controller_cone_percent =
      p.get_double("warnings.min_actual_grf_in_controller_cone_percent", {0.0, 100.0});
  w.max_stance_slip_from_touchdown_m = p.get_double("warnings.max_stance_slip_from_touchdown_m", {0.0, 10.0});
  p.require_all_used();
  return c;
}

enum class EndReason { kRunning, kCrawlEnded, kHalted, kFell, kTimeLimit, kInterrupted };

const char* to_string(EndReason reason) {
  switch (reason) {
    case EndReason::kRunning: return "running";
    case EndReason::kCrawlEnded: return "crawl_ended";
    case EndReason::kHalted: return "planner_halted";
    case EndReason::kFell: return "fell";
    case EndReason::kTimeLimit: return "time_limit";
    case EndReason::kInterrupted: return "interrupted";
  }
  return "unknown";
}

std::string format(const char* name, double value, const char* relation, double limit) {
  char text[160];
  std::snprintf(text, sizeof text, "%s %.6g %s %.6g", name, value, relation, limit);
  return text;
}

std::vector<std::string> violations(const evaluation::Summary& s, const Limits& l, EndReason end) {
  std::vector<std::string> v;
  if (s.ticks == 0) v.emplace_back("no ground truth received");
  if (!s.finite) v.emplace_back("invalid samples received (NaN, Inf or out of range)");
  if (s.fell) v.push_back(format("fell at sim time", s.fell_at_s, "s >", 0.0));
  if (l.require_crawl_end && end != EndReason::kCrawlEnded) v.push_back(std::string("run ended by ") + to_string(end) + ", not by the end of the crawl");
  if (s.distance_m < l.min_distance_m) v.push_back(format("distance_m", s.distance_m, "<", l.min_distance_m));
  if (s.max_stance_slip_m > l.max_stance_slip_m) v.push_back(format("max_stance_slip_m", s.max_stance_slip_m, ">", l.max_stance_slip_m));
  if (s.grf_inside_percent < l.min_grf_inside_percent) {
    v.push_back(format("grf_inside_percent", s.grf_inside_percent, "<", l.min_grf_inside_percent));
  }
  if (s.qp_failures > static_cast<std::uint64_t>(l.max_qp_failures)) {
    v.push_back(format("qp_failures", static_cast<double>(s.qp_failures), ">", static_cast<double>(l.max_qp_failures)));
  }
  if (s.max_com_error_m > l.max_com_error_m) v.push_back(format("max_com_error_m", s.max_com_error_m, ">", l.max_com_error_m));
  if (s.has_estimator) {
    if (s.estimator_ticks == 0) v.emplace_back("the estimator never converged");
    if (s.velocity_rmse_m_s > l.max_velocity_rmse_m_s) {
      v.push_back(format("velocity_rmse_m_s", s.velocity_rmse_m_s, ">", l.max_velocity_rmse_m_s));
    }
    if (s.max_height_error_m > l.max_height_error_m) v.push_back(format("max_height_error_m", s.max_height_error_m, ">", l.max_height_error_m));
    if (s.max_roll_pitch_error_deg > l.max_roll_pitch_error_deg) {
      v.push_back(format("max_roll_pitch_error_deg", s.max_roll_pitch_error_deg, ">", l.max_roll_pitch_error_deg));
    }
    if (s.horizontal_drift_percent > l.max_drift_percent) {
      v.push_back(format("horizontal_drift_percent", s.horizontal_drift_percent, ">", l.max_drift_percent));
    }
  }
  return v;
}

std::vector<std::string> warnings(const evaluation::Summary& s, const WarningLimits& w) {
  std::vector<std::string> v;
  if (s.actual_grf.in_controller_cone_percent < w.min_actual_grf_in_controller_cone_percent) {
    v.push_back(format("actual_grf_in_controller_cone_percent", s.actual_grf.in_controller_cone_percent, "<",
                       w.min_actual_grf_in_controller_cone_percent));
  }
  if (s.max_stance_slip_from_touchdown_m > w.max_stance_slip_from_touchdown_m) {
    v.push_back(format("max_stance_slip_from_touchdown_m", s.max_stance_slip_from_touchdown_m, ">",
                       w.max_stance_slip_from_touchdown_m));
  }
  return v;
}

std::string json_list(const std::vector<std::string>& items) {
  std::string json = "[";
  for (std::size_t i = 0; i < items.size(); ++i) json += (i ? ", " : "") + runtime::json_string(items[i]);
  return json + "]";
}

std::string verdict_json(const evaluation::Summary& summary, EndReason end, const std::vector<std::string>& failed,
                         const std::vector<std::string>& warned, double wall_s) {
  std::string json = "{\n\"end\": \"" + std::string(to_string(end)) + "\",\n\"passed\": " + (failed.empty() ? "true" : "false") +
                     ",\n\"violations\": " + json_list(failed) + ",\n\"warnings\": " + json_list(warned);
  char wall[64];
  std::snprintf(wall, sizeof wall, "%.3f", wall_s);
  json += ",\n\"wall_time_s\": " + std::string(wall) + ",\n\"summary\": " + evaluation::to_json(summary) + "}\n";
  return json;
}

int scenario_main(const runtime::CommandLine& command_line) {
  const auto parameters = command_line.parameters();
  const ScenarioConfig config = load_config(parameters);
  GROOVE_LOG_INFO("parameters (%s):\n%s", parameters.source().c_str(), parameters.describe().c_str());
  const auto summary_file = command_line.value("summary");

  runtime::Participant participant(command_line.dds_options(), "groove-scenario");
  runtime::HeartbeatPublisher heartbeat(participant, "groove-scenario", 1.0 / config.evaluation.rate_hz);
  runtime::Subscriber<msg::GroundTruth> truth_reader(participant, runtime::topics::kGroundTruth);
  runtime::Subscriber<msg::PlannerReference> reference_reader(participant, runtime::topics::kPlannerReference);
  runtime::Subscriber<msg::WbcGrf> grf_reader(participant, runtime::topics::kWbcGrf);
  runtime::Subscriber<msg::WbcCommand> command_reader(participant, runtime::topics::kWbcCommand);
  runtime::Subscriber<msg::HalState> hal_reader(participant, runtime::topics::kHalState);
  runtime::Subscriber<msg::EstimatorState> estimate_reader(participant, runtime::topics::kEstimatorState);
  runtime::Subscriber<msg::HalStatus> status_reader(participant, runtime::topics::kHalStatus);
  runtime::Publisher<msg::ModeRequest> mode_writer(participant, runtime::topics::kSystemMode);
  heartbeat.set_state(ProcessState::kReady);

  // Discovery, in slices so that SIGINT/SIGTERM is honoured while waiting.
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(config.discovery_timeout_s));
  const auto discovered = [&](auto&& matched) {
    while (!matched(100ms)) {
      if (runtime::shutdown_requested() || Clock::now() >= deadline) return false;
    }
    return true;
  };
  if (!discovered([&](auto slice) { return truth_reader.wait_for_publishers(1, slice); })) {
    if (runtime::shutdown_requested()) return 0;
    throw std::runtime_error("no sim/ground_truth publisher (a simulating groove-bridge) within " +
                             std::to_string(config.discovery_timeout_s) + " s");
  }
  if (config.activate && !discovered([&](auto slice) { return mode_writer.wait_for_subscribers(1, slice); })) {
    if (runtime::shutdown_requested()) return 0;
    throw std::runtime_error("no system/mode reader (groove-bridge) within " + std::to_string(config.discovery_timeout_s) + " s");
  }


  evaluation::RunEvaluator evaluator(config.evaluation);
  msg::GroundTruth truth_msg;
  msg::PlannerReference reference_msg;
  msg::WbcGrf grf_msg;
  msg::WbcCommand command_msg;
  msg::HalState hal_msg;
  msg::EstimatorState estimate_msg;
  msg::HalStatus status_msg;
  GroundTruth truth;
  PlannerReference reference;
  GrfReport grf;
  JointCommand command;
  HalState hal;
  BaseState estimate;
  HalStatus status;
  runtime::HalRateCheck rate_check(config.evaluation.rate_hz);  // the figures' dt is 1 / rate_hz
  std::array<runtime::RejectCounter, 7> rejects{runtime::RejectCounter("sim/ground_truth"),
                                                runtime::RejectCounter("planner/reference"),
                                                runtime::RejectCounter("wbc/grf"), runtime::RejectCounter("wbc/command"),
                                                runtime::RejectCounter("hal/state"),
                                                runtime::RejectCounter("estimator/state"),
                                                runtime::RejectCounter("hal/status")};

  bool crawled = false;
  std::optional<PlannerMode> mode;
  std::uint64_t steps = 0;
  FootFlags last_stance{true, true, true, true};
  // The run ends at a tick decided from the samples themselves (the reference that ends the crawl
  // plus the hold, the truth that falls, the time limit), and samples after it are not judged: a
  // lockstep run then gives the same figures however far the bridge ran ahead of this process.
  EndReason end = EndReason::kRunning, pending = EndReason::kRunning;
  std::uint64_t end_tick = std::numeric_limits<std::uint64_t>::max();
  std::optional<std::uint64_t> first_tick;
  const auto hold_ticks = static_cast<std::uint64_t>(std::llround(config.end_hold_s * config.evaluation.rate_hz));
  const auto halt_hold_ticks = static_cast<std::uint64_t>(std::llround(config.halt_hold_s * config.evaluation.rate_hz));
  const auto limit_ticks = static_cast<std::uint64_t>(std::llround(config.time_limit_s * config.evaluation.rate_hz));
  const auto end_at = [&](EndReason reason, std::uint64_t tick) {
    pending = reason;
    end_tick = std::min(end_tick, tick);
  };
  // Newest tick per stream (truth, reference, grf, command, hal, estimate), to wait for all of
  // them to reach the end tick.
  std::array<std::optional<std::uint64_t>, 6> newest{};
  const auto seen = [&](std::size_t stream, std::uint64_t tick) {
    newest[stream] = std::max(newest[stream].value_or(0), tick);
    return tick <= end_tick;
  };
  // Activation: as soon as the bridge listens, and again every 0.5 s until hal/status reports the
  // bridge active (the request is volatile: one written before the bridge's reader has matched
  // this writer is lost). A lockstep bridge with start_on_activation holds tick 0 for it,
  // so the run starts at the same tick every time. A bridge that ticks already (real time) is
  // activated only once wbc/command answers its ticks: activating before the controller's first
  // command trips the watchdog into damping. Once the bridge was active no request is repeated:
  // a later damping (a watchdog trip) must stay damping.
  msg::ModeRequest activation;
  runtime::to_msg(ModeRequest::kActivate, activation);
  activation.requester("groove-scenario");
  activation.reason("scenario start");
  std::optional<Clock::time_point> last_activation;
  bool bridge_was_active = false;
  // A bridge that has published no hal/state 0.5 s after discovery is holding tick 0 for the
  // activation (a ticking one publishes within a period of matching).
  constexpr std::uint64_t kAnsweringLagTicks = 10;
  const auto bridge_matched = Clock::now();
  const auto controller_answering = [&] {
    if (!newest[4]) return Clock::now() - bridge_matched >= 500ms;
    return newest[3] && *newest[3] + kAnsweringLagTicks >= *newest[4];
  };
  const auto activate_until_active = [&] {
    if (!config.activate || bridge_was_active || (last_activation && Clock::now() - *last_activation < 500ms)) return;
    if (!controller_answering()) return;
    mode_writer.publish(activation);
    if (!last_activation) GROOVE_LOG_INFO("activation requested");
    last_activation = Clock::now();
  };
  activate_until_active();
  double next_progress_s = 0.0;
  const auto wall_start = Clock::now();
  std::optional<Clock::time_point> first_truth_wall, end_reached_wall;

  while (end == EndReason::kRunning) {
    if (runtime::shutdown_requested()) {
      end = EndReason::kInterrupted;
      break;
    }
    truth_reader.wait(20ms);
    activate_until_active();
    runtime::drain(status_reader, status_msg, status, rejects[6], [&](const HalStatus& x) {
      if (x.mode == HalMode::kActive && !bridge_was_active) GROOVE_LOG_INFO("bridge active at tick %llu", static_cast<unsigned long long>(x.tick));
      bridge_was_active = bridge_was_active || x.mode == HalMode::kActive;
    });
    runtime::drain(hal_reader, hal_msg, hal, rejects[4], [&](const HalState& x) {
      if (rate_check.observe(x.tick, x.stamp_ns) == runtime::HalRateStatus::kMismatch) {
        throw std::runtime_error(rate_check.mismatch_message(parameters.source()));
      }
      if (seen(4, x.tick)) evaluator.add_hal(x, hal_reader.last_source_timestamp_ns());
    });
    runtime::drain(command_reader, command_msg, command, rejects[3], [&](const JointCommand& x) {
      if (seen(3, x.tick)) evaluator.add_command(x, command_reader.last_source_timestamp_ns());
    });
    runtime::drain(grf_reader, grf_msg, grf, rejects[2], [&](const GrfReport& x) {
      if (seen(2, x.tick)) evaluator.add_grf(x);
    });
    runtime::drain(estimate_reader, estimate_msg, estimate, rejects[5], [&](const BaseState& x) {
      if (seen(5, x.tick)) evaluator.add_estimate(x);
    });
    runtime::drain(reference_reader, reference_msg, reference, rejects[1], [&](const PlannerReference& x) {
      if (!seen(1, x.tick)) return;
      evaluator.add_reference(x);
      if (x.mode == PlannerMode::kCrawl) crawled = true;
      for (std::size_t i = 0; i < kNumLegs; ++i) steps += x.stance[i] && !last_stance[i] ? 1 : 0;
      last_stance = x.stance;
      if (mode != x.mode) {
        GROOVE_LOG_INFO("tick %llu: planner mode %s", static_cast<unsigned long long>(x.tick), to_string(x.mode));
        mode = x.mode;
      }
      if (pending != EndReason::kRunning) return;
      if (x.mode == PlannerMode::kHalted) end_at(EndReason::kHalted, x.tick + halt_hold_ticks);
      if (crawled && x.mode == PlannerMode::kStand) end_at(EndReason::kCrawlEnded, x.tick + hold_ticks);
    });
    runtime::drain(truth_reader, truth_msg, truth, rejects[0], [&](const GroundTruth& x) {
      if (!seen(0, x.tick)) return;
      evaluator.add_truth(x);
      if (!first_truth_wall) first_truth_wall = Clock::now();
      if (!first_tick) first_tick = x.tick;
      if (evaluator.fell() && pending != EndReason::kFell) end_at(EndReason::kFell, x.tick);
      if (pending == EndReason::kRunning && x.tick - *first_tick >= limit_ticks) end_at(EndReason::kTimeLimit, x.tick);
    });
    if (!first_truth_wall) continue;
    heartbeat.set_state(ProcessState::kRunning);
    const double t = evaluator.sim_time_s();
    heartbeat.set_last_tick(newest[0].value_or(0));
    if (t >= next_progress_s) {
      const double wall_s = std::chrono::duration<double>(Clock::now() - *first_truth_wall).count();
      GROOVE_LOG_INFO("progress: sim %.1f s, distance %.3f m, %llu steps, real-time factor %.2f", t,
                      evaluator.distance_m(), static_cast<unsigned long long>(steps), wall_s > 0.0 ? t / wall_s : 0.0);
      next_progress_s += config.progress_interval_s;
    }
    if (pending == EndReason::kRunning || newest[0].value_or(0) < end_tick) continue;
    // The truth reached the end tick: wait (briefly) for the other streams' samples up to it.
    if (!end_reached_wall) end_reached_wall = Clock::now();
    bool all_there = true;
    for (const auto& tick : newest) all_there = all_there && (!tick || *tick >= end_tick);
    if (all_there || Clock::now() - *end_reached_wall > 10s) end = pending;
  }

  for (const auto& counter : rejects) {
    if (counter.count() > 0) evaluator.add_invalid();
  }
  const evaluation::Summary summary = evaluator.summary();
  const auto failed = violations(summary, config.limits, end);
  const auto warned = warnings(summary, config.warnings);
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  GROOVE_LOG_INFO("run ended (%s) at sim %.3f s after %.1f s wall: distance %.3f m in %.1f s of crawl (%.4f m/s), "
                  "%llu steps, fell %s, max stance slip %.2f mm (%s), GRFs inside %.3f %%, max CoM error %.1f mm",
                  to_string(end), summary.sim_time_s, wall_s, summary.distance_m, summary.crawl_time_s,
                  summary.average_speed_m_s, static_cast<unsigned long long>(summary.steps), summary.fell ? "yes" : "no",
                  summary.max_stance_slip_m * 1e3, summary.max_slip_foot.c_str(), summary.grf_inside_percent,
                  summary.max_com_error_m * 1e3);
  if (summary.has_estimator) {
    GROOVE_LOG_INFO("estimator: velocity RMSE %.4f m/s, height error %.1f mm, roll/pitch error %.3f deg, drift %.3f m "
                    "(%.2f %%)", summary.velocity_rmse_m_s, summary.max_height_error_m * 1e3,
                    summary.max_roll_pitch_error_deg, summary.horizontal_drift_m, summary.horizontal_drift_percent);
  }
  GROOVE_LOG_INFO("actual stance forces (ground truth, f_n > %.0f N): %.2f %% inside the controller's cone (mu %.2f), "
                  "%.2f %% inside the true cone (mu %.2f), largest |f_t|/f_n %.3f (%s at %.2f s); desired: %.2f %% / "
                  "%.2f %%, largest %.3f; slip from touch-down %.2f mm, start-up slide %.2f mm (%s), longest stance "
                  "drift path %.2f mm (%s); feedback ratio %.1f %% (joint PD %.1f %%, swing impedance %.1f %%)",
                  config.evaluation.loaded_force_N, summary.actual_grf.in_controller_cone_percent,
                  summary.mu_controller_min, summary.actual_grf.in_true_cone_percent, summary.mu_true_min,
                  summary.actual_grf.max_friction_ratio, summary.actual_grf.max_friction_ratio_foot.c_str(),
                  summary.actual_grf.max_friction_ratio_at_s, summary.desired_grf.in_controller_cone_percent,
                  summary.desired_grf.in_true_cone_percent, summary.desired_grf.max_friction_ratio,
                  summary.max_stance_slip_from_touchdown_m * 1e3, summary.settle_slip_m * 1e3,
                  summary.settle_slip_foot.c_str(), summary.max_stance_drift_path_m * 1e3, summary.max_drift_foot.c_str(),
                  100.0 * summary.feedback_ratio, 100.0 * summary.joint_feedback_ratio, 100.0 * summary.swing_feedback_ratio);
  for (const auto& violation : failed) GROOVE_LOG_ERROR("limit violated: %s", violation.c_str());
  for (const auto& warning : warned) GROOVE_LOG_WARN("warning (limit from Step 14 on): %s", warning.c_str());
  if (failed.empty()) GROOVE_LOG_INFO("verdict: every limit holds");
  const std::string json = verdict_json(summary, end, failed, warned, wall_s);
  if (summary_file) {
    std::ofstream out(*summary_file);
    out << json;
    if (!out) throw std::runtime_error("cannot write " + *summary_file);
  }
  if (!summary_file) std::fputs(json.c_str(), stdout);
  return config.fail_on_limits && !failed.empty() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  using groove::runtime::OptionKind;
  return groove::runtime::run_main(
      "groove-scenario", argc, argv, "groove-scenario --config FILE [--summary FILE] [options]",
      {{"summary", OptionKind::kValue, "write the verdict and the run's summary (JSON) to FILE (default: stdout)"}},
      scenario_main);
}
