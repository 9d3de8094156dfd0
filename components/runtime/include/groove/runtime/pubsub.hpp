#pragma once
// Typed publishers and subscribers over one TopicSpec (topics.hpp). Entities are created once at
// set-up; publish()/take() do no string lookups and no type erasure, and with the preallocated
// history and fixed-size messages they do not allocate in groove's code.

#include <chrono>
#include <cstdint>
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
  }
  ~Publisher() {
    if (publisher_ != nullptr) {
      publisher_->delete_contained_entities();
      participant_.dds().delete_publisher(publisher_);
    }
  }
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;

  // Fills header.source and header.sequence_number, then writes. The caller sets stamp and tick.
  // False when DDS did not accept the sample.
  bool publish(Message& message) {
    message.header().source(source_);
    message.header().sequence_number(sequence_number_);
    const bool written = writer_->write(&message);
    if (written) ++sequence_number_;
    return written;
  }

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
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::string source_;
  std::uint32_t sequence_number_ = 0;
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
  }
  ~Subscriber() {
    if (subscriber_ != nullptr) {
      subscriber_->delete_contained_entities();
      participant_.dds().delete_subscriber(subscriber_);
    }
  }
  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;

  // Takes the oldest unread sample into `out`; false when there is none.
  bool take(Message& out) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&out, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) return true;
    }
    return false;
  }

  // Takes every unread sample and keeps the newest in `out`; false when there was none.
  bool take_latest(Message& out) {
    bool any = false;
    while (take(out)) any = true;
    return any;
  }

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
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace groove::runtime
