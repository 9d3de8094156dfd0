#pragma once
// Counts the input samples a shell rejected (conversions.hpp) and logs the first one and then
// every 1000th, so a stream of bad samples is visible without flooding the log; drain() is the
// loop every shell runs over its readers.

#include <cstdint>

#include "groove/runtime/conversions.hpp"
#include "groove/runtime/log.hpp"

namespace groove::runtime {

class RejectCounter {
 public:
  explicit RejectCounter(const char* topic) : topic_(topic) {}

  void reject(const ConversionResult& result, std::uint64_t tick) {
    ++count_;
    if (count_ == 1 || count_ % 1000 == 0) {
      GROOVE_LOG_WARN("%s tick %llu rejected: field %s is %s (%llu rejected so far)", topic_,
                      static_cast<unsigned long long>(tick), result.field, to_string(result.status),
                      static_cast<unsigned long long>(count_));
    }
  }
  std::uint64_t count() const { return count_; }

 private:
  const char* topic_;
  std::uint64_t count_ = 0;
};

// Takes every unread sample of `reader` into `scratch`, converts it into `plain` and hands each
// valid one to `accept(plain)`; rejected samples are counted in `rejects`. No allocation.
template <class Reader, class Message, class Plain, class Accept>
void drain(Reader& reader, Message& scratch, Plain& plain, RejectCounter& rejects, Accept accept) {
  while (reader.take(scratch)) {
    const ConversionResult result = from_msg(scratch, plain);
    if (result.ok()) {
      accept(plain);
    } else {
      rejects.reject(result, scratch.header().tick());
    }
  }
}

}  // namespace groove::runtime
