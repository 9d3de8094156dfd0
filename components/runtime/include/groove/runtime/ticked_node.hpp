#pragma once
// The shell every ticked component runs in (groove-estimator, groove-planner, groove-wbc): the
// loop that waits for the inputs of HAL tick k, answers it, and keeps going whatever the other
// processes do. A component states its inputs once, in a table of InputDecl (topic, lag, kind),
// and hands the shell one Port per input; the shell owns the rest:
//   - the wait: it sleeps on the reader that holds the pending tick back, so a tick goes out as
//     soon as its last input arrives (in lockstep the whole robot waits for this process);
//   - the drain of every reader into the TickSynchronizer (invalid and stale samples counted);
//   - the input timeout and slack (tick_sync.hpp): after the timeout a tick missing a required
//     input is skipped, one missing only `latest` inputs is answered without them;
//   - the clock-loss reset (the bridge gone: inputs cleared, the component reset);
//   - the HAL rate check (the bridge at another rate than this process's bridge.rate_hz: stop,
//     exit 1 with both rates);
//   - the heartbeat's tick, the log of skipped ticks (the first, then every 1000th), the stop line.
// The component's own work is the callback that answers a tick: on_tick(k, sync, complete) with
// the synchronised samples in sync.get<I>() (`complete` false when the tick is answered without a
// `latest` input). Port 0 is the clock (hal/state): its ticks are the ticks answered. The same
// table, printed by print_ports (ports.hpp), is what groove-launch --print-chain checks.

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string_view>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "groove/runtime/hal_rate_check.hpp"
#include "groove/runtime/heartbeat.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/participant.hpp"
#include "groove/runtime/ports.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/reject_counter.hpp"
#include "groove/runtime/shutdown.hpp"
#include "groove/runtime/tick_sync.hpp"
#include "groove/runtime/topics.hpp"
#include "groove/types/state.hpp"

namespace groove::runtime {

// One input: a reader of Msg, its samples converted (from_msg) to Decoded and stored in the
// synchroniser as Slot (Decoded itself, or what `to_slot` makes of it). Everything preallocated.
template <class Msg, class Decoded, class Slot = Decoded>
class Port {
 public:
  using SlotType = Slot;
  using ToSlot = Slot (*)(const Decoded&);

  // topics.hpp's names are literals: NUL-terminated, alive for the whole run.
  Port(Participant& participant, const TopicSpec<Msg>& topic, ToSlot to_slot = nullptr)
      : reader_(participant, topic), rejects_(topic.name.data()), to_slot_(to_slot) {}

  bool wait(std::chrono::nanoseconds timeout) { return reader_.wait(timeout); }
  int matched_publishers() const { return reader_.matched_publishers(); }
  std::uint64_t rejected() const { return rejects_.count(); }

  // Takes every unread sample; `offer(tick, slot)` stores it (false: stale, counted).
  template <class Offer>
  void drain(Offer&& offer) {
    runtime::drain(reader_, msg_, decoded_, rejects_, [&](const Decoded& sample) {
      if constexpr (std::is_same_v<Decoded, Slot>) {
        return offer(sample.tick, sample);
      } else {
        return offer(sample.tick, to_slot_(sample));
      }
    });
  }

 private:
  Subscriber<Msg> reader_;
  Msg msg_;
  Decoded decoded_;
  RejectCounter rejects_;
  ToSlot to_slot_;
};

// The base state from estimator/state or, with --state-source ground-truth (simulation only),
// from sim/ground_truth: the one switch every shell that needs a base state has.
class BaseStatePort {
 public:
  using SlotType = BaseState;
  BaseStatePort(Participant& participant, StateSource source);

  bool wait(std::chrono::nanoseconds timeout) { return estimate_ ? estimate_->wait(timeout) : truth_->wait(timeout); }
  std::uint64_t rejected() const { return estimate_ ? estimate_->rejected() : truth_->rejected(); }
  template <class Offer>
  void drain(Offer&& offer) {
    if (estimate_) {
      estimate_->drain(offer);
    } else {
      truth_->drain(offer);
    }
  }
  // The topic this port reads, for the chain.
  static std::string_view topic(StateSource source);

 private:
  std::optional<Port<msg::EstimatorState, BaseState>> estimate_;
  std::optional<Port<msg::GroundTruth, GroundTruth, BaseState>> truth_;
};

// `--state-source estimator|ground-truth` (default estimator); anything else throws UsageError.
StateSource parse_state_source(const std::optional<std::string>& option);

struct NodeTiming {
  std::chrono::nanoseconds input_timeout{};
  std::uint64_t input_slack_ticks = 0;
  double hal_rate_hz = 0.0;  // this process's bridge.rate_hz, checked against the bridge's
};

struct NoEvents {
  void operator()() const {}
};

template <class... Ports>
class TickedNode {
 public:
  static constexpr std::size_t kCount = sizeof...(Ports);
  using Sync = TickSynchronizer<typename Ports::SlotType...>;

  // `inputs`: the node's table, one InputDecl per port in the same order (port 0: hal/state).
  TickedNode(const NodeTiming& timing, const std::array<InputDecl, kCount>& inputs, HeartbeatPublisher& heartbeat,
             Ports&... ports)
      : inputs_(inputs), heartbeat_(heartbeat), ports_(ports...), sync_(lags(inputs), timing.input_timeout,
                                                                       timing.input_slack_ticks),
        rate_check_(timing.hal_rate_hz) {}

  // Runs until shutdown or a rate mismatch (then false, after logging it against `config_source`,
  // the parameter file to correct). on_tick(k, sync, complete) answers tick k and returns the
  // process state for the heartbeat; `complete` is false when a `latest` input is missing.
  // on_reset() resets the component when the bridge is gone. on_events() takes what is not an
  // input of a tick (operator commands, the bridge's mode) after the inputs are drained and
  // before the ticks are answered.
  template <class OnTick, class OnReset, class OnEvents = NoEvents>
  bool run(OnTick&& on_tick, OnReset&& on_reset, const std::string& config_source, OnEvents&& on_events = {}) {
    heartbeat_.set_state(ProcessState::kReady);
    while (!shutdown_requested()) {
      wait_for_holding_input();
      if (reset_if_clock_lost(sync_, std::get<0>(ports_))) {
        on_reset();
        rate_check_.reset();
      }
      std::get<0>(ports_).drain([&](std::uint64_t tick, const auto& sample) {
        rate_check_.observe(tick, sample.stamp_ns);
        return sync_.template offer<0>(tick, sample);
      });
      if (rate_check_.status() == HalRateStatus::kMismatch) break;
      drain_inputs(std::make_index_sequence<kCount>{});
      on_events();
      answer_ticks(on_tick);
    }
    if (rate_check_.status() != HalRateStatus::kMismatch) return true;
    heartbeat_.set_state(ProcessState::kFault);
    GROOVE_LOG_ERROR("%s", rate_check_.mismatch_message(config_source).c_str());
    return false;
  }

  std::uint64_t answered() const { return answered_; }
  std::uint64_t skipped() const { return skipped_; }
  // Ticks answered without a `latest` input.
  std::uint64_t incomplete() const { return incomplete_; }
  // Rejected samples of port I (invalid or stale).
  template <std::size_t I>
  std::uint64_t rejected() const { return std::get<I>(ports_).rejected(); }

 private:
  static std::array<std::uint64_t, kCount> lags(const std::array<InputDecl, kCount>& inputs) {
    std::array<std::uint64_t, kCount> out{};
    for (std::size_t i = 0; i < kCount; ++i) out[i] = inputs[i].lag;
    return out;
  }

  // Sleeps on the reader of the first input that holds the pending tick back (the clock's when none).
  void wait_for_holding_input() {
    const std::size_t missing = sync_.pending() ? sync_.first_missing(*sync_.pending()) : 0;
    wait_on(missing < kCount ? missing : 0, std::make_index_sequence<kCount>{});
  }
  template <std::size_t... I>
  void wait_on(std::size_t port, std::index_sequence<I...>) {
    ((I == port ? static_cast<void>(std::get<I>(ports_).wait(kWaitSlice)) : static_cast<void>(0)), ...);
  }

  template <std::size_t... I>
  void drain_inputs(std::index_sequence<I...>) {
    (drain_input<I>(), ...);
  }
  template <std::size_t I>
  void drain_input() {
    if constexpr (I > 0) {
      std::get<I>(ports_).drain([&](std::uint64_t tick, const auto& slot) { return sync_.template offer<I>(tick, slot); });
    }
  }

  // Answers the pending ticks in order.
  template <class OnTick>
  void answer_ticks(OnTick& on_tick) {
    while (const auto pending = sync_.pending()) {
      const std::uint64_t k = *pending;
      const SyncStatus status = sync_.poll(k, Sync::Clock::now());
      if (status == SyncStatus::kWaiting) return;
      const std::size_t missing = sync_.first_missing(k);
      if (status == SyncStatus::kTimedOut && inputs_[missing].kind == InputKind::kRequired) {
        if (log_first_then_every_1000th(++skipped_)) {
          GROOVE_LOG_WARN("tick %llu: no input on input %zu (%.*s) within the timeout (%llu ticks skipped)",
                          static_cast<unsigned long long>(k), missing, static_cast<int>(inputs_[missing].topic.size()),
                          inputs_[missing].topic.data(), static_cast<unsigned long long>(skipped_));
        }
        sync_.answered(k);
        continue;
      }
      const bool complete = status == SyncStatus::kReady;
      if (!complete && log_first_then_every_1000th(++incomplete_)) {
        GROOVE_LOG_WARN("tick %llu: no %.*s within the timeout: answered without it (%llu ticks)",
                        static_cast<unsigned long long>(k), static_cast<int>(inputs_[missing].topic.size()),
                        inputs_[missing].topic.data(), static_cast<unsigned long long>(incomplete_));
      }
      heartbeat_.set_state(on_tick(k, sync_, complete));
      heartbeat_.set_last_tick(k);
      ++answered_;
      // A lost or rejected hal/state leaves a newer sample in the clock's slot: continue after it.
      sync_.answered(sync_.template tick<0>());
    }
  }

  static constexpr std::chrono::milliseconds kWaitSlice{20};  // SIGINT/SIGTERM are seen within it

  std::array<InputDecl, kCount> inputs_;
  HeartbeatPublisher& heartbeat_;
  std::tuple<Ports&...> ports_;
  Sync sync_;
  HalRateCheck rate_check_;
  std::uint64_t answered_ = 0, skipped_ = 0, incomplete_ = 0;
};

}  // namespace groove::runtime
