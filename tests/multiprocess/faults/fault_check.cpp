// fault_check: judges a recording (MCAP, groove-topic record --all) of a fault test.
//
//   fault_check FILE.mcap --watchdog-ticks N [--expect damping|lowered|none] [--max-sink-speed M_S]
//               [--max-torque-step NM] [--stand-height-m H --stand-tolerance-m T] [--max-tilt-deg D]
//
// Every sample of every groove topic must decode and pass runtime::from_msg (no NaN or Inf, no
// out-of-range value anywhere in the recording). With --expect damping (a kill cell):
//   - the bridge went from active to damping by its watchdog, at most N + 1 ticks after the tick
//     of the last command in force, or of the activation if none came, or by its command rate
//     (from hal/status last_event);
//   - between that trip and the next activation (the damped window: it ends one hal/status
//     period before the first status showing active again, since the activation came up to a
//     period earlier) the base sank no faster than --max-sink-speed (sim/ground_truth, downward
//     base speed) and did not tilt by more than --max-tilt-deg (30°);
//   - from the end of that window on the largest tick-to-tick change of any applied joint torque
//     (hal/state joint_torque: the simulated sensor without noise is the torque applied) is at
//     most --max-torque-step, and at the end the CoM stands --stand-height-m (the planner's
//     stand.com_height_m) above the mean height of the foot centres, within --stand-tolerance-m.
// With --expect lowered (a loss beyond what the crawl survives): the same trip and damped window,
// which then lasts to the end of the recording; an activation after the trip fails.
// Figures besides those checked: base height at the trip, at rest and the lowest; the time from
// the trip until the base moves vertically slower than 1 cm/s for the rest of the damped window
// (time_to_rest_s, absent if it never does); where the largest recovery step was (ticks after the
// first active status, joint index). Prints the figures (`figure: name value`) and exits 1 on the
// first violated check.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "groove/mcap/reader.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/topics.hpp"

namespace {

using namespace groove;
using Payload = eprosima::fastrtps::rtps::SerializedPayload_t;

[[noreturn]] void fail(const std::string& what) {
  std::printf("FAIL: %s\n", what.c_str());
  std::exit(1);
}

double number(const char* text, const char* option) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value)) fail(std::string(option) + ": not a number: " + text);
  return value;
}

struct Options {
  std::string file;
  std::uint64_t watchdog_ticks = 0;
  bool expect_damping = false;  // damping or lowered
  bool expect_recovery = false;  // damping: activated again after the trip, and standing
  double max_sink_speed_m_s = 0.0;
  double max_torque_step_Nm = 0.0;
  double stand_height_m = 0.0;
  double stand_tolerance_m = 0.0;
  double max_tilt_deg = 30.0;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> const char* {
      if (i + 1 >= argc) fail(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--watchdog-ticks") {
      o.watchdog_ticks = static_cast<std::uint64_t>(number(value(), "--watchdog-ticks"));
    } else if (arg == "--expect") {
      const std::string what = value();
      if (what != "damping" && what != "lowered" && what != "none") fail("--expect must be damping, lowered or none");
      o.expect_damping = what != "none";
      o.expect_recovery = what == "damping";
    } else if (arg == "--max-sink-speed") {
      o.max_sink_speed_m_s = number(value(), "--max-sink-speed");
    } else if (arg == "--max-torque-step") {
      o.max_torque_step_Nm = number(value(), "--max-torque-step");
    } else if (arg == "--max-tilt-deg") {
      o.max_tilt_deg = number(value(), "--max-tilt-deg");
    } else if (arg == "--stand-tolerance-m") {
      o.stand_tolerance_m = number(value(), "--stand-tolerance-m");
    } else if (arg == "--stand-height-m") {
      o.stand_height_m = number(value(), "--stand-height-m");
    } else if (o.file.empty() && arg.rfind("--", 0) != 0) {
      o.file = arg;
    } else {
      fail("unknown argument " + arg);
    }
  }
  if (o.file.empty()) fail("usage: fault_check FILE.mcap --watchdog-ticks N [--expect damping|lowered|none] ...");
  return o;
}

// What the checks need from the recording, in tick order per stream.
struct Recording {
  std::map<std::string, std::uint64_t> samples, invalid;
  std::vector<HalStatus> status;
  std::vector<HalState> hal;
  std::vector<GroundTruth> truth;
  std::optional<std::uint64_t> crawl_start_tick;  // the first planner/reference in mode crawl
};

template <class Message, class Plain>
class Decoder {
 public:
  // False when the payload does not deserialize or from_msg rejects it.
  bool decode(Payload& payload, Plain& out) {
    if (!type_.deserialize(&payload, &message_)) return false;
    return runtime::from_msg(message_, out).ok();
  }
  std::string type_name() { return type_.getName(); }

 private:
  typename runtime::PubSubTypeOf<Message>::type type_;
  Message message_;
};

Recording read(const std::string& path) {
  mcap::Reader reader(path);
  Recording r;
  Decoder<msg::HalState, HalState> hal;
  Decoder<msg::HalStatus, HalStatus> status;
  Decoder<msg::GroundTruth, GroundTruth> truth;
  Decoder<msg::WbcCommand, JointCommand> command;
  Decoder<msg::WbcGrf, GrfReport> grf;
  Decoder<msg::EstimatorState, BaseState> estimate;
  Decoder<msg::PlannerReference, PlannerReference> reference;
  Decoder<msg::OperatorCommand, OperatorCommand> operator_command;
  Decoder<msg::ModeRequest, ModeRequest> mode;
  HalState hal_value;
  HalStatus status_value;
  GroundTruth truth_value;
  JointCommand command_value;
  GrfReport grf_value;
  BaseState estimate_value;
  PlannerReference reference_value;
  OperatorCommand operator_value;
  ModeRequest mode_value{};
  Payload payload;
  reader.read_messages([&](const mcap::Message& m) {
    const std::string& topic = reader.channels().at(m.channel_id).topic;
    const auto size = static_cast<std::uint32_t>(m.data.size());
    if (payload.max_size < size) payload.reserve(size);
    std::memcpy(payload.data, m.data.data(), size);
    payload.length = size;
    payload.pos = 0;
    bool ok = true;
    if (topic == runtime::topics::kHalState.name) {
      ok = hal.decode(payload, hal_value);
      if (ok) r.hal.push_back(hal_value);
    } else if (topic == runtime::topics::kHalStatus.name) {
      ok = status.decode(payload, status_value);
      if (ok) r.status.push_back(status_value);
    } else if (topic == runtime::topics::kGroundTruth.name) {
      ok = truth.decode(payload, truth_value);
      if (ok) r.truth.push_back(truth_value);
    } else if (topic == runtime::topics::kWbcCommand.name) {
      ok = command.decode(payload, command_value);
    } else if (topic == runtime::topics::kWbcGrf.name) {
      ok = grf.decode(payload, grf_value);
    } else if (topic == runtime::topics::kEstimatorState.name) {
      ok = estimate.decode(payload, estimate_value);
    } else if (topic == runtime::topics::kPlannerReference.name) {
      ok = reference.decode(payload, reference_value);
      if (ok && reference_value.mode == PlannerMode::kCrawl && !r.crawl_start_tick) {
        r.crawl_start_tick = reference_value.tick;
      }
    } else if (topic == runtime::topics::kOperatorCommand.name) {
      ok = operator_command.decode(payload, operator_value);
    } else if (topic == runtime::topics::kSystemMode.name) {
      ok = mode.decode(payload, mode_value);
    }
    ++r.samples[topic];
    if (!ok) ++r.invalid[topic];
    return true;
  }, mcap::MessageOrder::kFile);
  for (const auto& warning : reader.warnings()) std::printf("warning: %s\n", warning.c_str());
  return r;
}

void figure(const char* name, double value) { std::printf("figure: %s %.6g\n", name, value); }

// Below this vertical base speed the robot counts as at rest.
constexpr double kRestSpeed_m_s = 0.01;

double tilt_deg(const Eigen::Quaterniond& q_WB) {
  const Eigen::Vector3d z_B_W = q_WB * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(z_B_W.z(), -1.0, 1.0)) * 180.0 / M_PI;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const Recording r = read(o.file);
  for (const auto& [topic, count] : r.samples) {
    const std::uint64_t bad = r.invalid.count(topic) ? r.invalid.at(topic) : 0;
    std::printf("%s: %llu samples, %llu invalid\n", topic.c_str(), static_cast<unsigned long long>(count),
                static_cast<unsigned long long>(bad));
    if (bad > 0) fail(topic + ": " + std::to_string(bad) + " samples with NaN, Inf or an out-of-range value");
  }
  if (r.hal.size() < 2 || r.truth.empty() || r.status.empty()) fail("the recording lacks hal/state, sim/ground_truth or hal/status");
  // The HAL period from the stamps (lockstep: tick k is stamped k periods).
  const HalState& first = r.hal.front();
  const HalState& last_state = r.hal.back();
  const double period_s = static_cast<double>(last_state.stamp_ns - first.stamp_ns) * 1e-9 /
                          static_cast<double>(last_state.tick - first.tick);

  // Largest tick-to-tick change of an applied joint torque over hal/state ticks [from, to), and
  // the tick and joint where it happened.
  struct TorqueStep {
    double step_Nm = 0.0;
    std::uint64_t tick = 0;
    int joint = 0;
  };
  const auto torque_step = [&](std::uint64_t from, std::uint64_t to) {
    TorqueStep largest;
    for (std::size_t i = 1; i < r.hal.size(); ++i) {
      const HalState& a = r.hal[i - 1];
      const HalState& b = r.hal[i];
      if (b.tick < from || b.tick >= to || b.tick != a.tick + 1) continue;
      int joint = 0;
      const double step = (b.tau_measured_Nm - a.tau_measured_Nm).cwiseAbs().maxCoeff(&joint);
      if (step > largest.step_Nm) largest = {step, b.tick, joint};
    }
    return largest;
  };

  if (!o.expect_damping) {
    for (const HalStatus& s : r.status) {
      if (s.mode == HalMode::kDamping || s.mode == HalMode::kFault || s.mode == HalMode::kEStop) {
        fail("the bridge left active at tick " + std::to_string(s.tick) + ": " + s.last_event.data());
      }
    }
    figure("max_torque_step_Nm", torque_step(0, ~0ULL).step_Nm);
    std::printf("PASS: every sample valid, the bridge never left active\n");
    return 0;
  }

  // The watchdog trip: the first hal/status in damping after active.
  std::optional<std::size_t> trip;
  for (std::size_t i = 1; i < r.status.size() && !trip; ++i) {
    if (r.status[i - 1].mode == HalMode::kActive && r.status[i].mode == HalMode::kDamping) trip = i;
  }
  if (!trip) fail("the bridge never went from active to damping");
  const HalStatus& tripped = r.status[*trip];
  // The watchdog counts from the last command in force or, when none came after it, from the
  // activation; or the command rate tripped it (groove-bridge's StatusReporter words each event).
  unsigned long long trip_tick = 0, last_command_tick = 0;
  unsigned commands = 0, window = 0;
  const char* event = tripped.last_event.data();
  const bool rate_trip = std::sscanf(event, "active -> damping: command rate at tick %llu, %u commands in %u ticks",
                                     &trip_tick, &commands, &window) == 3;
  if (rate_trip) {
    last_command_tick = trip_tick;
    figure("commands_in_window_at_trip", commands);
    figure("command_window_ticks", window);
  } else if (std::sscanf(event, "active -> damping: watchdog at tick %llu, last command tick %llu", &trip_tick,
                         &last_command_tick) != 2 &&
             std::sscanf(event, "active -> damping: watchdog at tick %llu, activated at tick %llu, no command",
                         &trip_tick, &last_command_tick) != 2) {
    fail(std::string("the damping was not the watchdog's: ") + event);
  }
  const std::uint64_t latency = trip_tick - last_command_tick;
  if (!rate_trip) figure("damping_latency_ticks", static_cast<double>(latency));
  if (latency > o.watchdog_ticks + 1) {
    fail("damping " + std::to_string(latency) + " ticks after the last command, limit " + std::to_string(o.watchdog_ticks + 1));
  }
  // The re-activation: the first hal/status active after the trip. hal/status comes once per
  // status period, so the activation itself was up to one period earlier: the damped window ends
  // a period before that status, and the recovery's torque window starts there.
  std::optional<std::uint64_t> reactivated;
  for (std::size_t i = *trip; i < r.status.size() && !reactivated; ++i) {
    if (r.status[i].mode == HalMode::kActive) reactivated = r.status[i].tick;
  }
  const std::uint64_t status_period = r.status.size() > 1 ? r.status[1].tick - r.status[0].tick : 1;
  const std::uint64_t damped_until =
      reactivated ? (*reactivated > status_period ? *reactivated - status_period : 0) : ~0ULL;
  double sink = 0.0, tilt = 0.0;
  for (const GroundTruth& t : r.truth) {
    if (t.tick < trip_tick || t.tick >= damped_until) continue;
    sink = std::max(sink, -t.v_WB.z());
    tilt = std::max(tilt, tilt_deg(t.q_WB));
  }
  // At rest: from the first tick after which the base moves vertically slower than 1 cm/s until
  // the re-activation.
  double lowest = 1e9, trip_height = 0.0, rest_height = 0.0;
  std::optional<std::uint64_t> rest_tick;
  for (const GroundTruth& t : r.truth) {
    if (t.tick < trip_tick || t.tick >= damped_until) continue;
    if (t.tick == trip_tick) trip_height = t.p_WB.z();
    lowest = std::min(lowest, t.p_WB.z());
    if (std::abs(t.v_WB.z()) >= kRestSpeed_m_s) {
      rest_tick.reset();
    } else if (!rest_tick) {
      rest_tick = t.tick;
    }
    rest_height = t.p_WB.z();
  }
  figure("max_sink_speed_m_s", sink);
  figure("max_tilt_in_damping_deg", tilt);
  figure("lowest_base_height_m", lowest);
  figure("base_height_at_trip_m", trip_height);
  figure("rest_base_height_m", rest_height);
  if (rest_tick) figure("time_to_rest_s", static_cast<double>(*rest_tick - trip_tick) * period_s);
  if (sink > o.max_sink_speed_m_s) fail("the base sank at " + std::to_string(sink) + " m/s in damping");
  if (tilt > o.max_tilt_deg) fail("the base tilted by " + std::to_string(tilt) + " deg in damping");
  if (!o.expect_recovery) {
    if (reactivated) fail("the bridge was activated again after the trip");
    std::printf("PASS: every sample valid; damping at tick %llu (%s); lowered, still damped at the end\n", trip_tick,
                rate_trip ? "command rate" : "no fresh command");
    return 0;
  }
  if (!reactivated) fail("the bridge was not activated again after the trip");

  const TorqueStep recovery = torque_step(damped_until, ~0ULL);
  figure("crawl_max_torque_step_Nm", torque_step(0, last_command_tick).step_Nm);
  figure("recovery_max_torque_step_Nm", recovery.step_Nm);
  figure("recovery_max_torque_step_ticks_after_activation_status",
         static_cast<double>(recovery.tick) - static_cast<double>(*reactivated));
  figure("recovery_max_torque_step_joint", recovery.joint);
  if (recovery.step_Nm > o.max_torque_step_Nm) {
    fail("a joint torque stepped by " + std::to_string(recovery.step_Nm) + " N m after the re-activation");
  }
  // Standing: the CoM at the planner's standing height above the mean height of the foot centres
  // (ground truth), the quantity stand.com_height_m sets. The base height itself follows the
  // footholds, which the crawl moves up and down the walls.
  const auto standing_height = [](const GroundTruth& t) {
    double feet_z = 0.0;
    for (const auto& p : t.p_WF) feet_z += p.z() / static_cast<double>(kNumLegs);
    return t.p_WC.z() - feet_z;
  };
  const GroundTruth* stood = nullptr;  // when the crawl began, after the first stand-up
  for (const GroundTruth& t : r.truth) {
    if (r.crawl_start_tick && t.tick <= *r.crawl_start_tick) stood = &t;
  }
  const GroundTruth& last = r.truth.back();
  figure("final_base_height_m", last.p_WB.z());
  if (stood != nullptr) figure("first_stand_com_above_feet_m", standing_height(*stood));
  figure("final_com_above_feet_m", standing_height(last));
  figure("final_tilt_deg", tilt_deg(last.q_WB));
  if (std::abs(standing_height(last) - o.stand_height_m) > o.stand_tolerance_m) {
    fail("the robot did not stand again: CoM " + std::to_string(standing_height(last)) + " m above the feet, not " +
         std::to_string(o.stand_height_m) + " m");
  }
  std::printf("PASS: every sample valid; damping %llu ticks after the last command; back to standing\n",
              static_cast<unsigned long long>(latency));
  return 0;
}
