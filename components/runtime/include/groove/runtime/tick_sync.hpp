#pragma once
// Hands a component the inputs of tick k once all of them have arrived, or reports a timeout.
//
// Each input slot has a lag: lag 0 means "the sample of tick k itself" (the per-tick chain
// bridge -> estimator -> planner -> wbc), lag 1 means "tick k-1 is enough" (data that flows
// backwards in the chain, such as the planner's contact schedule into the estimator: waiting for
// tick k there would deadlock). A slot is satisfied for tick k when its newest sample has
// tick >= k - lag. A lagged slot that has never received anything is waived, so start-up does not
// deadlock; once it has data it is waited for like the others.
//
// Free of DDS: the shell offers samples as its readers deliver them, then polls. Time is passed in
// by the caller, so the timeout is testable. No allocation: the samples live in a std::tuple.

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <tuple>

namespace groove::runtime {

enum class SyncStatus {
  kReady,     // every input for tick k is there
  kWaiting,   // some input missing, timeout not reached
  kTimedOut,  // some input still missing after the timeout since the first poll for tick k
};

template <class... Inputs>
class TickSynchronizer {
 public:
  static constexpr std::size_t kCount = sizeof...(Inputs);
  using Clock = std::chrono::steady_clock;

  TickSynchronizer(std::array<std::uint64_t, kCount> lags, std::chrono::nanoseconds timeout)
      : lags_(lags), timeout_(timeout) {}

  // Stores `sample` of `tick` in slot I if it is not older than what the slot holds.
  template <std::size_t I>
  void offer(std::uint64_t tick, const std::tuple_element_t<I, std::tuple<Inputs...>>& sample) {
    if (has_[I] && tick < ticks_[I]) return;  // late duplicate or reordered sample
    std::get<I>(samples_) = sample;
    ticks_[I] = tick;
    has_[I] = true;
  }

  SyncStatus poll(std::uint64_t k, Clock::time_point now) {
    if (!waiting_for_ || *waiting_for_ != k) {
      waiting_for_ = k;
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
  bool satisfied(std::size_t i, std::uint64_t k) const {
    if (!has_[i]) return lags_[i] > 0;
    return ticks_[i] + lags_[i] >= k;
  }

  std::array<std::uint64_t, kCount> lags_;
  std::chrono::nanoseconds timeout_;
  std::tuple<Inputs...> samples_{};
  std::array<std::uint64_t, kCount> ticks_{};
  std::array<bool, kCount> has_{};
  std::optional<std::uint64_t> waiting_for_;
  Clock::time_point wait_started_{};
};

}  // namespace groove::runtime
