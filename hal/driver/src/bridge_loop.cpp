#include "groove/driver/bridge_loop.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>

namespace groove::driver {

namespace {

// Logs the first of a kind and then every 1000th, so a flood of timeouts does not flood the log.
bool log_now(std::uint64_t count) { return count == 1 || count % 1000 == 0; }

[[noreturn]] void reject(const char* field, double value, const char* what) {
  std::ostringstream text;
  text << "BridgeLoopConfig." << field << " = " << value << ": " << what;
  throw std::invalid_argument(text.str());
}

}  // namespace

const char* to_string(ClockMode clock) { return clock == ClockMode::kLockstep ? "lockstep" : "realtime"; }

std::int64_t MonotonicClock::now_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

void MonotonicClock::sleep_until_ns(std::int64_t t_ns) {
  const timespec wake{static_cast<time_t>(t_ns / 1'000'000'000), static_cast<long>(t_ns % 1'000'000'000)};
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr);
}

void BridgeLoopConfig::validate() const {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) reject("rate_hz", rate_hz, "must be finite and > 0");
  if (!(lockstep_timeout_s > 0.0) || !std::isfinite(lockstep_timeout_s)) {
    reject("lockstep_timeout_s", lockstep_timeout_s, "must be finite and > 0");
  }
  if (!(status_rate_hz > 0.0) || !std::isfinite(status_rate_hz)) {
    reject("status_rate_hz", status_rate_hz, "must be finite and > 0");
  }
  if (!(start_wait_s >= 0.0) || !std::isfinite(start_wait_s)) reject("start_wait_s", start_wait_s, "must be >= 0");
  if (start_readers < 0) reject("start_readers", start_readers, "must be >= 0");
  if (!(duration_s >= 0.0) || !std::isfinite(duration_s)) {
    reject("duration_s", duration_s, "must be >= 0 (0: until stopped)");
  }
}

BridgeLoop::BridgeLoop(const BridgeLoopConfig& config, RobotDriver& driver, BridgeIo& io, LoopClock& clock)
    : config_((config.validate(), config)),
      driver_(driver),
      simulated_(dynamic_cast<SimulatedDriver*>(&driver)),
      io_(io),
      clock_(clock),
      safety_(config.safety),
      reporter_(config.safety),
      period_s_(1.0 / config.rate_hz),
      period_ns_(static_cast<std::int64_t>(std::llround(period_s_ * 1e9))),
      lockstep_timeout_ns_(static_cast<std::int64_t>(config.lockstep_timeout_s * 1e9)),
      status_every_(static_cast<std::uint64_t>(std::max(1.0, std::round(config.rate_hz / config.status_rate_hz)))),
      last_tick_(static_cast<std::uint64_t>(std::llround(config.duration_s * config.rate_hz))) {}

void BridgeLoop::logf(LogLevel level, const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vsnprintf(log_line_.data(), log_line_.size(), format, args);
  va_end(args);
  io_.log(level, log_line_.data());
}

std::uint64_t BridgeLoop::run() {
  start();
  while (!done()) tick();
  finish();
  return k_;
}

bool BridgeLoop::done() const { return io_.stop_requested() || (last_tick_ != 0 && k_ >= last_tick_); }

void BridgeLoop::take_mode_requests(std::uint64_t k, std::size_t& count) {
  while (io_.take_mode_request(request_sample_)) {
    const ModeRequest request = request_sample_.request;
    if (count == requests_.size()) {
      ++counters_.mode_requests_dropped;
      logf(LogLevel::kWarn, "tick %llu: more than %zu system/mode requests, %s dropped",
           static_cast<unsigned long long>(k), requests_.size(), to_string(request));
      continue;
    }
    requests_[count++] = request;
    reporter_.on_mode_request(request, request_sample_.requester, request_sample_.reason);
    logf(LogLevel::kInfo, "tick %llu: %s requested by %.*s (%.*s)", static_cast<unsigned long long>(k),
         to_string(request), static_cast<int>(request_sample_.requester.size()), request_sample_.requester.data(),
         static_cast<int>(request_sample_.reason.size()), request_sample_.reason.data());
  }
}

bool BridgeLoop::activation_taken() const {
  for (std::size_t i = 0; i < carried_requests_; ++i) {
    if (requests_[i] == ModeRequest::kActivate) return true;
  }
  return false;
}

void BridgeLoop::start() {
  const char* clock_name = to_string(config_.clock);
  io_.heartbeat_state(ProcessState::kReady);
  logf(LogLevel::kInfo, "running%s", config_.duration_s > 0.0 ? " for a fixed duration" : " until SIGINT");

  const auto wait_ns = static_cast<std::int64_t>(config_.start_wait_s * 1e9);
  if (config_.start_wait_s > 0.0) {
    if (io_.wait_for_peers(config_.start_readers, wait_ns)) {
      logf(LogLevel::kInfo, "%s: controller and %d hal/state reader(s) matched", clock_name, config_.start_readers);
    } else {
      logf(LogLevel::kWarn, "%s: no controller and %d hal/state reader(s) within %.1f s: running on without",
           clock_name, config_.start_readers, config_.start_wait_s);
    }
  }
  if (config_.start_on_activation) {
    // Robot time starts when the operator activates: the activation is handled at tick 0
    // whatever the wall-clock timing, so a lockstep run is the same run every time, and in real
    // time the simulated robot is not left to idle's damping while the activation is on its way.
    const std::int64_t give_up_ns = clock_.now_ns() + wait_ns;
    while (!io_.stop_requested() && !activation_taken() && clock_.now_ns() < give_up_ns) {
      io_.wait_for_mode_request(50'000'000);
      take_mode_requests(0, carried_requests_);
    }
    if (activation_taken()) {
      logf(LogLevel::kInfo, "%s: activation received, starting at tick 0", clock_name);
    } else if (!io_.stop_requested()) {
      logf(LogLevel::kWarn, "%s: no activation within %.1f s: starting in damping", clock_name, config_.start_wait_s);
    }
  }
  wall_start_ns_ = clock_.now_ns();
  deadline_ns_ = wall_start_ns_;
  previous_start_ns_ = wall_start_ns_;
}

void BridgeLoop::take_command_for(std::uint64_t k) {
  // Lockstep: the command answering the newest hal/state put on the wire, while a wbc/command
  // writer is matched; else (and in real time) the freshest there is. The wait ends when a
  // command for that tick or newer came from the transport, valid or not, whatever fault
  // injection does to it next.
  const std::optional<std::uint64_t> awaited = io_.newest_state_tick_sent();
  const bool wait = config_.clock == ClockMode::kLockstep && io_.command_writer_matched() && awaited;
  const std::int64_t wait_until_ns = clock_.now_ns() + lockstep_timeout_ns_;
  have_command_ = false;
  for (;;) {
    for (Take taken; (taken = io_.take_command(incoming_, reject_)) != Take::kNone;) {
      if (taken == Take::kRejected) {
        reporter_.on_conversion_reject(reject_.tick, reject_.field, reject_.problem);
        if (log_now(++counters_.command_rejects)) {
          logf(LogLevel::kWarn, "wbc/command tick %llu rejected: field %s is %s (%llu rejected so far)",
               static_cast<unsigned long long>(reject_.tick), reject_.field, reject_.problem,
               static_cast<unsigned long long>(counters_.command_rejects));
        }
      } else if (have_command_ && incoming_.tick < command_.tick) {
        ++counters_.stale_commands;
        if (log_now(++counters_.command_rejects)) {
          logf(LogLevel::kWarn, "wbc/command tick %llu rejected: stale tick (%llu rejected so far, %llu of them stale)",
               static_cast<unsigned long long>(incoming_.tick),
               static_cast<unsigned long long>(counters_.command_rejects),
               static_cast<unsigned long long>(counters_.stale_commands));
        }
      } else {
        command_ = incoming_;
        have_command_ = true;
      }
    }
    const std::optional<std::uint64_t> received = io_.newest_command_tick_received();
    if (!wait || (received && *received >= *awaited)) break;
    const std::int64_t now_ns = clock_.now_ns();
    if (now_ns >= wait_until_ns) {
      if (log_now(++counters_.lockstep_timeouts)) {
        logf(LogLevel::kWarn, "tick %llu: no wbc/command within %.3f s (%llu lockstep timeouts)",
             static_cast<unsigned long long>(k), config_.lockstep_timeout_s,
             static_cast<unsigned long long>(counters_.lockstep_timeouts));
      }
      break;
    }
    io_.wait_for_command(wait_until_ns - now_ns);
  }
}

void BridgeLoop::take_disturbances(std::uint64_t k) {
  if (simulated_ == nullptr) return;
  while (io_.take_disturbance(disturbance_)) {
    const DisturbanceStatus status = simulated_->add_disturbance(disturbance_);
    if (status == DisturbanceStatus::kOk) {
      ++counters_.disturbances_applied;
      logf(LogLevel::kInfo, "tick %llu: disturbance on %s for %.3f s", static_cast<unsigned long long>(k),
           disturbance_.body.data(), disturbance_.duration_s);
    } else if (log_now(++counters_.disturbances_refused)) {
      const std::string_view why = to_string(status);
      logf(LogLevel::kWarn, "sim/disturbance on '%s' refused: %.*s", disturbance_.body.data(),
           static_cast<int>(why.size()), why.data());
    }
  }
}

void BridgeLoop::tick() {
  const std::uint64_t k = k_;
  const std::int64_t start_ns = clock_.now_ns();
  if (k > 0) reporter_.on_period(static_cast<double>(start_ns - previous_start_ns_) * 1e-9);
  previous_start_ns_ = start_ns;

  // Sensors of tick k.
  const bool read_ok = driver_.read(state_) == DriverStatus::kOk;
  state_.tick = k;
  state_.stamp_ns = config_.clock == ClockMode::kLockstep ? static_cast<std::int64_t>(k) * period_ns_ : start_ns;
  if (read_ok) {
    io_.publish_state(state_);
    if (simulated_ != nullptr) {
      truth_ = simulated_->ground_truth();
      truth_.tick = k;
      io_.publish_truth(truth_, state_.stamp_ns);
    }
  }
  driver_fault_ = driver_fault_ || !read_ok;

  take_command_for(k);

  std::size_t request_count = carried_requests_;
  carried_requests_ = 0;
  take_mode_requests(k, request_count);
  take_disturbances(k);

  const SafetyInputs inputs{have_command_ ? &command_ : nullptr, {requests_.data(), request_count}, driver_fault_};
  const SafetyOutput& out = safety_.step(state_, inputs);
  if (reporter_.on_step(out, inputs.command)) {
    logf(LogLevel::kInfo, "tick %llu: %s", static_cast<unsigned long long>(k), reporter_.last_event());
  }
  io_.heartbeat_state(out.status.mode == HalMode::kActive  ? ProcessState::kRunning
                      : out.status.mode == HalMode::kFault ? ProcessState::kFault
                                                           : ProcessState::kReady);
  if (driver_.write(out.torque) == DriverStatus::kOk) {
    ++writes_;
  } else {
    driver_fault_ = true;
    if (log_now(++counters_.driver_failures)) {
      const std::string_view error = driver_.last_error();
      logf(LogLevel::kError, "driver: %.*s", static_cast<int>(error.size()), error.data());
    }
  }
  io_.heartbeat_tick(k);

  if (k % status_every_ == 0) {
    status_stamp_ns_ = state_.stamp_ns;
    io_.publish_status(reporter_.report(out), status_stamp_ns_);
  }

  if (config_.clock == ClockMode::kRealtime) {
    deadline_ns_ += period_ns_;
    const std::int64_t end_ns = clock_.now_ns();
    if (end_ns > deadline_ns_) {
      reporter_.on_overrun();
      deadline_ns_ = end_ns;  // re-anchor instead of bursting to catch up
    } else {
      clock_.sleep_until_ns(deadline_ns_);
    }
  }
  k_ = k + 1;
}

double BridgeLoop::robot_time_s() const {
  return simulated_ != nullptr ? simulated_->time_s() : static_cast<double>(writes_) * period_s_;
}

void BridgeLoop::finish() {
  io_.heartbeat_state(ProcessState::kStopping);
  const double wall_s = static_cast<double>(clock_.now_ns() - wall_start_ns_) * 1e-9;
  const double robot_s = robot_time_s();
  const SafetyOutput& last = safety_.output();
  logf(LogLevel::kInfo,
       "stopping after %llu ticks (%.3f s simulated, %.3f s wall, %.1fx real time): mode %s, "
       "%u watchdog trips, %u rejected commands (%u by the conversion), %u overruns, "
       "%llu lockstep timeouts, %llu driver failures, %llu stale commands ignored; last event: %s",
       static_cast<unsigned long long>(k_), robot_s, wall_s, robot_s / wall_s, groove::to_string(last.status.mode),
       last.status.watchdog_trips, last.status.rejected_commands + reporter_.conversion_rejects(),
       reporter_.conversion_rejects(), reporter_.overruns(),
       static_cast<unsigned long long>(counters_.lockstep_timeouts),
       static_cast<unsigned long long>(counters_.driver_failures),
       static_cast<unsigned long long>(counters_.stale_commands), reporter_.last_event());
  // A final status with the end state, for tools that sample hal/status.
  io_.publish_status(reporter_.report(last), status_stamp_ns_);
}

}  // namespace groove::driver
