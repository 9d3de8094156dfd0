#pragma once
// What the bridge loop (bridge_loop.hpp) reports on `hal/status`: the SafetyLayer's mode and
// counters, plus what the loop itself sees — commands the message conversion rejected before the safety layer
// (NaN/Inf, negative gains), loop period statistics, real-time overruns — and a one-line
// `last_event` naming the cause of the last mode change or rejection:
//   "active -> damping: watchdog at tick 5123, last command tick 5072, limit 50"
//   "active -> damping: watchdog at tick 5123, activated at tick 5072, no command, limit 50"
//   "active -> damping: command rate at tick 5123, 41 commands in 200 ticks, min 60"
//   "damping -> active: activate by groove-mode (operator request)"
//   "wbc/command tick 812 rejected: tau_ff is NaN or Inf"
//   "wbc/command tick 812 rejected by the safety layer: gain out of range"
// (at most 95 characters: HalStatus::last_event). Plain C++ (no DDS); allocation-free per tick.

#include <cstdint>
#include <string_view>

#include "groove/driver/safety_layer.hpp"
#include "groove/types/hal.hpp"
#include "groove/types/mode_names.hpp"

namespace groove::driver {

class StatusReporter {
 public:
  explicit StatusReporter(const SafetyConfig& safety)
      : watchdog_ticks_(safety.watchdog_ticks),
        command_window_ticks_(safety.command_window_ticks),
        min_commands_in_window_(safety.min_commands_in_window) {}

  // A request taken from system/mode this tick (before SafetyLayer::step), for the event text.
  void on_mode_request(ModeRequest request, std::string_view requester, std::string_view reason) noexcept;
  // A wbc/command that failed the message conversion (it never reached the safety layer).
  void on_conversion_reject(std::uint64_t command_tick, std::string_view field, std::string_view problem) noexcept;
  // After SafetyLayer::step; `command` is what was passed to it (or null). True when the mode
  // changed in this tick: last_event() then names why.
  bool on_step(const SafetyOutput& out, const JointCommand* command) noexcept;
  // One loop period, start to start, s.
  void on_period(double period_s) noexcept;
  // A real-time tick that ended after its deadline.
  void on_overrun() noexcept { ++overruns_; }

  // The status to publish: the safety layer's counters with the conversion rejections added,
  // the period statistics since the previous report (then restarted), overruns, last_event.
  const HalStatus& report(const SafetyOutput& out) noexcept;

  std::uint32_t conversion_rejects() const { return conversion_rejects_; }
  std::uint32_t overruns() const { return overruns_; }
  const char* last_event() const { return status_.last_event.data(); }

 private:
  void set_event(const char* format, ...) noexcept __attribute__((format(printf, 2, 3)));

  std::uint32_t watchdog_ticks_;
  std::uint32_t command_window_ticks_;
  std::uint32_t min_commands_in_window_;
  HalStatus status_;
  HalMode last_mode_ = HalMode::kIdle;
  std::uint32_t last_watchdog_trips_ = 0;
  std::uint32_t last_safety_rejects_ = 0;
  bool has_accepted_ = false;
  std::uint64_t last_accepted_tick_ = 0;
  std::uint64_t activation_tick_ = 0;  // of the latest change to active
  std::uint32_t conversion_rejects_ = 0;
  std::uint32_t overruns_ = 0;
  // A mode change's event stays until a report() has published it: the rejections that often
  // follow a trip within the same status period would hide its cause.
  bool mode_event_unreported_ = false;
  bool has_request_ = false;
  ModeRequest request_ = ModeRequest::kActivate;
  char requester_[33] = {};
  char reason_[97] = {};
  double period_sum_s_ = 0.0;
  double period_max_s_ = 0.0;
  std::uint32_t periods_ = 0;
};

const char* to_string(ModeRequest request);

}  // namespace groove::driver
