#pragma once
// `groove-topic replay`: republishes the `cdr` channels of an MCAP file with their recorded timing
// (log_time), optionally scaled by a rate and looped. Payloads go out byte for byte as stored,
// under the type name of the channel's schema and with the QoS recorded in the channel metadata.
// Writers keep all samples (reliable topics block rather than drop when a reader is slow), and
// the replay waits for reliable readers to acknowledge everything before it returns.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "groove/runtime/participant.hpp"

namespace groove::topic {

struct ReplayOptions {
  std::string file;
  double rate = 1.0;                 // > 0; 2 = twice as fast
  bool loop = false;
  std::vector<std::string> topics;   // empty: every cdr channel
  bool wait_for_subscribers = false; // start only once every topic has a matched reader
  // Before the first message: e.g. for discovery to finish on the readers' side too (a writer learns
  // of a reader before the reader learns of the writer; a volatile reader drops what comes between).
  std::chrono::nanoseconds delay{0};
  std::chrono::nanoseconds discovery_timeout = std::chrono::seconds(15);
};

struct ReplayReport {
  std::uint64_t messages = 0;
  std::uint64_t not_written = 0;  // DDS refused (e.g. timed out blocking on a full history)
  std::size_t topics = 0;
  std::size_t passes = 0;
  double seconds = 0.0;
};

// Throws std::runtime_error when the file cannot be read or a requested topic is not in it.
ReplayReport replay(runtime::Participant& participant, const ReplayOptions& options);

}  // namespace groove::topic
