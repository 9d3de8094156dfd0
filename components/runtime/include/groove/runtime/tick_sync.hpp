#pragma once
// Hands a component the inputs of tick k once all of them have arrived, or reports a timeout.
//
// Each input slot has a lag: lag 0 means "the sample of tick k itself" (the per-tick chain
// bridge -> estimator -> planner -> wbc), lag 1 means "tick k-1 is enough" (data that flows
// backwards in the chain, such as the planner's contact schedule into the estimator: waiting for
// tick k there would deadlock). A slot is satisfied for tick k when its newest sample has
// tick >= k - lag (a lagged slot: or >= the last answered tick, when a clock tick was lost). A
// lagged slot that has never received anything is waived, so start-up does not deadlock; once it
// has data it is waited for like the others.
//
// Slack: in real time the components upstream answer the newest tick they have, one or more
// periods behind the bridge, and a slot that insisted on tick k itself would chase the clock and
// rarely be satisfied. With a slack of s ticks a slot is satisfied by a sample of tick >= k - lag
// - s: the component answers tick k with the newest upstream data. Lockstep runs use slack 0.
//
// Slot 0 is the clock input (hal/state): the ticks it delivers are the ticks the component answers.
// The synchronizer keeps the newest one not answered yet (pending()); the shell answers it (or
// skips it after the timeout) and calls answered(); every shell runs the same loop:
//   drain the readers into offer<I>();  while (auto k = sync.pending()) { poll(*k) ...; answered(...); }
//
// A sample older than what its slot holds (a late duplicate, a reordered or stale-tick sample) is
// not stored: offer() returns false, and drain() (reject_counter.hpp) counts it as rejected.
//
// Free of DDS: the shell offers samples as its readers deliver them, then polls. Time is passed in
// by the caller, so the timeout is testable. No allocation: the samples live in a std::tuple.

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <tuple>

#include "groove/runtime/log.hpp"

namespace groove::runtime {

enum class SyncStatus {
  kReady,     // every input for tick k is there
  kWaiting,   // some input missing, timeout not reached
  kTimedOut,  // some input still missing after the timeout since the first poll after the last answer
};

template <class... Inputs>
class TickSynchronizer {
 public:
  static constexpr std::size_t kCount = sizeof...(Inputs);
  using Clock = std::chrono::steady_clock;

  TickSynchronizer(std::array<std::uint64_t, kCount> lags, std::chrono::nanoseconds timeout,
                   std::uint64_t slack_ticks = 0)
      : lags_(lags), timeout_(timeout), slack_ticks_(slack_ticks) {}

  // Stores `sample` of `tick` in slot I unless it is older than what the slot holds (then false:
  // a late duplicate, a reordered or a stale-tick sample). Slot 0 also advances the clock.
  template <std::size_t I>
  bool offer(std::uint64_t tick, const std::tuple_element_t<I, std::tuple<Inputs...>>& sample) {
    if (has_[I] && tick < ticks_[I]) return false;
    std::get<I>(samples_) = sample;
    ticks_[I] = tick;
    has_[I] = true;
    if constexpr (I == 0) {
      newest_clock_tick_ = tick;
      if (!next_tick_) next_tick_ = tick;
    }
    return true;
  }

  // The clock tick to answer: the newest one slot 0 delivered, while it is not answered yet;
  // nullopt when it is (or nothing arrived yet). Ticks between the last answered one and it were
  // lost or overwritten: a tick is answered with the inputs of that tick, never a mix, so a lost
  // hal/state cannot make the result depend on which other input happened to arrive first.
  std::optional<std::uint64_t> pending() const {
    if (next_tick_ && *next_tick_ <= newest_clock_tick_) return newest_clock_tick_;
    return std::nullopt;
  }
  // Every tick up to `tick` is answered or skipped: pending() continues after it.
  void answered(std::uint64_t tick) {
    next_tick_ = tick + 1;
    answered_tick_ = tick;
    waiting_ = false;
  }

  // Forgets every sample and the clock: the next clock sample starts a new time base (the shell
  // calls it when the hal/state publisher is gone, so a restarted bridge's tick 0 is not stale).
  void reset() {
    samples_ = {};
    ticks_ = {};
    has_ = {};
    waiting_ = false;
    next_tick_.reset();
    answered_tick_.reset();
    newest_clock_tick_ = 0;
  }

  // The timeout runs from the first poll after the last answer, not per tick: a real-time clock
  // delivers a newer tick every period, and restarting the wait for each would never time out (a
  // dead planner would stall the estimator for good).
  SyncStatus poll(std::uint64_t k, Clock::time_point now) {
    if (!waiting_) {
      waiting_ = true;
      wait_started_ = now;
    }
    for (std::size_t i = 0; i < kCount; ++i) {
      if (!satisfied(i, k)) return now - wait_started_ >= timeout_ ? SyncStatus::kTimedOut : SyncStatus::kWaiting;
    }
    return SyncStatus::kReady;
  }

  // Index of the first input that holds tick k back, or kCount when none does.
  std::size_t first_missing(std::uint64_t k) const {
    for (std::size_t i = 0; i < kCount; ++i) {
      if (!satisfied(i, k)) return i;
    }
    return kCount;
  }

  template <std::size_t I>
  const std::tuple_element_t<I, std::tuple<Inputs...>>& get() const { return std::get<I>(samples_); }
  template <std::size_t I>
  bool has() const { return has_[I]; }
  template <std::size_t I>
  std::uint64_t tick() const { return ticks_[I]; }

 private:
  // A lagged input is also satisfied by the sample of the last answered tick: after a lost clock
  // tick k-1 its publisher (answering the clock too) has nothing of tick k-1 to send.
  bool satisfied(std::size_t i, std::uint64_t k) const {
    if (!has_[i]) return lags_[i] > 0;
    if (ticks_[i] + lags_[i] + (i > 0 ? slack_ticks_ : 0) >= k) return true;
    return lags_[i] > 0 && answered_tick_ && ticks_[i] >= *answered_tick_;
  }

  std::array<std::uint64_t, kCount> lags_;
  std::chrono::nanoseconds timeout_;
  std::uint64_t slack_ticks_;
  std::tuple<Inputs...> samples_{};
  std::array<std::uint64_t, kCount> ticks_{};
  std::array<bool, kCount> has_{};
  bool waiting_ = false;
  Clock::time_point wait_started_{};
  std::optional<std::uint64_t> next_tick_;      // oldest clock tick not answered yet
  std::optional<std::uint64_t> answered_tick_;  // newest clock tick answered or skipped
  std::uint64_t newest_clock_tick_ = 0;
};

// When the clock input's publisher (the bridge) is gone after it delivered — killed or stopped —
// resets `sync` with a log line and returns true: the shell then resets its component, and a
// restarted bridge's tick 0 starts a new time base instead of being stale. `clock_reader` is the
// hal/state Subscriber (matched_publishers()).
template <class Reader, class... Inputs>
bool reset_if_clock_lost(TickSynchronizer<Inputs...>& sync, const Reader& clock_reader) {
  if (!sync.template has<0>() || clock_reader.matched_publishers() > 0) return false;
  GROOVE_LOG_WARN("tick %llu: the hal/state publisher is gone: inputs cleared, waiting for a bridge",
                  static_cast<unsigned long long>(sync.template tick<0>()));
  sync.reset();
  return true;
}

}  // namespace groove::runtime
