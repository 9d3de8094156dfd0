// groove-bridge: the HAL process. Each tick k: read the driver (hal/state k, sim/ground_truth k),
// take the controller's wbc/command (lockstep: the one answering tick k), the system/mode
// requests and sim/disturbance pushes, run the SafetyLayer, write its torques to the driver
// (the simulated robot then advances to tick k+1). hal/status at bridge.status_rate_hz.
// Options and start-up sequence: apps/groove-bridge/README.md.

#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "groove/bridge/bridge_config.hpp"
#include "groove/bridge/status_report.hpp"
#include "groove/driver/safety_layer.hpp"
#include "groove/runtime/command_line.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/heartbeat.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/reject_counter.hpp"
#include "groove/runtime/shutdown.hpp"
#include "groove/sim/sim_driver.hpp"

namespace {

using namespace groove;

enum class ClockMode { kLockstep, kRealtime };

std::int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

timespec to_timespec(std::int64_t ns) {
  return {static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

double parse_number(const runtime::CommandLine& command_line, const char* option, double fallback) {
  const auto text = command_line.value(option);
  if (!text) return fallback;
  char* end = nullptr;
  const double value = std::strtod(text->c_str(), &end);
  if (end == text->c_str() || *end != '\0' || !std::isfinite(value)) {
    throw runtime::UsageError(std::string("--") + option + " '" + *text + "': not a number");
  }
  return value;
}

// Logs the first of a kind and then every 1000th, so a flood of timeouts does not flood the log.
bool log_now(std::uint64_t count) { return count == 1 || count % 1000 == 0; }

int bridge_main(const runtime::CommandLine& command_line) {
  const std::string driver_name = command_line.value("driver").value_or("sim");
  if (driver_name != "sim") throw runtime::UsageError("--driver '" + driver_name + "': the only driver is 'sim'");
  const std::string clock_name = command_line.value("clock").value_or("lockstep");
  if (clock_name != "lockstep" && clock_name != "realtime") {
    throw runtime::UsageError("--clock '" + clock_name + "': must be 'lockstep' or 'realtime'");
  }
  const ClockMode clock = clock_name == "lockstep" ? ClockMode::kLockstep : ClockMode::kRealtime;
  bridge::BridgeOverrides overrides;
  if (const auto start = command_line.value("start")) overrides.start = bridge::parse_start_pose(*start);
  if (command_line.has("rate")) overrides.rate_hz = parse_number(command_line, "rate", 0.0);
  const double duration_s = parse_number(command_line, "duration-s", 0.0);
  if (!(duration_s >= 0.0)) throw runtime::UsageError("--duration-s must be >= 0 (0: until SIGINT)");

  const runtime::Parameters parameters = command_line.parameters();
  bridge::LoadedBridge loaded = bridge::load_bridge(parameters, overrides);
  const bridge::BridgeConfig& config = loaded.config;
  const double period_s = 1.0 / config.rate_hz;
  const auto period_ns = static_cast<std::int64_t>(std::llround(period_s * 1e9));
  for (std::size_t begin = 0, end = 0; begin < loaded.description.size(); begin = end + 1) {
    end = std::min(loaded.description.find('\n', begin), loaded.description.size());
    GROOVE_LOG_INFO("  %s", loaded.description.substr(begin, end - begin).c_str());
  }
  GROOVE_LOG_INFO("driver sim, clock %s, %.1f Hz, start %s, watchdog %u ticks, at least %u commands in %u ticks, "
                  "lowering %u ticks, activation blend %u ticks, terrain of %d surfaces",
                  clock_name.c_str(), config.rate_hz, bridge::to_string(config.start), config.safety.watchdog_ticks,
                  config.safety.min_commands_in_window, config.safety.command_window_ticks, config.safety.lowering_ticks,
                  config.safety.activation_blend_ticks, config.sim.terrain.size());
  const sim::InitialPose& start = config.sim.initial_pose;
  const Eigen::Vector3d rpy_deg = start.rpy_rad * 180.0 / M_PI;
  const JointVector& q0 = start.q_rad;
  GROOVE_LOG_INFO("start pose on the terrain: base roll %.2f pitch %.2f yaw %.2f deg; joints (rad) LF %.4f %.4f %.4f, "
                  "RF %.4f %.4f %.4f, LH %.4f %.4f %.4f, RH %.4f %.4f %.4f",
                  rpy_deg.x(), rpy_deg.y(), rpy_deg.z(), q0[0], q0[1], q0[2], q0[3], q0[4], q0[5], q0[6], q0[7], q0[8],
                  q0[9], q0[10], q0[11]);

  sim::SimDriver driver(loaded.model, loaded.joint_map, config.sim);
  if (driver.configure({period_s, ""}) != driver::DriverStatus::kOk ||
      driver.activate() != driver::DriverStatus::kOk) {
    throw std::runtime_error("sim driver: " + std::string(driver.last_error()));
  }
  driver::SafetyLayer safety(config.safety);
  bridge::StatusReporter reporter(config.safety);

  runtime::Participant participant(command_line.dds_options(), "groove-bridge");
  runtime::HeartbeatPublisher heartbeat(participant, "groove-bridge", period_s);
  runtime::Publisher<msg::HalState> state_writer(participant, runtime::topics::kHalState);
  runtime::Publisher<msg::HalStatus> status_writer(participant, runtime::topics::kHalStatus);
  runtime::Publisher<msg::GroundTruth> truth_writer(participant, runtime::topics::kGroundTruth);
  runtime::Subscriber<msg::WbcCommand> command_reader(participant, runtime::topics::kWbcCommand);
  runtime::Subscriber<msg::ModeRequest> mode_reader(participant, runtime::topics::kSystemMode);
  runtime::Subscriber<msg::Disturbance> disturbance_reader(participant, runtime::topics::kDisturbance);

  if (clock == ClockMode::kRealtime && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    GROOVE_LOG_WARN("mlockall failed: page faults may cause overruns");
  }

  // Messages and plain values live here for the whole run: nothing is allocated per tick.
  msg::HalState state_msg;
  msg::HalStatus status_msg;
  msg::GroundTruth truth_msg;
  msg::WbcCommand command_msg;
  msg::ModeRequest mode_msg;
  msg::Disturbance disturbance_msg;
  HalState state;
  GroundTruth truth;
  JointCommand command, incoming;
  Disturbance disturbance;
  std::array<ModeRequest, 16> requests{};
  const std::chrono::nanoseconds lockstep_timeout(static_cast<std::int64_t>(config.lockstep_timeout_s * 1e9));
  const auto status_every = static_cast<std::uint64_t>(std::max(1.0, std::round(config.rate_hz / config.status_rate_hz)));
  const auto last_tick = static_cast<std::uint64_t>(std::llround(duration_s * config.rate_hz));
  runtime::RejectCounter command_rejects("wbc/command"), request_rejects("system/mode"),
      disturbance_rejects("sim/disturbance");
  std::uint64_t lockstep_timeouts = 0, driver_failures = 0, disturbances_refused = 0;
  bool driver_fault = false;
  // Takes the waiting system/mode requests into requests[count...].
  const auto take_requests = [&](std::uint64_t k, std::size_t& count) {
    while (mode_reader.take(mode_msg)) {
      ModeRequest request{};
      const runtime::ConversionResult result = runtime::from_msg(mode_msg, request);
      if (!result.ok()) {
        request_rejects.reject(result, mode_msg.header().tick());
        continue;
      }
      if (count == requests.size()) {
        GROOVE_LOG_WARN("tick %llu: more than %zu system/mode requests, %s dropped", static_cast<unsigned long long>(k),
                        requests.size(), bridge::to_string(request));
        continue;
      }
      requests[count++] = request;
      reporter.on_mode_request(request, mode_msg.requester().c_str(), mode_msg.reason().c_str());
      GROOVE_LOG_INFO("tick %llu: %s requested by %s (%s)", static_cast<unsigned long long>(k),
                      bridge::to_string(request), mode_msg.requester().c_str(), mode_msg.reason().c_str());
    }
  };
  std::size_t carried_requests = 0;  // taken before tick 0, handled at tick 0
  heartbeat.set_state(ProcessState::kReady);
  GROOVE_LOG_INFO("running%s", duration_s > 0.0 ? " for a fixed duration" : " until SIGINT");

  if (config.start_wait_s > 0.0) {
    const auto wait = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(config.start_wait_s));
    if (command_reader.wait_for_publishers(1, wait) &&
        state_writer.wait_for_subscribers(config.start_readers, wait)) {
      // The controller's readers and writers are announced together; give the reverse match a moment.
      runtime::sleep_unless_shutdown(std::chrono::milliseconds(200));
      GROOVE_LOG_INFO("%s: controller and %d hal/state reader(s) matched", clock_name.c_str(), config.start_readers);
    } else {
      GROOVE_LOG_WARN("%s: no controller and %d hal/state reader(s) within %.1f s: running on without",
                      clock_name.c_str(), config.start_readers, config.start_wait_s);
    }
  }
  if (config.start_on_activation) {
    // Sim time starts when the operator activates: the activation is handled at tick 0 whatever
    // the wall-clock timing, so a lockstep run is the same run every time, and in real time the
    // simulated robot is not left to idle's damping while the activation is on its way.
    const auto give_up = std::chrono::steady_clock::now() +
                         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(config.start_wait_s));
    const auto activation_taken = [&] {
      for (std::size_t i = 0; i < carried_requests; ++i) {
        if (requests[i] == ModeRequest::kActivate) return true;
      }
      return false;
    };
    while (!runtime::shutdown_requested() && !activation_taken() && std::chrono::steady_clock::now() < give_up) {
      mode_reader.wait(std::chrono::milliseconds(50));
      take_requests(0, carried_requests);
    }
    if (activation_taken()) {
      GROOVE_LOG_INFO("%s: activation received, starting at tick 0", clock_name.c_str());
    } else if (!runtime::shutdown_requested()) {
      GROOVE_LOG_WARN("%s: no activation within %.1f s: starting in damping", clock_name.c_str(), config.start_wait_s);
    }
  }
  const std::int64_t wall_start_ns = monotonic_ns();
  std::int64_t deadline_ns = wall_start_ns;
  std::int64_t previous_start_ns = wall_start_ns;
  std::uint64_t k = 0;
  for (; !runtime::shutdown_requested() && (last_tick == 0 || k < last_tick); ++k) {
    const std::int64_t start_ns = monotonic_ns();
    if (k > 0) reporter.on_period(static_cast<double>(start_ns - previous_start_ns) * 1e-9);
    previous_start_ns = start_ns;

    // Sensors of tick k.
    const bool read_ok = driver.read(state) == driver::DriverStatus::kOk;
    state.tick = k;
    state.stamp_ns = clock == ClockMode::kLockstep ? static_cast<std::int64_t>(k) * period_ns : start_ns;
    if (read_ok) {
      runtime::to_msg(state, state_msg);
      state_writer.publish(state_msg);
      truth = driver.ground_truth();
      truth.tick = k;
      runtime::to_msg(truth, truth_msg);
      truth_msg.header().stamp_ns(static_cast<std::uint64_t>(state.stamp_ns));
      truth_writer.publish(truth_msg);
    }
    driver_fault = driver_fault || !read_ok;

    // The controller's command: in lockstep the one answering the newest hal/state put on the wire
    // (tick k; older when fault injection dropped or held back hal/state k, then perhaps none to
    // wait for), while a wbc/command writer is matched; else the freshest. The wait ends when a
    // command for that tick or newer came from DDS, valid or not and whatever fault injection
    // does to it next (runtime/fault_injection.hpp). Of several commands taken in one tick the one
    // answering the newest tick is kept: a reordered older one is counted as stale.
    const std::optional<std::uint64_t> awaited = state_writer.newest_written_tick();
    const bool wait = clock == ClockMode::kLockstep && command_reader.matched_publishers() > 0 && awaited;
    const auto wait_until = std::chrono::steady_clock::now() + lockstep_timeout;
    bool have_command = false;
    for (;;) {
      while (command_reader.take(command_msg)) {
        const std::uint64_t tick = command_msg.header().tick();
        const runtime::ConversionResult result = runtime::from_msg(command_msg, incoming);
        if (!result.ok()) {
          reporter.on_conversion_reject(tick, result.field, runtime::to_string(result.status));
          command_rejects.reject(result, tick);
        } else if (have_command && incoming.tick < command.tick) {
          command_rejects.reject_stale(tick);
        } else {
          command = incoming;
          have_command = true;
        }
      }
      const auto received = command_reader.newest_received_tick();
      if (!wait || (received && *received >= *awaited)) break;
      const auto now = std::chrono::steady_clock::now();
      if (now >= wait_until) {
        if (log_now(++lockstep_timeouts)) {
          GROOVE_LOG_WARN("tick %llu: no wbc/command within %.3f s (%llu lockstep timeouts)",
                          static_cast<unsigned long long>(k), config.lockstep_timeout_s,
                          static_cast<unsigned long long>(lockstep_timeouts));
        }
        break;
      }
      command_reader.wait(wait_until - now);
    }

    std::size_t request_count = carried_requests;
    carried_requests = 0;
    take_requests(k, request_count);
    while (disturbance_reader.take(disturbance_msg)) {
      const runtime::ConversionResult result = runtime::from_msg(disturbance_msg, disturbance);
      if (!result.ok()) {
        disturbance_rejects.reject(result, disturbance_msg.header().tick());
        continue;
      }
      const sim::DisturbanceStatus status = driver.add_disturbance(disturbance);
      if (status == sim::DisturbanceStatus::kOk) {
        GROOVE_LOG_INFO("tick %llu: disturbance on %s for %.3f s", static_cast<unsigned long long>(k),
                        disturbance.body.data(), disturbance.duration_s);
      } else if (log_now(++disturbances_refused)) {
        GROOVE_LOG_WARN("sim/disturbance on '%s' refused: %s", disturbance.body.data(), sim::to_string(status).data());
      }
    }

    const driver::SafetyInputs inputs{have_command ? &command : nullptr, {requests.data(), request_count}, driver_fault};
    const driver::SafetyOutput& out = safety.step(state, inputs);
    if (reporter.on_step(out, inputs.command)) {
      GROOVE_LOG_INFO("tick %llu: %s", static_cast<unsigned long long>(k), reporter.last_event());
    }
    heartbeat.set_state(out.status.mode == HalMode::kActive  ? ProcessState::kRunning
                        : out.status.mode == HalMode::kFault ? ProcessState::kFault
                                                             : ProcessState::kReady);
    if (driver.write(out.torque) != driver::DriverStatus::kOk) {
      driver_fault = true;
      if (log_now(++driver_failures)) GROOVE_LOG_ERROR("driver: %s", std::string(driver.last_error()).c_str());
    }
    heartbeat.set_last_tick(k);

    if (k % status_every == 0) {
      const HalStatus& status = reporter.report(out);
      runtime::to_msg(status, status_msg);
      status_msg.header().stamp_ns(static_cast<std::uint64_t>(state.stamp_ns));
      status_writer.publish(status_msg);
    }

    if (clock == ClockMode::kRealtime) {
      deadline_ns += period_ns;
      const std::int64_t end_ns = monotonic_ns();
      if (end_ns > deadline_ns) {
        reporter.on_overrun();
        deadline_ns = end_ns;           // re-anchor instead of bursting to catch up
      } else {
        const timespec wake = to_timespec(deadline_ns);
        clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr);
      }
    }
  }

  heartbeat.set_state(ProcessState::kStopping);
  const double wall_s = static_cast<double>(monotonic_ns() - wall_start_ns) * 1e-9;
  const driver::SafetyOutput& last = safety.output();
  GROOVE_LOG_INFO("stopping after %llu ticks (%.3f s simulated, %.3f s wall, %.1fx real time): mode %s, "
                  "%u watchdog trips, %u rejected commands (%u by the conversion), %u overruns, "
                  "%llu lockstep timeouts, %llu driver failures, %llu stale commands ignored; last event: %s",
                  static_cast<unsigned long long>(k), driver.time_s(), wall_s, driver.time_s() / wall_s,
                  groove::to_string(last.status.mode), last.status.watchdog_trips,
                  last.status.rejected_commands + reporter.conversion_rejects(), reporter.conversion_rejects(),
                  reporter.overruns(), static_cast<unsigned long long>(lockstep_timeouts),
                  static_cast<unsigned long long>(driver_failures),
                  static_cast<unsigned long long>(command_rejects.stale()), reporter.last_event());
  // A final status with the end state, for tools that sample hal/status.
  runtime::to_msg(reporter.report(last), status_msg);
  status_writer.publish(status_msg);
  driver.deactivate();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "groove-bridge", argc, argv,
      "groove-bridge --config FILE [--driver sim] [--clock lockstep|realtime] [--rate HZ] [--start resting|standing] "
      "[--duration-s S] [options]",
      {{"driver", groove::runtime::OptionKind::kValue, "robot back end: 'sim' (the simulated plant; default)"},
       {"clock", groove::runtime::OptionKind::kValue,
        "'lockstep' (default: tick k+1 after the command of tick k) or 'realtime' (wall-clock pacing)"},
       {"rate", groove::runtime::OptionKind::kValue, "HAL rate in Hz (default bridge.rate_hz, 1000)"},
       {"start", groove::runtime::OptionKind::kValue, "initial pose 'resting' or 'standing' (default bridge.start)"},
       {"duration-s", groove::runtime::OptionKind::kValue, "stop after this much simulated time (0: until SIGINT)"}},
      bridge_main);
}
