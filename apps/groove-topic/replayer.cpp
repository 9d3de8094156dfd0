#include "replayer.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "groove/mcap/reader.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/qos.hpp"
#include "groove/runtime/shutdown.hpp"
#include "message_catalog.hpp"
#include "raw_type.hpp"

namespace groove::topic {
namespace {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

constexpr std::int32_t kWriterDepth = 4096;

std::string metadata(const mcap::Channel& channel, const std::string& key) {
  const auto it = channel.metadata.find(key);
  return it == channel.metadata.end() ? "" : it->second;
}

}  // namespace

ReplayReport replay(runtime::Participant& participant, const ReplayOptions& options) {
  if (!(options.rate > 0.0)) throw std::runtime_error("--rate must be > 0");
  mcap::Reader reader(options.file);
  for (const auto& warning : reader.warnings()) GROOVE_LOG_WARN("%s: %s", options.file.c_str(), warning.c_str());

  for (const auto& wanted : options.topics) {
    const bool present = std::any_of(reader.channels().begin(), reader.channels().end(),
                                     [&](const auto& entry) { return entry.second.topic == wanted; });
    if (!present) throw std::runtime_error(options.file + ": no channel for topic '" + wanted + "'");
  }

  // Largest payload per channel: the initial size of the writer's payload buffers.
  std::map<std::uint16_t, std::uint32_t> largest;
  reader.read_messages(
      [&](const mcap::Message& m) {
        largest[m.channel_id] = std::max<std::uint32_t>(largest[m.channel_id], static_cast<std::uint32_t>(m.data.size()));
        return true;
      },
      mcap::MessageOrder::kFile);

  dds::Publisher* publisher = participant.dds().create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  if (publisher == nullptr) throw std::runtime_error("cannot create a DDS publisher");
  struct Output {
    std::string topic;
    dds::DataWriter* writer = nullptr;
    bool reliable = true;
  };
  std::map<std::uint16_t, Output> outputs;
  const auto cleanup = [&] {
    publisher->delete_contained_entities();
    participant.dds().delete_publisher(publisher);
  };
  try {
    for (const auto& [id, channel] : reader.channels()) {
      if (!options.topics.empty() &&
          std::find(options.topics.begin(), options.topics.end(), channel.topic) == options.topics.end()) {
        continue;
      }
      const auto schema = reader.schemas().find(channel.schema_id);
      if (channel.message_encoding != "cdr" || schema == reader.schemas().end() || schema->second.name.empty()) {
        GROOVE_LOG_WARN("not replaying '%s': message encoding '%s' without a named schema", channel.topic.c_str(),
                        channel.message_encoding.c_str());
        continue;
      }
      const runtime::QosClass qos_class =
          qos_class_from_string(metadata(channel, "qos_class")).value_or(runtime::QosClass::kControlStream);
      dds::DataWriterQos qos = runtime::writer_qos(qos_class);
      const bool reliable = metadata(channel, "reliability") != "best_effort";
      qos.reliability().kind = reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
      qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(5, 0);
      if (metadata(channel, "durability") == "transient_local") {
        qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;  // keeps the class's depth: a latched topic
      } else {
        qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
        qos.resource_limits().max_samples = kWriterDepth;
        qos.resource_limits().max_samples_per_instance = kWriterDepth;
        qos.resource_limits().allocated_samples = 64;
      }
      auto& topic = participant.topic(channel.topic,
                                      dds::TypeSupport(new RawPubSubType(schema->second.name, std::max(largest[id], 4u))));
      Output output{channel.topic, publisher->create_datawriter(&topic, qos), reliable};
      if (output.writer == nullptr) throw std::runtime_error("cannot create a DDS writer for '" + channel.topic + "'");
      outputs.emplace(id, output);
    }
    if (outputs.empty()) throw std::runtime_error(options.file + ": nothing to replay");

    if (options.wait_for_subscribers) {
      for (const auto& [id, output] : outputs) {
        const auto deadline = Clock::now() + options.discovery_timeout;
        dds::PublicationMatchedStatus matched;
        while (output.writer->get_publication_matched_status(matched) == ReturnCode_t::RETCODE_OK &&
               matched.current_count == 0) {
          if (runtime::shutdown_requested()) break;
          if (Clock::now() >= deadline) throw std::runtime_error("no subscriber for '" + output.topic + "' appeared");
          runtime::sleep_unless_shutdown(std::chrono::milliseconds(10));
        }
      }
    }

    runtime::sleep_unless_shutdown(options.delay);

    ReplayReport report;
    report.topics = outputs.size();
    const auto started = Clock::now();
    RawSample sample;
    do {
      const auto pass_start = Clock::now();
      bool first = true;
      mcap::Timestamp first_log_time = 0;
      reader.read_messages(
          [&](const mcap::Message& m) {
            const auto output = outputs.find(m.channel_id);
            if (output == outputs.end()) return !runtime::shutdown_requested();
            if (first) {
              first_log_time = m.log_time;
              first = false;
            }
            const auto offset = std::chrono::nanoseconds(static_cast<std::int64_t>(
                static_cast<double>(m.log_time - std::min(m.log_time, first_log_time)) / options.rate));
            const auto due = pass_start + offset;
            if (due > Clock::now() && runtime::sleep_unless_shutdown(due - Clock::now())) return false;
            sample.payload.assign(m.data.begin(), m.data.end());
            if (output->second.writer->write(&sample)) {
              ++report.messages;
            } else {
              ++report.not_written;
            }
            return !runtime::shutdown_requested();
          },
          mcap::MessageOrder::kLogTime);
      ++report.passes;
    } while (options.loop && !runtime::shutdown_requested());

    for (const auto& [id, output] : outputs) {
      if (output.reliable) output.writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
    }
    report.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    cleanup();
    return report;
  } catch (...) {
    cleanup();
    throw;
  }
}

}  // namespace groove::topic
