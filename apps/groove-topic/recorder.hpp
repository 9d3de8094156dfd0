#pragma once
// `groove-topic record`: subscribes to topics and writes every sample as it arrived (the CDR
// payload bytes) into MCAP: one channel per topic with message encoding `cdr`, one schema per type
// with the IDL text (encoding `omgidl`), chunked and indexed.
//
// Per message: log_time = reception time (system clock, ns); publish_time = header.stamp_ns;
// sequence = header.sequence_number. Readers use the topic's QoS class (reliability, durability)
// with a KEEP_ALL history of 4096 samples, where samples wait while the one thread that polls all
// readers (every 5 ms) writes the file.
//
// Dropped samples: per DDS writer, a jump in the RTPS sequence numbers of what was taken means
// samples that never reached the file, whatever lost them; DDS's own sample-lost and
// sample-rejected counters are reported beside. Samples a writer published before the recorder
// matched it (its first RTPS sequence number recorded is not 1) are reported apart: nothing lost
// them, the recorder was not there yet.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "discovery.hpp"
#include "message_catalog.hpp"

namespace groove::topic {

struct RecorderOptions {
  std::string output;                // file; with split_size, <stem>_<n><ext>
  std::vector<std::string> topics;   // topic names, or every topic with `all`
  bool all = false;
  std::chrono::nanoseconds duration{0};    // 0: until SIGINT/SIGTERM
  std::uint64_t split_size = 0;            // bytes per file, 0: one file
  std::size_t chunk_size = 1u << 20;       // bytes of records per MCAP chunk
  std::chrono::nanoseconds chunk_interval = std::chrono::milliseconds(500);  // longest a chunk stays in memory
};

struct TopicReport {
  std::string topic;
  std::string type_name;
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
  std::uint64_t sequence_gaps = 0;  // samples missing between recorded ones
  std::uint64_t published_before_match = 0;  // a writer's samples sent before this recorder matched it
  std::int64_t dds_lost = 0;
  std::int64_t dds_rejected = 0;
};

struct RecordingReport {
  std::vector<std::string> files;
  std::vector<TopicReport> topics;
  std::vector<std::string> skipped;  // "topic (reason)"
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;           // payload bytes
  std::uint64_t file_bytes = 0;
  std::uint64_t dropped = 0;         // sum of sequence gaps
  double seconds = 0.0;
  double cpu_percent = 0.0;          // process CPU time over wall time, 100 = one core
};

// Records until shutdown or the duration; throws std::runtime_error on set-up or I/O errors.
RecordingReport record(ToolParticipant& participant, const MessageCatalog& catalog, const RecorderOptions& options);

// "<stem>_<index><ext>" for split recordings.
std::string split_file_name(const std::string& output, std::size_t index);

}  // namespace groove::topic
