#include "groove/driver/status_report.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace groove::driver {

namespace {

void copy_text(std::string_view text, char* out, std::size_t capacity) {
  const std::size_t n = std::min(text.size(), capacity - 1);
  std::memcpy(out, text.data(), n);
  out[n] = '\0';
}

}  // namespace

const char* to_string(ModeRequest request) {
  switch (request) {
    case ModeRequest::kActivate: return "activate";
    case ModeRequest::kDamping: return "damping";
    case ModeRequest::kEStop: return "estop";
    case ModeRequest::kReset: return "reset";
  }
  return "?";
}

void StatusReporter::set_event(const char* format, ...) noexcept {
  va_list args;
  va_start(args, format);
  std::vsnprintf(status_.last_event.data(), status_.last_event.size(), format, args);
  va_end(args);
}

void StatusReporter::on_mode_request(ModeRequest request, std::string_view requester, std::string_view reason) noexcept {
  has_request_ = true;
  request_ = request;
  copy_text(requester, requester_, sizeof requester_);
  copy_text(reason, reason_, sizeof reason_);
}

void StatusReporter::on_conversion_reject(std::uint64_t command_tick, std::string_view field,
                                          std::string_view problem) noexcept {
  ++conversion_rejects_;
  if (mode_event_unreported_) return;
  set_event("wbc/command tick %llu rejected: %.*s is %.*s", static_cast<unsigned long long>(command_tick),
            static_cast<int>(field.size()), field.data(), static_cast<int>(problem.size()), problem.data());
}

bool StatusReporter::on_step(const SafetyOutput& out, const JointCommand* command) noexcept {
  const HalStatus& s = out.status;
  if (command != nullptr) {
    if (s.rejected_commands != last_safety_rejects_) {
      if (!mode_event_unreported_) {
        const std::string_view why = to_string(out.last_rejection);
        set_event("wbc/command tick %llu rejected by the safety layer: %.*s",
                  static_cast<unsigned long long>(command->tick), static_cast<int>(why.size()), why.data());
      }
    } else {
      has_accepted_ = true;
      last_accepted_tick_ = command->tick;
    }
  }
  last_safety_rejects_ = s.rejected_commands;
  // The safety layer's watchdog counts from the later of the last accepted command and the
  // activation: the event names the one it counted from.
  if (s.mode == HalMode::kActive && last_mode_ != HalMode::kActive) activation_tick_ = s.tick;
  if (s.mode != last_mode_) {
    if (out.trip == WatchdogTrip::kCommandRate) {
      set_event("%s -> %s: command rate at tick %llu, %u commands in %u ticks, min %u", to_string(last_mode_),
                to_string(s.mode), static_cast<unsigned long long>(s.tick), out.commands_in_window,
                command_window_ticks_, min_commands_in_window_);
    } else if (s.watchdog_trips != last_watchdog_trips_) {
      if (has_accepted_ && last_accepted_tick_ >= activation_tick_) {
        set_event("%s -> %s: watchdog at tick %llu, last command tick %llu, limit %u",
                  to_string(last_mode_), to_string(s.mode), static_cast<unsigned long long>(s.tick),
                  static_cast<unsigned long long>(last_accepted_tick_), watchdog_ticks_);
      } else {
        set_event("%s -> %s: watchdog at tick %llu, activated at tick %llu, no command, limit %u",
                  to_string(last_mode_), to_string(s.mode), static_cast<unsigned long long>(s.tick),
                  static_cast<unsigned long long>(activation_tick_), watchdog_ticks_);
      }
    } else if (has_request_) {
      set_event("%s -> %s: %s by %s (%s)", to_string(last_mode_), to_string(s.mode), to_string(request_),
                requester_, reason_);
    } else {
      set_event("%s -> %s at tick %llu: driver fault or invalid state", to_string(last_mode_),
                to_string(s.mode), static_cast<unsigned long long>(s.tick));
    }
  }
  const bool mode_changed = s.mode != last_mode_;
  if (mode_changed) mode_event_unreported_ = true;
  last_mode_ = s.mode;
  last_watchdog_trips_ = s.watchdog_trips;
  has_request_ = false;
  return mode_changed;
}

void StatusReporter::on_period(double period_s) noexcept {
  period_sum_s_ += period_s;
  period_max_s_ = std::max(period_max_s_, period_s);
  ++periods_;
}

const HalStatus& StatusReporter::report(const SafetyOutput& out) noexcept {
  const HalStatus& s = out.status;
  status_.tick = s.tick;
  status_.mode = s.mode;
  status_.watchdog_trips = s.watchdog_trips;
  status_.rejected_commands = s.rejected_commands + conversion_rejects_;
  status_.clamped_commands = s.clamped_commands;
  status_.soft_limit_events = s.soft_limit_events;
  status_.period_mean_s = periods_ > 0 ? period_sum_s_ / periods_ : 0.0;
  status_.period_max_s = period_max_s_;
  status_.overruns = overruns_;
  period_sum_s_ = 0.0;
  period_max_s_ = 0.0;
  periods_ = 0;
  mode_event_unreported_ = false;
  return status_;
}

}  // namespace groove::driver
