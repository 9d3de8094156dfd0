// Test observer for the bridge: watches hal/status and hal/state and checks, in order,
//   1. the bridge is active and has counted at least --expect-rejected rejected commands
//      (then prints "probe: ready" so the test can kill the commander);
//   2. the watchdog sent it to damping: hal/status mode damping, one trip, and its last_event
//      shows the trip tick at most watchdog limit + 1 ticks after the last accepted command;
//   3. --settle-ticks ticks after the trip the joints are at rest (|q̇| < 0.05 rad/s over the last
//      100 ticks) and no hal/state sample held a NaN or Inf during the whole run.
// Exit 0 when all hold; 1 with the failed check otherwise.
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "groove/runtime/command_line.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/shutdown.hpp"

namespace {

using namespace groove;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

int probe_main(const runtime::CommandLine& command_line) {
  const auto number = [&](const char* name, std::uint64_t fallback) {
    const auto text = command_line.value(name);
    return text ? std::strtoull(text->c_str(), nullptr, 10) : fallback;
  };
  const std::uint64_t expect_rejected = number("expect-rejected", 1);
  const std::uint64_t settle_ticks = number("settle-ticks", 2000);
  const auto phase_timeout = std::chrono::seconds(number("phase-timeout-s", 60));

  runtime::Participant participant(command_line.dds_options(), "bridge-probe");
  runtime::Subscriber<msg::HalStatus> status_reader(participant, runtime::topics::kHalStatus);
  runtime::Subscriber<msg::HalState> state_reader(participant, runtime::topics::kHalState);
  msg::HalStatus status_msg;
  msg::HalState state_msg;
  HalStatus status;
  HalState state;

  enum class Phase { kActive, kDamping, kSettle, kDone } phase = Phase::kActive;
  auto phase_start = Clock::now();
  std::uint64_t bad_states = 0, states = 0, trip_tick = 0, ticks_at_rest = 0;
  while (!runtime::shutdown_requested() && phase != Phase::kDone) {
    if (Clock::now() - phase_start > phase_timeout) {
      std::printf("probe: FAIL: phase %d timed out; last status mode %d trips %u rejected %u event '%s'\n",
                  static_cast<int>(phase), static_cast<int>(status.mode), status.watchdog_trips,
                  status.rejected_commands, status.last_event.data());
      return 1;
    }
    state_reader.wait(10ms);
    while (state_reader.take(state_msg)) {
      ++states;
      if (!runtime::from_msg(state_msg, state).ok()) {
        ++bad_states;
        continue;
      }
      if (phase == Phase::kSettle && state.tick > trip_tick + settle_ticks - 100) {
        if (state.qd_rad_s.cwiseAbs().maxCoeff() < 0.05) ++ticks_at_rest;
        if (state.tick >= trip_tick + settle_ticks) {
          const bool ok = bad_states == 0 && ticks_at_rest >= 95;
          std::printf("probe: %s: %" PRIu64 " hal/state samples, %" PRIu64 " with NaN/Inf; %" PRIu64
                      " of the last 100 ticks at rest; final |qd|max %.4f rad/s, mode %d\n",
                      ok ? "settled" : "FAIL", states, bad_states, ticks_at_rest,
                      state.qd_rad_s.cwiseAbs().maxCoeff(), static_cast<int>(status.mode));
          if (!ok || status.mode != HalMode::kDamping) return 1;
          phase = Phase::kDone;
        }
      }
    }
    while (status_reader.take(status_msg)) {
      if (!runtime::from_msg(status_msg, status).ok()) continue;
      if (phase == Phase::kActive && status.mode == HalMode::kActive && status.rejected_commands >= expect_rejected) {
        std::printf("probe: ready: active at tick %" PRIu64 ", %u rejected commands, last event '%s'\n", status.tick,
                    status.rejected_commands, status.last_event.data());
        std::fflush(stdout);
        phase = Phase::kDamping;
        phase_start = Clock::now();
      } else if (phase == Phase::kDamping && status.mode == HalMode::kDamping) {
        unsigned long long trip = 0, last = 0;
        unsigned limit = 0;
        const char* text = status.last_event.data();
        const char* at = std::strstr(text, "watchdog at tick ");
        if (status.watchdog_trips != 1 || at == nullptr ||
            std::sscanf(at, "watchdog at tick %llu, last command tick %llu, limit %u", &trip, &last,
                        &limit) != 3) {
          std::printf("probe: FAIL: damping without a watchdog trip: trips %u, event '%s'\n", status.watchdog_trips, text);
          return 1;
        }
        std::printf("probe: damping: watchdog trip at tick %llu, last accepted command for tick %llu, limit %u ticks\n",
                    trip, last, limit);
        if (trip - last > limit + 1ull) {
          std::printf("probe: FAIL: the trip came %llu ticks after the last command, limit %u\n", trip - last, limit);
          return 1;
        }
        trip_tick = trip;
        phase = Phase::kSettle;
        phase_start = Clock::now();
      }
    }
  }
  return phase == Phase::kDone ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "bridge-probe", argc, argv, "bridge_probe [--expect-rejected N] [--settle-ticks N] [--phase-timeout-s S]",
      {{"expect-rejected", groove::runtime::OptionKind::kValue, "rejected commands to see before 'ready'"},
       {"settle-ticks", groove::runtime::OptionKind::kValue, "ticks after the trip at which the joints must be at rest"},
       {"phase-timeout-s", groove::runtime::OptionKind::kValue, "wall-clock bound of each phase"}},
      probe_main);
}
