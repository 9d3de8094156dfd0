#pragma once
// How the bridge loop (bridge_loop.hpp) talks to the world outside the robot: BridgeIo carries
// the topics of the HAL process, LoopClock the time. Both are plain C++ over the types of
// components/types: groove-bridge implements BridgeIo with its DDS readers and writers
// (apps/groove-bridge/main.cpp), the unit tests with a fake (tests/unit/driver/bridge_loop_test.cpp).
//
// @system BridgeIo (what the loop calls, and when)
//   start-up       wait_for_peers(n, timeout)   true once a `wbc/command` writer and n
//                                               `hal/state` readers are matched (may block)
//                  wait_for_mode_request(t)     block until a `system/mode` sample is there or t passes
//   every tick     publish_state(s)             `hal/state`, header tick s.tick, stamp s.stamp_ns
//                  publish_truth(g, stamp)      `sim/ground_truth` (simulated drivers only)
//                  take_command(cmd, reject)    the oldest unread `wbc/command`: kTaken (converted
//                                               into cmd), kRejected (the conversion refused it:
//                                               reject says why), kNone (none left)
//                  newest_command_tick_received()  header tick of the newest `wbc/command` the
//                                               transport delivered (before any fault injection)
//                  newest_state_tick_sent()     header tick of the newest `hal/state` put on the
//                                               wire (after any fault injection)
//                  command_writer_matched()     a `wbc/command` writer is matched now
//                  wait_for_command(t)          block until a `wbc/command` is there or t passes
//                  take_mode_request(r)         the oldest unread valid `system/mode` request
//                                               (the implementation counts and logs invalid ones)
//                  take_disturbance(d)          the oldest unread valid `sim/disturbance` push
//                                               (simulated drivers only)
//                  heartbeat_state(s), heartbeat_tick(k)  `system/heartbeat`'s state and last tick
//                  publish_status(st, stamp)    `hal/status` at bridge.status_rate_hz, and once at the end
//   any time       stop_requested()             SIGINT/SIGTERM arrived
//                  log(level, text)             one log line (start-up, events, shutdown: never
//                                               every tick)
// The per-tick calls must not allocate, throw or take locks (typed writers and message buffers
// created at start-up); timeouts are durations in ns.

#include <cstdint>
#include <optional>
#include <string_view>

#include "groove/types/hal.hpp"
#include "groove/types/state.hpp"

namespace groove::driver {

enum class LogLevel : std::uint8_t { kInfo = 0, kWarn, kError };

enum class Take : std::uint8_t {
  kNone = 0,  // nothing unread
  kTaken,     // a sample, converted
  kRejected,  // a sample the message conversion refused (NaN/Inf, negative gain, ...)
};

// Why take_command() refused a sample: its header tick, the offending field and the problem
// (static strings, e.g. "tau_ff" and "NaN or Inf").
struct CommandReject {
  std::uint64_t tick = 0;
  const char* field = "";
  const char* problem = "";
};

// A `system/mode` request as taken; the views stay valid until the next take_mode_request().
struct ModeRequestSample {
  ModeRequest request = ModeRequest::kActivate;
  std::string_view requester;
  std::string_view reason;
};

class BridgeIo {
 public:
  virtual ~BridgeIo() = default;

  // Start-up.
  virtual bool wait_for_peers(int state_readers, std::int64_t timeout_ns) = 0;
  virtual void wait_for_mode_request(std::int64_t timeout_ns) = 0;

  // Outputs.
  virtual void publish_state(const HalState& state) = 0;
  virtual void publish_truth(const GroundTruth& truth, std::int64_t stamp_ns) = 0;
  virtual void publish_status(const HalStatus& status, std::int64_t stamp_ns) = 0;
  virtual void heartbeat_state(ProcessState state) = 0;
  virtual void heartbeat_tick(std::uint64_t tick) = 0;

  // Inputs.
  virtual Take take_command(JointCommand& command, CommandReject& reject) = 0;
  virtual std::optional<std::uint64_t> newest_command_tick_received() const = 0;
  virtual std::optional<std::uint64_t> newest_state_tick_sent() const = 0;
  virtual bool command_writer_matched() const = 0;
  virtual void wait_for_command(std::int64_t timeout_ns) = 0;
  virtual bool take_mode_request(ModeRequestSample& request) = 0;
  virtual bool take_disturbance(Disturbance& disturbance) = 0;

  virtual bool stop_requested() const = 0;
  virtual void log(LogLevel level, const char* text) = 0;
};

// The loop's time: CLOCK_MONOTONIC in groove-bridge (MonotonicClock), a scripted clock in tests.
class LoopClock {
 public:
  virtual ~LoopClock() = default;
  virtual std::int64_t now_ns() = 0;
  // Sleeps until the absolute time t_ns of this clock.
  virtual void sleep_until_ns(std::int64_t t_ns) = 0;
};

// CLOCK_MONOTONIC (std::chrono::steady_clock's clock on Linux), absolute clock_nanosleep.
class MonotonicClock final : public LoopClock {
 public:
  std::int64_t now_ns() override;
  void sleep_until_ns(std::int64_t t_ns) override;
};

}  // namespace groove::driver
