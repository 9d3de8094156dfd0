#pragma once
// Typed publishers and subscribers over one TopicSpec (topics.hpp). Entities are created once at
// set-up; publish()/take() do no string lookups and no type erasure, and with the preallocated
// history and fixed-size messages they do not allocate in groove's code.
//
// With GROOVE_FAULTS naming the topic (fault_injection.hpp), publish() or take() passes the samples
// through a FaultInjector; its counts are logged when the endpoint is destroyed.
//
// A sample whose CDR payload does not deserialize (truncated, an unknown encapsulation, a boolean
// byte other than 0/1: CheckedPubSubType in topics.hpp) never leaves take(): Fast DDS drops it,
// the Subscriber counts it (malformed_samples()) and logs the first one and every 1000th, and the
// total when it is destroyed. Whatever a publisher on the domain sends, take() does not throw.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "groove/runtime/fault_injection.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/participant.hpp"
#include "groove/runtime/qos.hpp"
#include "groove/runtime/topics.hpp"

namespace groove::runtime {

namespace detail {
inline eprosima::fastrtps::Duration_t to_dds_duration(std::chrono::nanoseconds duration) {
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(duration);
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(seconds.count()),
                                        static_cast<std::uint32_t>((duration - seconds).count()));
}

// Polls `done` every millisecond until it holds or `timeout` passes (set-up code only).
template <class Predicate>
bool poll_until(Predicate done, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

template <class Message>
std::unique_ptr<FaultInjector<Message>> make_injector(std::string_view topic, FaultDirection direction) {
  const std::optional<FaultSpec> spec = faults_from_environment(topic, direction);
  if (!spec) return nullptr;
  GROOVE_LOG_WARN("fault injection on %s (%s): %s", std::string(topic).c_str(),
                  direction == FaultDirection::kIn ? "in" : "out", spec->describe().c_str());
  return std::make_unique<FaultInjector<Message>>(*spec);
}

template <class Message>
void log_fault_counts(std::string_view topic, const FaultInjector<Message>* injector) {
  if (injector == nullptr) return;
  const FaultCounts& c = injector->counts();
  GROOVE_LOG_INFO("fault injection on %s: %llu samples, %llu dropped, %llu corrupted, %llu reordered",
                  std::string(topic).c_str(), static_cast<unsigned long long>(c.samples),
                  static_cast<unsigned long long>(c.dropped), static_cast<unsigned long long>(c.corrupted),
                  static_cast<unsigned long long>(c.reordered));
}
}  // namespace detail

template <class Message>
class Publisher {
 public:
  Publisher(Participant& participant, const TopicSpec<Message>& spec) : participant_(participant) {
    namespace dds = eprosima::fastdds::dds;
    auto& topic = participant.topic(std::string(spec.name),
                                    dds::TypeSupport(new typename PubSubTypeOf<Message>::type()));
    publisher_ = participant.dds().create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    if (publisher_ != nullptr) writer_ = publisher_->create_datawriter(&topic, writer_qos(spec.qos));
    if (writer_ == nullptr) {
      throw std::runtime_error("cannot create a writer for '" + std::string(spec.name) +
                               "' (with security on: is this process allowed to publish it?)");
    }
    source_ = participant.name().substr(0, 31);
    topic_name_ = spec.name;
    injector_ = detail::make_injector<Message>(spec.name, FaultDirection::kOut);
    if (injector_) out_ = std::make_unique<Message>();
  }
  ~Publisher() {
    detail::log_fault_counts(topic_name_, injector_.get());
    if (publisher_ != nullptr) {
      publisher_->delete_contained_entities();
      participant_.dds().delete_publisher(publisher_);
    }
  }
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;

  // Fills header.source and header.sequence_number, then writes. The caller sets stamp and tick.
  // False when DDS did not accept the sample. With fault injection the samples that are due are
  // written instead (none when this one is dropped or held back); false when one of them failed.
  bool publish(Message& message) {
    message.header().source(source_);
    message.header().sequence_number(sequence_number_);
    if (!injector_) {
      const bool written = write(message);
      if (written) ++sequence_number_;
      return written;
    }
    ++sequence_number_;  // a sample the injection loses leaves a gap, as on a lossy link
    injector_->push(message);
    bool written = true;
    while (injector_->pop(*out_)) written = write(*out_) && written;
    return written;
  }

  // Header tick of the newest sample written to DDS (after fault injection); nullopt before the first.
  std::optional<std::uint64_t> newest_written_tick() const { return newest_written_tick_; }

  int matched_subscribers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

  bool wait_for_subscribers(int count, std::chrono::nanoseconds timeout) const {
    return detail::poll_until([&] { return matched_subscribers() >= count; }, timeout);
  }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  bool write(Message& message) {
    const bool written = writer_->write(&message);
    if (written) {
      const std::uint64_t tick = message.header().tick();
      if (!newest_written_tick_ || tick > *newest_written_tick_) newest_written_tick_ = tick;
    }
    return written;
  }

  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::string source_;
  std::string_view topic_name_;
  std::uint32_t sequence_number_ = 0;
  std::optional<std::uint64_t> newest_written_tick_;
  std::unique_ptr<FaultInjector<Message>> injector_;
  std::unique_ptr<Message> out_;  // a sample the injector hands on
};

template <class Message>
class Subscriber {
 public:
  Subscriber(Participant& participant, const TopicSpec<Message>& spec) : participant_(participant) {
    namespace dds = eprosima::fastdds::dds;
    auto& topic = participant.topic(std::string(spec.name),
                                    dds::TypeSupport(new typename PubSubTypeOf<Message>::type()));
    subscriber_ = participant.dds().create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (subscriber_ != nullptr) reader_ = subscriber_->create_datareader(&topic, reader_qos(spec.qos));
    if (reader_ == nullptr) {
      throw std::runtime_error("cannot create a reader for '" + std::string(spec.name) +
                               "' (with security on: is this process allowed to subscribe to it?)");
    }
    // The participant keeps the type support registered first under the type's name: it must be
    // the checked one, or a malformed sample would throw out of take().
    using Checked = typename PubSubTypeOf<Message>::type;
    if (dynamic_cast<const Checked*>(participant.dds().find_type(topic.get_type_name()).get()) == nullptr) {
      throw std::runtime_error("'" + std::string(spec.name) + "': type " + topic.get_type_name() +
                               " is registered in this participant without runtime::PubSubTypeOf's type support");
    }
    topic_name_ = spec.name;
    injector_ = detail::make_injector<Message>(spec.name, FaultDirection::kIn);
    if (injector_) in_ = std::make_unique<Message>();
    newest_ = std::make_unique<Message>();
  }
  ~Subscriber() {
    detail::log_fault_counts(topic_name_, injector_.get());
    if (malformed_ > 0) {
      GROOVE_LOG_WARN("%s: %llu malformed samples rejected", std::string(topic_name_).c_str(),
                      static_cast<unsigned long long>(malformed_));
    }
    if (subscriber_ != nullptr) {
      subscriber_->delete_contained_entities();
      participant_.dds().delete_subscriber(subscriber_);
    }
  }
  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;

  // Takes the oldest unread sample into `out`; false when there is none (`out` may then have
  // been overwritten by a malformed sample that was dropped). With fault injection: the oldest
  // sample the injector hands on, fed with what DDS has delivered.
  bool take(Message& out) {
    if (!injector_) return take_from_dds(out);
    while (!injector_->pop(out)) {
      if (!take_from_dds(*in_)) return false;
      injector_->push(*in_);
    }
    return true;
  }

  // Header tick of the newest sample DDS delivered to this reader (before fault injection);
  // nullopt before the first. A lockstep bridge knows from it that tick k was answered.
  std::optional<std::uint64_t> newest_received_tick() const { return newest_received_tick_; }

  // Takes every unread sample and keeps the newest in `out`; false when there was none.
  bool take_latest(Message& out) {
    bool any = false;
    while (take(*newest_)) {
      out = *newest_;
      any = true;
    }
    return any;
  }

  // When the writer wrote the sample last taken from DDS (before fault injection): its DDS source
  // timestamp, ns since the epoch of the writer's system clock; nullopt before the first. Between
  // two writers on one computer (or on clock-synchronised ones) the difference of two such stamps
  // is the time between the two writes, whenever the reader got to the samples.
  std::optional<std::int64_t> last_source_timestamp_ns() const { return last_source_timestamp_ns_; }

  // Samples whose payload did not deserialize, dropped by this reader's take() since it was created.
  std::uint64_t malformed_samples() const { return malformed_; }

  // Blocks until an unread sample is there or `timeout` passes.
  bool wait(std::chrono::nanoseconds timeout) {
    return reader_->wait_for_unread_message(detail::to_dds_duration(timeout));
  }

  int matched_publishers() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

  bool wait_for_publishers(int count, std::chrono::nanoseconds timeout) const {
    return detail::poll_until([&] { return matched_publishers() >= count; }, timeout);
  }

  // Samples DDS reports lost on this reader since it was created.
  std::int32_t lost_samples() const {
    eprosima::fastdds::dds::SampleLostStatus status;
    reader_->get_sample_lost_status(status);
    return status.total_count;
  }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  bool take_from_dds(Message& out) {
    using Checked = typename PubSubTypeOf<Message>::type;
    eprosima::fastdds::dds::SampleInfo info;
    for (;;) {
      const std::uint64_t rejected_before = Checked::rejected_on_this_thread();
      const bool taken = reader_->take_next_sample(&out, &info) == ReturnCode_t::RETCODE_OK;
      count_malformed(Checked::rejected_on_this_thread() - rejected_before);
      if (!taken) return false;
      if (!info.valid_data) continue;
      const std::uint64_t tick = out.header().tick();
      if (!newest_received_tick_ || tick > *newest_received_tick_) newest_received_tick_ = tick;
      last_source_timestamp_ns_ = info.source_timestamp.to_ns();
      return true;
    }
  }

  void count_malformed(std::uint64_t rejected) {
    for (; rejected > 0; --rejected) {
      if (log_first_then_every_1000th(++malformed_)) {
        GROOVE_LOG_WARN("%.*s: malformed sample rejected: its CDR payload does not deserialize (%llu rejected so far)",
                        static_cast<int>(topic_name_.size()), topic_name_.data(),
                        static_cast<unsigned long long>(malformed_));
      }
    }
  }

  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::string_view topic_name_;
  std::optional<std::uint64_t> newest_received_tick_;
  std::optional<std::int64_t> last_source_timestamp_ns_;
  std::unique_ptr<FaultInjector<Message>> injector_;
  std::unique_ptr<Message> in_;  // a sample DDS delivered, before the injector
  std::unique_ptr<Message> newest_;  // take_latest()'s candidate: `out` keeps the newest valid one
  std::uint64_t malformed_ = 0;
};

}  // namespace groove::runtime
