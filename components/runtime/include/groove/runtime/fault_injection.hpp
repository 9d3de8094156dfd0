#pragma once
// Message fault injection for tests: samples of a topic dropped, delayed, reordered or corrupted
// (NaN, Inf, an out-of-range value, a stale tick) on their way out of a Publisher or into a
// Subscriber of this process. Off unless the environment asks for it:
//
//   GROOVE_FAULTS="<entry>[;<entry>...]"
//   <entry>  = <in|out>:<topic>:<key>=<value>[,<key>=<value>...]
//     in   the samples this process takes from the topic (after they arrived from DDS)
//     out  the samples this process publishes on the topic (before they reach DDS)
//   keys     drop=F     fraction of samples lost                              [0, 1]
//            delay=N    each sample is handed on after N newer ones            [0, kMaxDelay]
//            reorder=F  fraction of samples swapped with the sample after them  [0, 1]
//            nan=F inf=F range=F stale=F
//                       fraction of samples with one field set to NaN / Inf / a value outside
//                       its valid range, or the header tick kStaleTicks back   [0, 1]
//            seed=S     of the decisions (default 1)
//   e.g. GROOVE_FAULTS="in:wbc/command:drop=0.2,delay=2;out:hal/state:drop=0.05"
//
// Every decision is a hash of (seed, index of the sample on this endpoint, fault kind): the same
// stream of samples meets the same faults on every run, so a lockstep run stays deterministic.
// Order of the faults per sample: drop, corruption (at most one kind), reorder, delay.
//
// Lockstep: a faulty sample is one the network lost or held back, not one its publisher never
// sent. The bridge — the clock — therefore ends its wait for the wbc/command of tick k when a
// command for k arrived from DDS, whatever the injection did to it next
// (Subscriber::newest_received_tick), and waits only for the answer to the newest hal/state it
// actually put on the wire (Publisher::newest_written_tick). Faults in the other processes'
// inputs (hal/state into the wbc, say) stall the chain until the bridge's lockstep timeout, as a
// lost message does: correct, only slow.
//
// FaultInjector holds at most kMaxDelay + 2 messages, preallocated; push()/pop() do not allocate.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <groove/msg/control.h>
#include <groove/msg/estimation.h>
#include <groove/msg/hal.h>
#include <groove/msg/operator.h>
#include <groove/msg/planning.h>
#include <groove/msg/sim.h>
#include <groove/msg/system.h>

namespace groove::runtime {

enum class FaultDirection { kIn, kOut };

struct FaultSpec {
  static constexpr std::uint32_t kMaxDelay = 16;     // samples
  static constexpr std::uint64_t kStaleTicks = 1000;  // how far back a stale tick is set

  double drop = 0.0;
  std::uint32_t delay = 0;
  double reorder = 0.0;
  double nan = 0.0;
  double inf = 0.0;
  double out_of_range = 0.0;
  double stale = 0.0;
  std::uint64_t seed = 1;

  bool active() const;
  std::string describe() const;  // "drop 0.2, delay 2 samples, ..." for the start-up log
};

struct FaultEntry {
  FaultDirection direction = FaultDirection::kIn;
  std::string topic;
  FaultSpec spec;
};

// Parses the GROOVE_FAULTS syntax above; throws std::invalid_argument naming the entry, the key
// and the value.
std::vector<FaultEntry> parse_fault_plan(std::string_view text);

// The faults GROOVE_FAULTS asks for on `topic` in `direction` (the variable is parsed once per
// process, at the first call: set-up time); nullopt when none.
std::optional<FaultSpec> faults_from_environment(std::string_view topic, FaultDirection direction);

enum class Corruption { kNone, kNaN, kInf, kOutOfRange, kStaleTick };

// Sets one field of `message` as `kind` says: the field runtime::from_msg checks first for that
// message (or the header tick for kStaleTick). A message without a floating-point field (ModeRequest)
// gets an out-of-range enum for kNaN and kInf.
void corrupt(msg::HalState& message, Corruption kind);
void corrupt(msg::HalStatus& message, Corruption kind);
void corrupt(msg::WbcCommand& message, Corruption kind);
void corrupt(msg::WbcGrf& message, Corruption kind);
void corrupt(msg::EstimatorState& message, Corruption kind);
void corrupt(msg::PlannerReference& message, Corruption kind);
void corrupt(msg::OperatorCommand& message, Corruption kind);
void corrupt(msg::ModeRequest& message, Corruption kind);
void corrupt(msg::Heartbeat& message, Corruption kind);
void corrupt(msg::GroundTruth& message, Corruption kind);
void corrupt(msg::Disturbance& message, Corruption kind);

struct FaultCounts {
  std::uint64_t samples = 0;     // pushed
  std::uint64_t dropped = 0;
  std::uint64_t corrupted = 0;
  std::uint64_t reordered = 0;   // handed on after the sample that followed them
};

// The fault decision for sample `index` and fault `kind` (a small integer): uniform in [0, 1).
double fault_draw(std::uint64_t seed, std::uint64_t index, std::uint64_t kind);

template <class Message>
class FaultInjector {
 public:
  explicit FaultInjector(const FaultSpec& spec) : spec_(spec) {}

  // Takes `message` in; what is due afterwards comes out of pop(), oldest first. The caller pops
  // until pop() is false after every push(), so the queue never holds more than delay + 2.
  void push(const Message& message) {
    const std::uint64_t index = counts_.samples++;
    if (fault_draw(spec_.seed, index, 0) < spec_.drop) {
      ++counts_.dropped;
      return;
    }
    // A held (reordered) sample waits just past the queue's end: the new one goes behind it.
    const std::size_t write_at = (head_ + size_ + (holding_ ? 1 : 0)) % kCapacity;
    ring_[write_at] = message;
    const Corruption kind = corruption(index);
    if (kind != Corruption::kNone) {
      corrupt(ring_[write_at], kind);
      ++counts_.corrupted;
    }
    if (!holding_ && fault_draw(spec_.seed, index, 5) < spec_.reorder) {
      holding_ = true;
      ++counts_.reordered;
      return;
    }
    if (holding_) {
      // By copies through a preallocated spare: constructing a generated message (as std::swap's
      // temporary would) registers its TypeObjects again, which allocates.
      Message& held = ring_[(head_ + size_) % kCapacity];
      spare_ = held;
      held = ring_[write_at];
      ring_[write_at] = spare_;
      holding_ = false;
      ++size_;
    }
    ++size_;
  }

  // The oldest queued sample once more than `delay` samples are queued; false when none is due.
  bool pop(Message& out) {
    if (size_ <= spec_.delay) return false;
    out = ring_[head_];
    head_ = (head_ + 1) % kCapacity;
    --size_;
    return true;
  }

  const FaultSpec& spec() const { return spec_; }
  const FaultCounts& counts() const { return counts_; }

 private:
  static constexpr std::size_t kCapacity = FaultSpec::kMaxDelay + 2;

  Corruption corruption(std::uint64_t index) const {
    if (fault_draw(spec_.seed, index, 1) < spec_.nan) return Corruption::kNaN;
    if (fault_draw(spec_.seed, index, 2) < spec_.inf) return Corruption::kInf;
    if (fault_draw(spec_.seed, index, 3) < spec_.out_of_range) return Corruption::kOutOfRange;
    if (fault_draw(spec_.seed, index, 4) < spec_.stale) return Corruption::kStaleTick;
    return Corruption::kNone;
  }

  FaultSpec spec_;
  std::array<Message, kCapacity> ring_{};
  Message spare_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;     // queued samples, not counting a held one
  bool holding_ = false;     // a reordered sample waits at ring_[head_ + size_]
  FaultCounts counts_;
};

}  // namespace groove::runtime
