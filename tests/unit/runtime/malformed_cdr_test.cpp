// A malformed CDR payload is a counted rejection, never an exception: the type support of every
// topic (CheckedPubSubType, topics.hpp) on hand-made broken payloads, and a Subscriber fed broken
// samples over DDS by a writer that sends raw bytes (groove-topic's RawPubSubType, as a replay of a
// damaged recording would), and a Subscriber refusing a participant whose type support for its
// topic is not the checked one.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <fastcdr/exceptions/BadParamException.h>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/qos.hpp"
#include "raw_type.hpp"

namespace groove::runtime {
namespace {

using namespace std::chrono_literals;
using Bytes = std::vector<std::uint8_t>;
using Payload = eprosima::fastrtps::rtps::SerializedPayload_t;

template <class Message>
Bytes serialize(Message message) {
  typename PubSubTypeOf<Message>::type type_support;
  Payload payload(type_support.m_typeSize);
  EXPECT_TRUE(type_support.serialize(&message, &payload));
  return {payload.data, payload.data + payload.length};
}

template <class TypeSupport, class Message>
bool deserialize(TypeSupport& type_support, const Bytes& bytes, Message& out) {
  Payload payload(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type_support.deserialize(&payload, &out);
}

Bytes truncated(Bytes bytes) {
  bytes.resize(bytes.size() / 2);
  return bytes;
}

// The representation identifier (first two bytes) of a kind that is neither CDR nor PL_CDR.
Bytes unknown_encapsulation(Bytes bytes) {
  bytes[1] = 0x7f;
  return bytes;
}

// The payload of `with_flag` with the byte where it differs from `without_flag` (one boolean
// member, true in one and false in the other) set to 2: a boolean that is neither 0 nor 1.
Bytes boolean_byte_2(const Bytes& with_flag, const Bytes& without_flag) {
  EXPECT_EQ(with_flag.size(), without_flag.size());
  Bytes bytes = with_flag;
  int differing = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (with_flag[i] != without_flag[i]) {
      bytes[i] = 2;
      ++differing;
    }
  }
  EXPECT_EQ(differing, 1);
  return bytes;
}

template <class Message>
Message of_tick(std::uint64_t tick) {
  Message message;
  message.header().tick(tick);
  return message;
}

// Valid payloads still round-trip; a truncated payload, an empty one and an unknown encapsulation
// are rejected and counted. The generated type support throws on the unknown encapsulation: that
// is the exception the check turns into a rejection.
template <class Message, class Generated>
void expect_checked() {
  using Checked = typename PubSubTypeOf<Message>::type;
  static_assert(std::is_base_of_v<Generated, Checked>);
  Checked checked;
  const std::string type = checked.getName();
  const Bytes valid = serialize(of_tick<Message>(42));
  Message out;
  ASSERT_TRUE(deserialize(checked, valid, out)) << type;
  EXPECT_EQ(out.header().tick(), 42U) << type;

  const std::uint64_t before = Checked::rejected_on_this_thread();
  EXPECT_FALSE(deserialize(checked, truncated(valid), out)) << type;
  EXPECT_FALSE(deserialize(checked, Bytes{}, out)) << type;
  EXPECT_FALSE(deserialize(checked, unknown_encapsulation(valid), out)) << type;
  EXPECT_EQ(Checked::rejected_on_this_thread() - before, 3U) << type;

  Generated generated;
  EXPECT_THROW(deserialize(generated, unknown_encapsulation(valid), out), eprosima::fastcdr::exception::BadParamException)
      << type;
  ASSERT_TRUE(deserialize(checked, serialize(of_tick<Message>(43)), out)) << type;
  EXPECT_EQ(out.header().tick(), 43U) << type;
}

TEST(CheckedTypeSupport, EveryMessageTypeRejectsBrokenPayloadsWithoutThrowing) {
  expect_checked<msg::HalState, msg::HalStatePubSubType>();
  expect_checked<msg::HalStatus, msg::HalStatusPubSubType>();
  expect_checked<msg::WbcCommand, msg::WbcCommandPubSubType>();
  expect_checked<msg::WbcGrf, msg::WbcGrfPubSubType>();
  expect_checked<msg::EstimatorState, msg::EstimatorStatePubSubType>();
  expect_checked<msg::PlannerReference, msg::PlannerReferencePubSubType>();
  expect_checked<msg::OperatorCommand, msg::OperatorCommandPubSubType>();
  expect_checked<msg::ModeRequest, msg::ModeRequestPubSubType>();
  expect_checked<msg::Heartbeat, msg::HeartbeatPubSubType>();
  expect_checked<msg::GroundTruth, msg::GroundTruthPubSubType>();
  expect_checked<msg::Disturbance, msg::DisturbancePubSubType>();
}

Bytes hal_state_with_contact_switch_byte_2() {
  msg::HalState with = of_tick<msg::HalState>(5), without = of_tick<msg::HalState>(5);
  with.has_contact_switches(true);
  return boolean_byte_2(serialize(with), serialize(without));
}

Bytes wbc_command_with_targets_byte_2() {
  msg::WbcCommand with = of_tick<msg::WbcCommand>(5), without = of_tick<msg::WbcCommand>(5);
  with.has_joint_targets(true);
  return boolean_byte_2(serialize(with), serialize(without));
}

// The two inputs the fuzzer found (tests/fuzz/msgs/corpus/): fastcdr throws on these.
TEST(CheckedTypeSupport, BooleanByteOtherThanZeroOrOneIsRejected) {
  msg::HalState state;
  msg::HalStatePubSubType generated_state;
  EXPECT_THROW(deserialize(generated_state, hal_state_with_contact_switch_byte_2(), state),
               eprosima::fastcdr::exception::BadParamException);
  PubSubTypeOf<msg::HalState>::type checked_state;
  EXPECT_FALSE(deserialize(checked_state, hal_state_with_contact_switch_byte_2(), state));

  msg::WbcCommand command;
  msg::WbcCommandPubSubType generated_command;
  EXPECT_THROW(deserialize(generated_command, wbc_command_with_targets_byte_2(), command),
               eprosima::fastcdr::exception::BadParamException);
  PubSubTypeOf<msg::WbcCommand>::type checked_command;
  EXPECT_FALSE(deserialize(checked_command, wbc_command_with_targets_byte_2(), command));
}

// A writer of raw payloads under the hal/state type, in a participant of its own (a foreign or
// broken publisher on the domain).
class RawWriter {
 public:
  RawWriter(const DdsOptions& options, const TopicSpec<msg::HalState>& spec) : participant_(options, "malformed-writer") {
    namespace dds = eprosima::fastdds::dds;
    const PubSubTypeOf<msg::HalState>::type groove_type;
    auto& topic = participant_.topic(std::string(spec.name),
                                     dds::TypeSupport(new topic::RawPubSubType(groove_type.getName(), groove_type.m_typeSize)));
    publisher_ = participant_.dds().create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    writer_ = publisher_->create_datawriter(&topic, writer_qos(spec.qos));
  }
  ~RawWriter() {
    publisher_->delete_contained_entities();
    participant_.dds().delete_publisher(publisher_);
  }
  bool matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count > 0;
  }
  bool write(const Bytes& bytes) {
    topic::RawSample sample{bytes};
    return writer_->write(&sample);
  }

 private:
  Participant participant_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

// Takes until `count` valid samples came or 5 s passed; their ticks.
std::vector<std::uint64_t> take_ticks(Subscriber<msg::HalState>& subscriber, std::size_t count) {
  std::vector<std::uint64_t> ticks;
  msg::HalState sample;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (ticks.size() < count && std::chrono::steady_clock::now() < deadline) {
    subscriber.wait(50ms);
    while (subscriber.take(sample)) ticks.push_back(sample.header().tick());
  }
  return ticks;
}

TEST(Subscriber, MalformedSamplesOnTheWireAreDroppedAndCountedAndTheGoodOnesStillArrive) {
  DdsOptions options = dds_options_from_environment();
  options.domain_id = 24;
  Participant participant(options, "malformed-reader");
  Subscriber<msg::HalState> subscriber(participant, topics::kHalState);
  RawWriter writer(options, topics::kHalState);
  ASSERT_TRUE(detail::poll_until([&] { return writer.matched(); }, 10s));
  ASSERT_TRUE(subscriber.wait_for_publishers(1, 10s));

  const Bytes valid7 = serialize(of_tick<msg::HalState>(7));
  ASSERT_TRUE(writer.write(hal_state_with_contact_switch_byte_2()));  // fastcdr throws on it
  ASSERT_TRUE(writer.write(valid7));
  ASSERT_TRUE(writer.write(unknown_encapsulation(valid7)));  // fastcdr throws
  ASSERT_TRUE(writer.write(truncated(valid7)));
  ASSERT_TRUE(writer.write(serialize(of_tick<msg::HalState>(9))));
  EXPECT_EQ(take_ticks(subscriber, 2), (std::vector<std::uint64_t>{7, 9}));
  EXPECT_EQ(subscriber.malformed_samples(), 3U);
  msg::HalState none;
  EXPECT_FALSE(subscriber.take(none));

  // take_latest keeps the newest valid sample when a malformed one comes after it.
  ASSERT_TRUE(writer.write(serialize(of_tick<msg::HalState>(11))));
  ASSERT_TRUE(writer.write(serialize(of_tick<msg::HalState>(12))));
  ASSERT_TRUE(writer.write(hal_state_with_contact_switch_byte_2()));
  msg::HalState latest;
  std::uint64_t newest = 0;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (subscriber.malformed_samples() < 4 && std::chrono::steady_clock::now() < deadline) {
    subscriber.wait(50ms);
    if (subscriber.take_latest(latest)) newest = latest.header().tick();
  }
  EXPECT_EQ(subscriber.malformed_samples(), 4U);
  EXPECT_EQ(newest, 12U);
  EXPECT_EQ(latest.header().tick(), 12U);

  // A participant that registered fastddsgen's type support under the name first: a Subscriber
  // there would let fastcdr's exceptions out of take(), so it refuses to be made.
  Participant plain(options, "plain-type-support");
  plain.topic(std::string(topics::kHalState.name), eprosima::fastdds::dds::TypeSupport(new msg::HalStatePubSubType()));
  EXPECT_THROW(Subscriber<msg::HalState>(plain, topics::kHalState), std::runtime_error);
}

}  // namespace
}  // namespace groove::runtime
