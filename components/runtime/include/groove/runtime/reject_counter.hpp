#pragma once
// Counts the input samples a shell rejected — invalid values (conversions.hpp) and stale ticks
// (tick_sync.hpp) — and logs the first one and then every 1000th, so a stream of bad samples is
// visible without flooding the log; drain() is the loop every shell runs over its readers.

#include <cstdint>
#include <type_traits>

#include "groove/runtime/conversions.hpp"
#include "groove/runtime/log.hpp"

namespace groove::runtime {

class RejectCounter {
 public:
  explicit RejectCounter(const char* topic) : topic_(topic) {}

  void reject(const ConversionResult& result, std::uint64_t tick) {
    if (log_first_then_every_1000th(++count_)) {
      GROOVE_LOG_WARN("%s tick %llu rejected: field %s is %s (%llu rejected so far)", topic_,
                      static_cast<unsigned long long>(tick), result.field, to_string(result.status),
                      static_cast<unsigned long long>(count_));
    }
  }
  // A valid sample whose tick is older than the one already held for its input.
  void reject_stale(std::uint64_t tick) {
    ++stale_;
    if (log_first_then_every_1000th(++count_)) {
      GROOVE_LOG_WARN("%s tick %llu rejected: stale tick (%llu rejected so far, %llu of them stale)", topic_,
                      static_cast<unsigned long long>(tick), static_cast<unsigned long long>(count_),
                      static_cast<unsigned long long>(stale_));
    }
  }
  std::uint64_t count() const { return count_; }
  std::uint64_t stale() const { return stale_; }

 private:
  const char* topic_;
  std::uint64_t count_ = 0;
  std::uint64_t stale_ = 0;
};

// Takes every unread sample of `reader` into `scratch`, converts it into `plain` and hands each
// valid one to `accept(plain)`; rejected samples are counted in `rejects`. An `accept` that returns
// bool (TickSynchronizer::offer) reports with false a sample it did not take for its stale tick,
// which is counted too. No allocation.
template <class Reader, class Message, class Plain, class Accept>
void drain(Reader& reader, Message& scratch, Plain& plain, RejectCounter& rejects, Accept accept) {
  while (reader.take(scratch)) {
    const ConversionResult result = from_msg(scratch, plain);
    if (!result.ok()) {
      rejects.reject(result, scratch.header().tick());
    } else if constexpr (std::is_same_v<std::invoke_result_t<Accept&, const Plain&>, bool>) {
      if (!accept(plain)) rejects.reject_stale(scratch.header().tick());
    } else {
      accept(plain);
    }
  }
}

}  // namespace groove::runtime
