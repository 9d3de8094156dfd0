// groove-bridge: the HAL process. The loop itself — each tick k: read the driver (hal/state k,
// sim/ground_truth k), take the controller's wbc/command (lockstep: the one answering tick k),
// the system/mode requests and sim/disturbance pushes, run the SafetyLayer, write its torques to
// the driver; hal/status at bridge.status_rate_hz — is driver::BridgeLoop
// (hal/driver/include/groove/driver/bridge_loop.hpp). This shell parses the options, loads the
// parameters, makes the driver --driver names, and gives the loop its topics: DdsBridgeIo below,
// the DDS readers and writers behind driver::BridgeIo. Options and start-up: README.md.

#include <sys/mman.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include "groove/bridge/bridge_config.hpp"
#include "groove/bridge/bridge_setup.hpp"
#include "groove/driver/bridge_loop.hpp"
#include "groove/runtime/command_line.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/heartbeat.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/ports.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/reject_counter.hpp"
#include "groove/runtime/shutdown.hpp"

namespace {

using namespace groove;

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

// The bridge's topics over DDS. Entities and messages are created here once; the per-tick calls
// convert into preallocated messages and do not allocate. sim/ground_truth and sim/disturbance
// exist for a simulated driver only.
class DdsBridgeIo final : public driver::BridgeIo {
 public:
  DdsBridgeIo(runtime::Participant& participant, double period_s, bool simulated)
      : heartbeat_(participant, "groove-bridge", period_s),
        state_writer_(participant, runtime::topics::kHalState),
        status_writer_(participant, runtime::topics::kHalStatus),
        command_reader_(participant, runtime::topics::kWbcCommand),
        mode_reader_(participant, runtime::topics::kSystemMode) {
    if (simulated) {
      truth_writer_.emplace(participant, runtime::topics::kGroundTruth);
      disturbance_reader_.emplace(participant, runtime::topics::kDisturbance);
    }
  }

  bool wait_for_peers(int state_readers, std::int64_t timeout_ns) override {
    const std::chrono::nanoseconds wait(timeout_ns);
    if (!command_reader_.wait_for_publishers(1, wait) || !state_writer_.wait_for_subscribers(state_readers, wait)) {
      return false;
    }
    // The controller's readers and writers are announced together; give the reverse match a moment.
    runtime::sleep_unless_shutdown(std::chrono::milliseconds(200));
    return true;
  }
  void wait_for_mode_request(std::int64_t timeout_ns) override { mode_reader_.wait(std::chrono::nanoseconds(timeout_ns)); }

  void publish_state(const HalState& state) override {
    runtime::to_msg(state, state_msg_);
    state_writer_.publish(state_msg_);
  }
  void publish_truth(const GroundTruth& truth, std::int64_t stamp_ns) override {
    runtime::to_msg(truth, truth_msg_);
    truth_msg_.header().stamp_ns(static_cast<std::uint64_t>(stamp_ns));
    truth_writer_->publish(truth_msg_);
  }
  void publish_status(const HalStatus& status, std::int64_t stamp_ns) override {
    runtime::to_msg(status, status_msg_);
    status_msg_.header().stamp_ns(static_cast<std::uint64_t>(stamp_ns));
    status_writer_.publish(status_msg_);
  }
  void heartbeat_state(ProcessState state) override { heartbeat_.set_state(state); }
  void heartbeat_tick(std::uint64_t tick) override { heartbeat_.set_last_tick(tick); }

  driver::Take take_command(JointCommand& command, driver::CommandReject& reject) override {
    if (!command_reader_.take(command_msg_)) return driver::Take::kNone;
    const runtime::ConversionResult result = runtime::from_msg(command_msg_, command);
    if (result.ok()) return driver::Take::kTaken;
    reject = {command_msg_.header().tick(), result.field, runtime::to_string(result.status)};
    return driver::Take::kRejected;
  }
  std::optional<std::uint64_t> newest_command_tick_received() const override {
    return command_reader_.newest_received_tick();
  }
  std::optional<std::uint64_t> newest_state_tick_sent() const override { return state_writer_.newest_written_tick(); }
  bool command_writer_matched() const override { return command_reader_.matched_publishers() > 0; }
  void wait_for_command(std::int64_t timeout_ns) override { command_reader_.wait(std::chrono::nanoseconds(timeout_ns)); }

  bool take_mode_request(driver::ModeRequestSample& request) override {
    while (mode_reader_.take(mode_msg_)) {
      const runtime::ConversionResult result = runtime::from_msg(mode_msg_, request.request);
      if (!result.ok()) {
        request_rejects_.reject(result, mode_msg_.header().tick());
        continue;
      }
      request.requester = mode_msg_.requester().c_str();
      request.reason = mode_msg_.reason().c_str();
      return true;
    }
    return false;
  }
  bool take_disturbance(Disturbance& disturbance) override {
    while (disturbance_reader_ && disturbance_reader_->take(disturbance_msg_)) {
      const runtime::ConversionResult result = runtime::from_msg(disturbance_msg_, disturbance);
      if (result.ok()) return true;
      disturbance_rejects_.reject(result, disturbance_msg_.header().tick());
    }
    return false;
  }

  bool stop_requested() const override { return runtime::shutdown_requested(); }
  void log(driver::LogLevel level, const char* text) override {
    switch (level) {
      case driver::LogLevel::kInfo: GROOVE_LOG_INFO("%s", text); break;
      case driver::LogLevel::kWarn: GROOVE_LOG_WARN("%s", text); break;
      case driver::LogLevel::kError: GROOVE_LOG_ERROR("%s", text); break;
    }
  }

 private:
  runtime::HeartbeatPublisher heartbeat_;
  runtime::Publisher<msg::HalState> state_writer_;
  runtime::Publisher<msg::HalStatus> status_writer_;
  std::optional<runtime::Publisher<msg::GroundTruth>> truth_writer_;
  runtime::Subscriber<msg::WbcCommand> command_reader_;
  runtime::Subscriber<msg::ModeRequest> mode_reader_;
  std::optional<runtime::Subscriber<msg::Disturbance>> disturbance_reader_;
  msg::HalState state_msg_;
  msg::HalStatus status_msg_;
  msg::GroundTruth truth_msg_;
  msg::WbcCommand command_msg_;
  msg::ModeRequest mode_msg_;
  msg::Disturbance disturbance_msg_;
  runtime::RejectCounter request_rejects_{"system/mode"}, disturbance_rejects_{"sim/disturbance"};
};

int bridge_main(const runtime::CommandLine& command_line) {
  const std::string driver_name = command_line.value("driver").value_or("sim");
  const auto& drivers = bridge::drivers();
  if (drivers.find(driver_name) == nullptr) {
    throw runtime::UsageError("--driver '" + driver_name + "': unknown driver; the known drivers are " +
                              drivers.known());
  }
  const std::string clock_name = command_line.value("clock").value_or("lockstep");
  if (clock_name != "lockstep" && clock_name != "realtime") {
    throw runtime::UsageError("--clock '" + clock_name + "': must be 'lockstep' or 'realtime'");
  }
  const auto clock = clock_name == "lockstep" ? driver::ClockMode::kLockstep : driver::ClockMode::kRealtime;
  bridge::BridgeOverrides overrides;
  if (const auto start = command_line.value("start")) overrides.start = bridge::parse_start_pose(*start);
  if (command_line.has("rate")) overrides.rate_hz = parse_number(command_line, "rate", 0.0);
  const double duration_s = parse_number(command_line, "duration-s", 0.0);
  if (!(duration_s >= 0.0)) throw runtime::UsageError("--duration-s must be >= 0 (0: until SIGINT)");

  const bridge::LoadedBridge loaded = bridge::load_bridge(command_line.parameters(), overrides);
  const double period_s = 1.0 / loaded.config.rate_hz;
  bridge::log_start(loaded, driver_name, clock);
  const std::unique_ptr<driver::RobotDriver> robot = drivers.make(driver_name, loaded);
  if (robot->configure({period_s, ""}) != driver::DriverStatus::kOk ||
      robot->activate() != driver::DriverStatus::kOk) {
    throw std::runtime_error(driver_name + " driver: " + std::string(robot->last_error()));
  }
  const bool simulated = dynamic_cast<const driver::SimulatedDriver*>(robot.get()) != nullptr;
  if (command_line.has("print-ports")) {
    // The bridge is the chain's clock: hal/state k+1 follows from the wbc/command of tick k.
    // system/mode and sim/disturbance are requests, taken whenever they come.
    const runtime::InputDecl command{runtime::topics::kWbcCommand.name, 1};
    if (simulated) {
      runtime::print_ports(stdout, {command},
                           {runtime::topics::kHalState.name, runtime::topics::kHalStatus.name,
                            runtime::topics::kGroundTruth.name});
    } else {
      runtime::print_ports(stdout, {command}, {runtime::topics::kHalState.name, runtime::topics::kHalStatus.name});
    }
    return 0;
  }

  runtime::Participant participant(command_line.dds_options(), "groove-bridge");
  DdsBridgeIo io(participant, period_s, simulated);
  driver::MonotonicClock wall_clock;
  driver::BridgeLoop loop(bridge::loop_config(loaded.config, clock, duration_s), *robot, io, wall_clock);

  if (clock == driver::ClockMode::kRealtime && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    GROOVE_LOG_WARN("mlockall failed: page faults may cause overruns");
  }
  loop.run();
  robot->deactivate();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "groove-bridge", argc, argv,
      "groove-bridge --config FILE [--driver NAME] [--clock lockstep|realtime] [--rate HZ] [--start resting|standing] "
      "[--duration-s S] [options]",
      {{"driver", groove::runtime::OptionKind::kValue,
        "robot back end, one of: " + groove::bridge::drivers().known() + " (default 'sim')"},
       {"clock", groove::runtime::OptionKind::kValue,
        "'lockstep' (default: tick k+1 after the command of tick k) or 'realtime' (wall-clock pacing)"},
       {"rate", groove::runtime::OptionKind::kValue, "HAL rate in Hz (default bridge.rate_hz, 1000)"},
       {"start", groove::runtime::OptionKind::kValue, "initial pose 'resting' or 'standing' (default bridge.start)"},
       {"duration-s", groove::runtime::OptionKind::kValue, "stop after this much simulated time (0: until SIGINT)"},
       {"print-ports", groove::runtime::OptionKind::kFlag,
        "print the inputs (topic, lag, kind) and outputs of this process's per-tick chain and exit"}},
      bridge_main);
}
