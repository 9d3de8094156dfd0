#include "recorder.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <thread>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TopicDescription.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <groove/msg/common.h>

#include "groove/mcap/writer.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/qos.hpp"
#include "groove/runtime/shutdown.hpp"
#include "raw_type.hpp"

namespace groove::topic {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using Clock = std::chrono::steady_clock;

// Samples a reader holds before it stops acknowledging (the writer then waits): about 4 s of a
// 1 kHz topic, a margin for a slow disk.
constexpr std::int32_t kReaderDepth = 4096;
constexpr std::chrono::milliseconds kPollPeriod{5};

std::uint64_t system_now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Logs each match and unmatch of a recorder's reader, so a user (or a test) sees when a publisher
// has been found.
class MatchLogger : public dds::DataReaderListener {
 public:
  void on_subscription_matched(dds::DataReader* reader, const dds::SubscriptionMatchedStatus& status) override {
    GROOVE_LOG_INFO("%s: %s a publisher (%d matched)", reader->get_topicdescription()->get_name().c_str(),
                    status.current_count_change > 0 ? "matched" : "lost", status.current_count);
  }
};

struct Stream {
  std::string topic;
  const MessageType* type = nullptr;
  runtime::QosClass qos_class = runtime::QosClass::kControlStream;
  bool reliable = true;
  bool transient_local = false;
  dds::DataReader* reader = nullptr;
  std::uint16_t channel_id = 0;  // in the current file
  std::map<rtps::GUID_t, std::int64_t> last_sequence;  // per DDS writer
  TopicReport report;
};

class Recording {
 public:
  Recording(ToolParticipant& participant, const MessageCatalog& catalog, const RecorderOptions& options)
      : participant_(participant.participant()), tool_(participant), catalog_(catalog), options_(options) {
    subscriber_ = participant_.dds().create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (subscriber_ == nullptr) throw std::runtime_error("cannot create a DDS subscriber");
  }

  ~Recording() {
    subscriber_->delete_contained_entities();
    participant_.dds().delete_subscriber(subscriber_);
  }

  RecordingReport run() {
    const auto started = Clock::now();
    const double cpu_started = cpu_seconds();
    open_file();
    if (options_.all) {
      for (const auto& topic : catalog_.topics()) {
        subscribe(topic.name, *catalog_.find_type(topic.type_name), topic.qos, true, topic.qos == runtime::QosClass::kLatched);
      }
    } else {
      for (const auto& name : options_.topics) {
        if (const GrooveTopic* topic = catalog_.find_topic(name)) {
          subscribe(name, *catalog_.find_type(topic->type_name), topic->qos, true, topic->qos == runtime::QosClass::kLatched);
        } else {
          waiting_for_.insert(name);  // its type comes from discovery
        }
      }
    }
    GROOVE_LOG_INFO("recording %zu topic(s) to %s%s", streams_.size(), writer_->path().c_str(),
                    waiting_for_.empty() && !options_.all ? "" : "; more as discovery finds them");

    auto next_flush = Clock::now() + options_.chunk_interval;
    auto next_discovery = Clock::now();
    while (!runtime::shutdown_requested()) {
      const auto now = Clock::now();
      if (options_.duration.count() > 0 && now - started >= options_.duration) break;
      if (now >= next_discovery) {
        follow_discovery();
        next_discovery = now + std::chrono::milliseconds(200);
      }
      // Polled rather than woken per sample: at 10 kHz the thread hand-offs of a wake-up per sample
      // cost more CPU than the samples (measured: 40 % of a core against 29 % polled). The readers'
      // KEEP_ALL histories hold what arrives meanwhile.
      std::this_thread::sleep_for(kPollPeriod);
      for (const auto& stream : streams_) drain(*stream);
      if (Clock::now() >= next_flush) {
        writer_->flush();
        next_flush = Clock::now() + options_.chunk_interval;
      }
      if (options_.split_size > 0 && writer_->bytes_written() >= options_.split_size) {
        close_file();
        open_file();
      }
    }
    for (const auto& stream : streams_) drain(*stream);
    close_file();

    RecordingReport report;
    report.files = files_;
    report.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    report.cpu_percent = report.seconds > 0 ? 100.0 * (cpu_seconds() - cpu_started) / report.seconds : 0.0;
    for (const auto& stream : streams_) {
      dds::SampleLostStatus lost;
      stream->reader->get_sample_lost_status(lost);
      dds::SampleRejectedStatus rejected;
      stream->reader->get_sample_rejected_status(rejected);
      stream->report.dds_lost = lost.total_count;
      stream->report.dds_rejected = rejected.total_count;
      report.messages += stream->report.messages;
      report.bytes += stream->report.bytes;
      report.dropped += stream->report.sequence_gaps;
      report.topics.push_back(stream->report);
    }
    for (const auto& name : waiting_for_) report.skipped.push_back(name + " (no publisher was discovered)");
    for (const auto& [name, reason] : skipped_) report.skipped.push_back(name + " (" + reason + ")");
    for (const auto& file : files_) report.file_bytes += std::filesystem::file_size(file);
    return report;
  }

 private:
  void subscribe(const std::string& name, const MessageType& type, runtime::QosClass qos_class, bool reliable,
                 bool transient_local) {
    auto stream = std::make_unique<Stream>();
    stream->topic = name;
    stream->type = &type;
    stream->qos_class = qos_class;
    stream->reliable = reliable;
    stream->transient_local = transient_local;
    stream->report.topic = name;
    stream->report.type_name = type.name;

    auto& topic = participant_.topic(name, dds::TypeSupport(new RawPubSubType(type.name, type.max_serialized_size)));
    dds::DataReaderQos qos = runtime::reader_qos(qos_class);
    qos.reliability().kind = reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
    qos.durability().kind = transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
    qos.resource_limits().max_samples = kReaderDepth;
    qos.resource_limits().max_samples_per_instance = kReaderDepth;
    qos.resource_limits().allocated_samples = 256;
    stream->reader = subscriber_->create_datareader(&topic, qos, &match_logger_, dds::StatusMask::subscription_matched());
    if (stream->reader == nullptr) throw std::runtime_error("cannot create a DDS reader for '" + name + "'");
    add_channel(*stream);
    streams_.push_back(std::move(stream));
  }

  // Topics that only discovery can resolve: named ones that are not groove's, and with --all,
  // every topic someone publishes.
  void follow_discovery() {
    if (!options_.all && waiting_for_.empty()) return;
    const Graph graph = tool_.graph();
    for (const auto& [guid, writer] : graph.writers) {
      const bool wanted = options_.all || waiting_for_.count(writer.topic) > 0;
      if (!wanted || recorded(writer.topic) || skipped_.count(writer.topic) > 0) continue;
      const MessageType* type = catalog_.find_type(writer.type_name);
      if (type == nullptr) {
        GROOVE_LOG_WARN("skipping topic '%s': its type '%s' is not one of groove's, so no schema can be stored",
                        writer.topic.c_str(), writer.type_name.c_str());
        skipped_[writer.topic] = "type " + writer.type_name + " unknown to groove";
        waiting_for_.erase(writer.topic);
        continue;
      }
      subscribe(writer.topic, *type, runtime::QosClass::kControlStream, writer.reliable, writer.transient_local);
      waiting_for_.erase(writer.topic);
      GROOVE_LOG_INFO("recording topic '%s' (%s)", writer.topic.c_str(), writer.type_name.c_str());
    }
  }

  bool recorded(const std::string& topic) const {
    for (const auto& stream : streams_) {
      if (stream->topic == topic) return true;
    }
    return false;
  }

  void drain(Stream& stream) {
    dds::SampleInfo info;
    while (stream.reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const rtps::GUID_t& source = info.sample_identity.writer_guid();
      const std::int64_t sequence = info.sample_identity.sequence_number().to64long();
      const auto last = stream.last_sequence.find(source);
      if (last == stream.last_sequence.end()) {
        stream.report.published_before_match += static_cast<std::uint64_t>(std::max<std::int64_t>(sequence - 1, 0));
      } else if (sequence > last->second + 1) {
        stream.report.sequence_gaps += static_cast<std::uint64_t>(sequence - last->second - 1);
      }
      stream.last_sequence[source] = sequence;

      mcap::Message message;
      message.channel_id = stream.channel_id;
      message.log_time = info.reception_timestamp.to_ns() > 0 ? static_cast<std::uint64_t>(info.reception_timestamp.to_ns())
                                                               : system_now_ns();
      message.publish_time = static_cast<std::uint64_t>(info.source_timestamp.to_ns());
      message.sequence = static_cast<std::uint32_t>(sequence);
      read_header(message);
      message.data = sample_.payload;
      writer_->write(message);
      ++stream.report.messages;
      stream.report.bytes += sample_.payload.size();
    }
  }

  // Every groove message starts with a Header: take its stamp and sequence number from there.
  void read_header(mcap::Message& message) {
    try {
      eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(sample_.payload.data()), sample_.payload.size());
      eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
      cdr.read_encapsulation();
      header_.deserialize(cdr);
      message.publish_time = header_.stamp_ns();
      message.sequence = header_.sequence_number();
    } catch (const eprosima::fastcdr::exception::Exception&) {
      // Too short for a header: keep the DDS source timestamp and sequence number.
    }
  }

  void open_file() {
    const std::string path = options_.split_size > 0 ? split_file_name(options_.output, files_.size()) : options_.output;
    if (std::filesystem::exists(path)) {
      throw std::runtime_error(path + ": exists; the recorder does not overwrite recordings (remove it or choose another --output)");
    }
    writer_ = std::make_unique<mcap::Writer>(path, mcap::WriterOptions{"", "groove-topic", options_.chunk_size});
    files_.push_back(path);
    schema_ids_.clear();
    for (const auto& stream : streams_) add_channel(*stream);
  }

  void close_file() {
    writer_->close();
    GROOVE_LOG_INFO("closed %s (%llu messages)", writer_->path().c_str(),
                    static_cast<unsigned long long>(writer_->message_count()));
  }

  void add_channel(Stream& stream) {
    auto schema = schema_ids_.find(stream.type->name);
    if (schema == schema_ids_.end()) {
      const auto& idl = stream.type->idl;
      const auto id = writer_->add_schema(stream.type->name, "omgidl",
                                          {reinterpret_cast<const std::uint8_t*>(idl.data()), idl.size()});
      schema = schema_ids_.emplace(stream.type->name, id).first;
    }
    stream.channel_id = writer_->add_channel(
        schema->second, stream.topic, "cdr",
        {{"qos_class", std::string(to_string(stream.qos_class))},
         {"reliability", stream.reliable ? "reliable" : "best_effort"},
         {"durability", stream.transient_local ? "transient_local" : "volatile"}});
  }

  runtime::Participant& participant_;
  ToolParticipant& tool_;
  const MessageCatalog& catalog_;
  const RecorderOptions& options_;
  dds::Subscriber* subscriber_ = nullptr;
  MatchLogger match_logger_;
  std::vector<std::unique_ptr<Stream>> streams_;
  std::set<std::string> waiting_for_;
  std::map<std::string, std::string> skipped_;
  std::unique_ptr<mcap::Writer> writer_;
  std::map<std::string, std::uint16_t> schema_ids_;
  std::vector<std::string> files_;
  RawSample sample_;
  msg::Header header_;  // constructed once: generated constructors register TypeObjects
};

}  // namespace

std::string split_file_name(const std::string& output, std::size_t index) {
  const std::filesystem::path path(output);
  return (path.parent_path() / (path.stem().string() + "_" + std::to_string(index) + path.extension().string())).string();
}

RecordingReport record(ToolParticipant& participant, const MessageCatalog& catalog, const RecorderOptions& options) {
  Recording recording(participant, catalog, options);
  return recording.run();
}

}  // namespace groove::topic
