// groove-exchange: two processes play the two ends of the per-tick chain over DDS and check that
// every sample crosses exactly. `--role state` publishes hal/state for ticks 0..N-1, each only
// after the wbc/command answering the previous tick arrived (lockstep, as the bridge runs);
// `--role command` answers each state with a wbc/command. Each side checks that every tick came
// once, in order, with every field bit-exact and the writer's sequence numbers contiguous.
// Used by the multi-process tests and `make demo`, and to check a DDS set-up between computers.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "exchange_messages.hpp"
#include "groove/runtime/command_line.hpp"
#include "groove/runtime/heartbeat.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/shutdown.hpp"

namespace {

using namespace groove;
using namespace std::chrono_literals;

struct ExchangeConfig {
  std::int64_t messages = 0;
  int subscribers = 1;  // readers each writer waits for before tick 0 (a recorder makes it 2)
  std::chrono::nanoseconds reply_timeout{};
  std::chrono::nanoseconds discovery_timeout{};
};

ExchangeConfig load_config(const runtime::Parameters& parameters) {
  ExchangeConfig config;
  config.messages = parameters.get_int("exchange.messages", 1, 10'000'000);
  config.subscribers = static_cast<int>(parameters.get_int("exchange.subscribers", 1, 1, 16));
  config.reply_timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(parameters.get_double("exchange.reply_timeout_s", {1e-3, 600.0})));
  config.discovery_timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(parameters.get_double("exchange.discovery_timeout_s", {0.1, 600.0})));
  parameters.require_all_used();
  return config;
}

template <class Writer, class Reader>
void wait_for_peer(Writer& writer, Reader& reader, const ExchangeConfig& config) {
  const auto timeout = config.discovery_timeout;
  if (!writer.wait_for_subscribers(config.subscribers, timeout) || !reader.wait_for_publishers(1, timeout)) {
    throw std::runtime_error("no peer discovered within the discovery timeout");
  }
}

// Waits for the next sample of `reader`; false on timeout or shutdown.
template <class Reader, class Message>
bool receive(Reader& reader, Message& sample, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!runtime::shutdown_requested()) {
    if (reader.take(sample)) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    reader.wait(std::min<std::chrono::nanoseconds>(deadline - now, 100ms));
  }
  return false;
}

int run_state_side(runtime::Participant& participant, runtime::HeartbeatPublisher& heartbeat,
                   const ExchangeConfig& config) {
  runtime::Publisher<msg::HalState> states(participant, runtime::topics::kHalState);
  runtime::Subscriber<msg::WbcCommand> commands(participant, runtime::topics::kWbcCommand);
  heartbeat.set_state(ProcessState::kReady);
  wait_for_peer(states, commands, config);
  heartbeat.set_state(ProcessState::kRunning);

  std::vector<double> round_trip_us;
  round_trip_us.reserve(static_cast<std::size_t>(config.messages));
  msg::WbcCommand reply;
  for (std::uint64_t tick = 0; tick < static_cast<std::uint64_t>(config.messages); ++tick) {
    msg::HalState state = exchange::make_state(tick);
    const auto sent = std::chrono::steady_clock::now();
    if (!states.publish(state)) throw std::runtime_error("hal/state tick " + std::to_string(tick) + " not written");
    if (!receive(commands, reply, config.reply_timeout)) {
      if (runtime::shutdown_requested()) return 130;
      throw std::runtime_error("no wbc/command for tick " + std::to_string(tick) + " within the reply timeout");
    }
    round_trip_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - sent).count());
    if (const char* field = exchange::first_difference(reply, exchange::make_command(tick))) {
      throw std::runtime_error("wbc/command for tick " + std::to_string(tick) + ": field " + field +
                               " differs (received tick " + std::to_string(reply.header().tick()) + ")");
    }
    if (reply.header().sequence_number() != tick) {
      throw std::runtime_error("wbc/command sequence number " + std::to_string(reply.header().sequence_number()) +
                               " where " + std::to_string(tick) + " was due");
    }
    heartbeat.set_last_tick(tick);
  }
  std::sort(round_trip_us.begin(), round_trip_us.end());
  const auto percentile = [&](double p) {
    return round_trip_us[static_cast<std::size_t>(p * static_cast<double>(round_trip_us.size() - 1))];
  };
  GROOVE_LOG_INFO("exchange ok: %lld hal/state sent, %lld wbc/command received in order, bit-exact; "
                  "round trip median %.1f us, p99 %.1f us, max %.1f us; lost %d",
                  static_cast<long long>(config.messages), static_cast<long long>(config.messages),
                  percentile(0.5), percentile(0.99), round_trip_us.back(), commands.lost_samples());
  // Let the last reply's acknowledgement go out before the writer disappears.
  runtime::sleep_unless_shutdown(100ms);
  return 0;
}

int run_command_side(runtime::Participant& participant, runtime::HeartbeatPublisher& heartbeat,
                     const ExchangeConfig& config) {
  runtime::Publisher<msg::WbcCommand> commands(participant, runtime::topics::kWbcCommand);
  runtime::Subscriber<msg::HalState> states(participant, runtime::topics::kHalState);
  heartbeat.set_state(ProcessState::kReady);
  wait_for_peer(commands, states, config);
  heartbeat.set_state(ProcessState::kRunning);

  msg::HalState state;
  for (std::uint64_t tick = 0; tick < static_cast<std::uint64_t>(config.messages); ++tick) {
    if (!receive(states, state, config.reply_timeout + config.discovery_timeout)) {
      if (runtime::shutdown_requested()) return 130;
      throw std::runtime_error("no hal/state for tick " + std::to_string(tick));
    }
    if (state.header().tick() != tick) {
      throw std::runtime_error("hal/state tick " + std::to_string(state.header().tick()) + " arrived where tick " +
                               std::to_string(tick) + " was due (lost, duplicated or reordered)");
    }
    if (const char* field = exchange::first_difference(state, exchange::make_state(tick))) {
      throw std::runtime_error("hal/state tick " + std::to_string(tick) + ": field " + field + " differs");
    }
    if (state.header().sequence_number() != tick) {
      throw std::runtime_error("hal/state sequence number " + std::to_string(state.header().sequence_number()) +
                               " where " + std::to_string(tick) + " was due");
    }
    msg::WbcCommand reply = exchange::make_command(tick);
    if (!commands.publish(reply)) throw std::runtime_error("wbc/command tick " + std::to_string(tick) + " not written");
    heartbeat.set_last_tick(tick);
  }
  GROOVE_LOG_INFO("exchange ok: %lld hal/state received once each, in order, bit-exact; lost %d",
                  static_cast<long long>(config.messages), states.lost_samples());
  runtime::sleep_unless_shutdown(200ms);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "groove-exchange", argc, argv, "groove-exchange --role state|command --config FILE [options]",
      {{"role", groove::runtime::OptionKind::kValue, "state (plays the bridge) or command (plays the controller)"}},
      [](const groove::runtime::CommandLine& command_line) {
        const auto role = command_line.value("role");
        if (!role || (*role != "state" && *role != "command")) {
          throw groove::runtime::UsageError("--role must be 'state' or 'command'");
        }
        const auto parameters = command_line.parameters();
        const ExchangeConfig config = load_config(parameters);
        GROOVE_LOG_INFO("parameters (%s):\n%s", parameters.source().c_str(), parameters.describe().c_str());
        groove::runtime::Participant participant(command_line.dds_options(), "groove-exchange-" + *role);
        groove::runtime::HeartbeatPublisher heartbeat(participant, "groove-exchange-" + *role, 0.0);
        return *role == "state" ? run_state_side(participant, heartbeat, config)
                                : run_command_side(participant, heartbeat, config);
      });
}
