#include "recording.hpp"

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "groove/runtime/conversions.hpp"
#include "groove/runtime/shutdown.hpp"
#include "groove/runtime/topics.hpp"

namespace groove::report {
namespace {

using Payload = eprosima::fastrtps::rtps::SerializedPayload_t;

class TopicDecoder {
 public:
  virtual ~TopicDecoder() = default;
  virtual std::string_view topic() const = 0;
  virtual std::string type_name() const = 0;
  // nullptr when the sample was delivered; otherwise what was wrong with it.
  virtual const char* decode(Payload& payload, std::int64_t receive_ns, SampleSink& sink) = 0;
};

// One topic: its generated type, the message and plain value reused for every sample.
template <class Message, class Plain>
class Decoder final : public TopicDecoder {
 public:
  using Deliver = void (*)(SampleSink&, const Plain&, std::int64_t receive_ns);
  Decoder(runtime::TopicSpec<Message> spec, Deliver deliver) : spec_(spec), deliver_(deliver) {}

  std::string_view topic() const override { return spec_.name; }
  std::string type_name() const override { return type_.getName(); }

  const char* decode(Payload& payload, std::int64_t receive_ns, SampleSink& sink) override {
    if (!type_.deserialize(&payload, &message_)) return "CDR payload";
    const runtime::ConversionResult result = runtime::from_msg(message_, plain_);
    if (!result.ok()) return result.field;
    deliver_(sink, plain_, receive_ns);
    return nullptr;
  }

 private:
  runtime::TopicSpec<Message> spec_;
  Deliver deliver_;
  typename runtime::PubSubTypeOf<Message>::type type_;
  Message message_;
  Plain plain_;
};

std::vector<std::unique_ptr<TopicDecoder>> make_decoders() {
  namespace topics = runtime::topics;
  std::vector<std::unique_ptr<TopicDecoder>> decoders;
  decoders.push_back(std::make_unique<Decoder<msg::GroundTruth, GroundTruth>>(
      topics::kGroundTruth, [](SampleSink& sink, const GroundTruth& v, std::int64_t) { sink.on_truth(v); }));
  decoders.push_back(std::make_unique<Decoder<msg::PlannerReference, PlannerReference>>(
      topics::kPlannerReference, [](SampleSink& sink, const PlannerReference& v, std::int64_t) { sink.on_reference(v); }));
  decoders.push_back(std::make_unique<Decoder<msg::WbcGrf, GrfReport>>(
      topics::kWbcGrf, [](SampleSink& sink, const GrfReport& v, std::int64_t) { sink.on_grf(v); }));
  decoders.push_back(std::make_unique<Decoder<msg::EstimatorState, BaseState>>(
      topics::kEstimatorState, [](SampleSink& sink, const BaseState& v, std::int64_t) { sink.on_estimate(v); }));
  decoders.push_back(std::make_unique<Decoder<msg::HalState, HalState>>(
      topics::kHalState, [](SampleSink& sink, const HalState& v, std::int64_t t) { sink.on_hal(v, t); }));
  decoders.push_back(std::make_unique<Decoder<msg::WbcCommand, JointCommand>>(
      topics::kWbcCommand, [](SampleSink& sink, const JointCommand& v, std::int64_t t) { sink.on_command(v, t); }));
  return decoders;
}

std::string schema_name(const mcap::Reader& reader, const mcap::Channel& channel) {
  const auto schema = reader.schemas().find(channel.schema_id);
  return schema == reader.schemas().end() ? std::string("(no schema)") : schema->second.name;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

}  // namespace

void check_topics(const mcap::Reader& reader) {
  const auto decoders = make_decoders();
  std::vector<std::string> present, missing;
  for (const auto& [id, channel] : reader.channels()) {
    present.push_back(channel.topic);
    for (const auto& decoder : decoders) {
      if (decoder->topic() != channel.topic) continue;
      if (channel.message_encoding != "cdr" || schema_name(reader, channel) != decoder->type_name()) {
        throw std::runtime_error(reader.path() + ": topic '" + channel.topic + "' carries " + schema_name(reader, channel) +
                                 " (" + channel.message_encoding + "), not " + decoder->type_name() + " (cdr)");
      }
    }
  }
  std::sort(present.begin(), present.end());
  present.erase(std::unique(present.begin(), present.end()), present.end());
  for (const std::string_view topic : kRequiredTopics) {
    if (!std::binary_search(present.begin(), present.end(), std::string(topic))) missing.emplace_back(topic);
  }
  if (!missing.empty()) {
    throw std::runtime_error(reader.path() + ": the recording lacks topic(s) the report needs: " + joined(missing) +
                             " (it has: " + joined(present) + ")");
  }
}

RecordingContents read_recording(mcap::Reader& reader, SampleSink& sink) {
  const auto decoders = make_decoders();
  std::map<std::uint16_t, TopicDecoder*> by_channel;
  RecordingContents contents;
  for (const auto& [id, channel] : reader.channels()) {
    for (const auto& decoder : decoders) {
      if (decoder->topic() == channel.topic) {
        by_channel[id] = decoder.get();
        contents.topics[channel.topic];
      }
    }
  }
  Payload payload;
  bool first = true;
  reader.read_messages(
      [&](const mcap::Message& message) {
        contents.first_log_time_ns = first ? message.log_time : std::min(contents.first_log_time_ns, message.log_time);
        contents.last_log_time_ns = std::max(contents.last_log_time_ns, message.log_time);
        first = false;
        const auto decoder = by_channel.find(message.channel_id);
        if (decoder == by_channel.end()) return !runtime::shutdown_requested();
        const auto size = static_cast<std::uint32_t>(message.data.size());
        if (payload.max_size < size) payload.reserve(size);
        std::memcpy(payload.data, message.data.data(), size);
        payload.length = size;
        payload.pos = 0;
        TopicCounts& counts = contents.topics[std::string(decoder->second->topic())];
        ++counts.messages;
        if (const char* problem = decoder->second->decode(payload, static_cast<std::int64_t>(message.log_time), sink)) {
          ++counts.invalid;
          sink.on_invalid(decoder->second->topic(), problem);
        }
        return !runtime::shutdown_requested();
      },
      mcap::MessageOrder::kLogTime);
  contents.warnings = reader.warnings();
  return contents;
}

}  // namespace groove::report
