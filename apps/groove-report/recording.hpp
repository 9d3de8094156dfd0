#pragma once
// The topics a run report reads from an MCAP recording of `groove-topic record`, decoded with the
// generated PubSubTypes (the payload is the RTPS serialized payload, encapsulation included) and
// converted to the plain types by runtime::from_msg, which also validates them.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "groove/mcap/reader.hpp"
#include "groove/types/hal.hpp"
#include "groove/types/state.hpp"

namespace groove::report {

// What the report needs: without any one of these topics it cannot judge a run.
inline constexpr std::string_view kRequiredTopics[] = {"sim/ground_truth", "planner/reference", "wbc/grf",
                                                       "wbc/command", "hal/state"};
// Read when present.
inline constexpr std::string_view kOptionalTopics[] = {"estimator/state"};

// Receives the decoded samples in the recording's log-time order. receive_ns: the message's MCAP
// log_time (when the recorder received it, system clock).
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual void on_truth(const GroundTruth& truth) = 0;
  virtual void on_reference(const PlannerReference& reference) = 0;
  virtual void on_grf(const GrfReport& grf) = 0;
  virtual void on_estimate(const BaseState& estimate) = 0;
  virtual void on_hal(const HalState& hal, std::int64_t receive_ns) = 0;
  virtual void on_command(const JointCommand& command, std::int64_t receive_ns) = 0;
  // A payload that did not deserialize or failed validation (`field` names why).
  virtual void on_invalid(std::string_view topic, std::string_view field) = 0;
};

struct TopicCounts {
  std::uint64_t messages = 0;
  std::uint64_t invalid = 0;
};

struct RecordingContents {
  std::map<std::string, TopicCounts> topics;  // the topics read, by name
  std::uint64_t first_log_time_ns = 0;
  std::uint64_t last_log_time_ns = 0;
  std::vector<std::string> warnings;        // the reader's: a damaged or truncated file
};

// Throws std::runtime_error naming the file when a required topic has no channel, or a channel of
// a topic read here carries another type than the topic's.
void check_topics(const mcap::Reader& reader);

// Decodes every message of the topics above and hands it to `sink`.
RecordingContents read_recording(mcap::Reader& reader, SampleSink& sink);

}  // namespace groove::report
