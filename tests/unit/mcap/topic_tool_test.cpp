// The pieces of groove-topic that need no second process: the message catalog (field layouts
// built from the generated TypeObjects, checked against the generated classes and fastcdr), the
// embedded IDL, the raw type support and the rate statistics.
#include <gtest/gtest.h>

#include <groove/msg/controlPubSubTypes.h>
#include <groove/msg/estimationPubSubTypes.h>
#include <groove/msg/halPubSubTypes.h>

#include "groove/mcap/cdr.hpp"
#include "groove/runtime/participant.hpp"
#include "message_catalog.hpp"
#include "rate_statistics.hpp"
#include "raw_type.hpp"
#include "recorder.hpp"

namespace groove::topic {
namespace {

using namespace std::chrono_literals;

// The catalog needs the TypeObjects, which a participant's constructor registers (for good).
const MessageCatalog& catalog() {
  static const MessageCatalog instance = [] {
    runtime::DdsOptions options = runtime::dds_options_from_environment();
    options.domain_id = 35;
    const runtime::Participant participant(options, "topic-tool-test");
    return MessageCatalog();
  }();
  return instance;
}

template <class PubSubType, class Message>
std::vector<std::uint8_t> serialize(Message& message) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&message, &payload));
  return {payload.data, payload.data + payload.length};
}

mcap::Value decode(const std::string& type_name, const std::vector<std::uint8_t>& payload) {
  const MessageType* type = catalog().find_type(type_name);
  EXPECT_NE(type, nullptr) << type_name;
  return mcap::decode_cdr(*type->layout, payload);
}

const mcap::Value& at(const mcap::Value& root, std::string_view path) {
  const auto found = mcap::find_field(root, path);
  EXPECT_TRUE(found.has_value()) << path;
  static const mcap::Value missing;
  return found ? **found : missing;
}

TEST(MessageCatalog, KnowsEveryGrooveTopicWithItsTypeAndQos) {
  const auto& topics = catalog().topics();
  EXPECT_EQ(topics.size(), 11u);
  const GrooveTopic* state = catalog().find_topic("hal/state");
  ASSERT_NE(state, nullptr);
  EXPECT_EQ(state->type_name, "groove::msg::HalState");
  EXPECT_EQ(state->qos, runtime::QosClass::kControlStream);
  EXPECT_EQ(catalog().find_topic("operator/command")->qos, runtime::QosClass::kLatched);
  EXPECT_EQ(catalog().find_topic("no/such/topic"), nullptr);
  for (const auto& topic : topics) {
    const MessageType* type = catalog().find_type(topic.type_name);
    ASSERT_NE(type, nullptr) << topic.name;
    EXPECT_GT(type->max_serialized_size, 4u);
    EXPECT_EQ(type->layout->kind, mcap::CdrKind::kStruct);
    EXPECT_EQ(type->layout->fields.front().name, "header") << topic.type_name;
  }
  EXPECT_EQ(catalog().find_type("vendor::msg::Blob"), nullptr);
}

TEST(MessageCatalog, LayoutsFromTypeObjectsDecodeWhatTheGeneratedCodeSerializes) {
  msg::WbcGrf grf;
  grf.header().tick(12);
  grf.header().source("groove-wbc");
  grf.stance() = {true, true, false, true};
  for (std::size_t leg = 0; leg < 4; ++leg) {
    grf.desired_force()[leg].x(1.0 + static_cast<double>(leg));
    grf.desired_force()[leg].z(-250.5 * static_cast<double>(leg));
  }
  grf.qp_status(msg::QP_STATUS_ILL_POSED);
  grf.qp_iterations(17);
  grf.desired_wrench()[5] = 1e-12;
  grf.joint_saturated()[11] = true;
  grf.holding_last_forces(true);
  const mcap::Value v = decode("groove::msg::WbcGrf", serialize<msg::WbcGrfPubSubType>(grf));
  EXPECT_EQ(at(v, "header.tick").unsigned_integer, 12u);
  EXPECT_EQ(at(v, "header.source").text, "groove-wbc");
  EXPECT_FALSE(at(v, "stance[2]").boolean);
  EXPECT_TRUE(at(v, "stance[3]").boolean);
  EXPECT_EQ(at(v, "desired_force[3].x").real, 4.0);
  EXPECT_EQ(at(v, "desired_force[3].z").real, -751.5);
  EXPECT_EQ(at(v, "qp_status").text, "QP_STATUS_ILL_POSED");
  EXPECT_EQ(at(v, "qp_status").integer, static_cast<std::int64_t>(msg::QP_STATUS_ILL_POSED));
  EXPECT_EQ(at(v, "qp_iterations").unsigned_integer, 17u);
  EXPECT_EQ(at(v, "desired_wrench[5]").real, 1e-12);
  EXPECT_TRUE(at(v, "joint_saturated[11]").boolean);
  EXPECT_TRUE(at(v, "holding_last_forces").boolean);

  msg::HalStatus status;
  status.mode(msg::HAL_MODE_ESTOP);
  status.last_event("e-stop requested by \"operator\"");
  status.period_max_s(0.0012);
  const mcap::Value s = decode("groove::msg::HalStatus", serialize<msg::HalStatusPubSubType>(status));
  EXPECT_EQ(at(s, "mode").text, "HAL_MODE_ESTOP");
  EXPECT_EQ(at(s, "last_event").text, "e-stop requested by \"operator\"");
  EXPECT_EQ(at(s, "period_max_s").real, 0.0012);

  msg::EstimatorState estimate;
  estimate.status(msg::ESTIMATOR_STATUS_DEGRADED);
  estimate.covariance()[80] = 3.25;
  estimate.contact_probability()[3] = 0.75;
  const mcap::Value e = decode("groove::msg::EstimatorState", serialize<msg::EstimatorStatePubSubType>(estimate));
  EXPECT_EQ(at(e, "status").text, "ESTIMATOR_STATUS_DEGRADED");
  EXPECT_EQ(at(e, "covariance").items.size(), 81u);
  EXPECT_EQ(at(e, "covariance[80]").real, 3.25);
  EXPECT_EQ(at(e, "contact_probability[3]").real, 0.75);
}

TEST(MessageCatalog, EnumeratorValuesMatchTheGeneratedEnums) {
  const auto& fields = catalog().find_type("groove::msg::WbcGrf")->layout->fields;
  const auto qp_status = std::find_if(fields.begin(), fields.end(), [](const auto& f) { return f.name == "qp_status"; });
  ASSERT_NE(qp_status, fields.end());
  const std::vector<std::pair<std::uint32_t, std::string>> expected = {
      {msg::QP_STATUS_OPTIMAL, "QP_STATUS_OPTIMAL"},
      {msg::QP_STATUS_INFEASIBLE, "QP_STATUS_INFEASIBLE"},
      {msg::QP_STATUS_ITERATION_LIMIT, "QP_STATUS_ITERATION_LIMIT"},
      {msg::QP_STATUS_ILL_POSED, "QP_STATUS_ILL_POSED"},
      {msg::QP_STATUS_NOT_SOLVED, "QP_STATUS_NOT_SOLVED"}};
  EXPECT_EQ(qp_status->type->enumerators, expected);
}

TEST(MessageCatalog, EveryTypeDecodesItsDefaultSample) {
  msg::HalState hal_state;
  msg::WbcCommand command;
  EXPECT_NO_THROW(decode("groove::msg::HalState", serialize<msg::HalStatePubSubType>(hal_state)));
  EXPECT_NO_THROW(decode("groove::msg::WbcCommand", serialize<msg::WbcCommandPubSubType>(command)));
  for (const auto& topic : catalog().topics()) {
    // A payload of zeros of the maximum size: every field decodes (strings of length 0).
    std::vector<std::uint8_t> zeros(catalog().find_type(topic.type_name)->max_serialized_size, 0);
    zeros[1] = 1;  // CDR_LE
    EXPECT_NO_THROW(decode(topic.type_name, zeros)) << topic.type_name;
  }
}

TEST(MessageCatalog, SchemasAreSelfContainedIdl) {
  const std::string idl = catalog().find_type("groove::msg::HalState")->idl;
  EXPECT_EQ(idl.find("#"), std::string::npos) << "preprocessor directives left";
  const auto header = idl.find("struct Header {");
  const auto hal_state = idl.find("struct HalState {");
  ASSERT_NE(header, std::string::npos);
  ASSERT_NE(hal_state, std::string::npos);
  EXPECT_LT(header, hal_state);
  EXPECT_EQ(idl.find("struct Header {", header + 1), std::string::npos) << "common.idl inlined twice";
  EXPECT_THROW(self_contained_idl("groove::msg::NoSuchType"), std::runtime_error);
}

TEST(MessageCatalog, QosClassNamesRoundTrip) {
  for (const auto qos : {runtime::QosClass::kControlStream, runtime::QosClass::kStatus, runtime::QosClass::kRequest,
                         runtime::QosClass::kLatched}) {
    EXPECT_EQ(qos_class_from_string(to_string(qos)), qos);
  }
  EXPECT_FALSE(qos_class_from_string("best_guess").has_value());
}

TEST(RawPubSubType, MovesPayloadsByteForByte) {
  RawPubSubType type("groove::msg::HalState", 64);
  EXPECT_STREQ(type.getName(), "groove::msg::HalState");
  RawSample sent{{0x00, 0x01, 0x00, 0x00, 9, 8, 7, 6, 5}};
  eprosima::fastrtps::rtps::SerializedPayload_t payload(64);
  ASSERT_TRUE(type.serialize(&sent, &payload));
  EXPECT_EQ(payload.length, sent.payload.size());
  EXPECT_EQ(payload.encapsulation, CDR_LE);
  EXPECT_EQ(type.getSerializedSizeProvider(&sent)(), sent.payload.size());
  RawSample received;
  ASSERT_TRUE(type.deserialize(&payload, &received));
  EXPECT_EQ(received.payload, sent.payload);

  RawSample too_big{std::vector<std::uint8_t>(65, 0)};
  EXPECT_FALSE(type.serialize(&too_big, &payload));
}

TEST(RateStatistics, MeanRateExtremesAndSpreadOfThePeriods) {
  RateStatistics rate(100);
  EXPECT_FALSE(rate.summary().has_value());
  auto t = std::chrono::steady_clock::time_point{};
  rate.add(t);
  EXPECT_FALSE(rate.summary().has_value());
  for (int i = 0; i < 50; ++i) {
    t += i % 2 == 0 ? 8ms : 12ms;  // mean 10 ms, deviation 2 ms
    rate.add(t);
  }
  const auto s = rate.summary();
  ASSERT_TRUE(s.has_value());
  EXPECT_DOUBLE_EQ(s->rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(s->min_period_s, 0.008);
  EXPECT_DOUBLE_EQ(s->max_period_s, 0.012);
  EXPECT_NEAR(s->stddev_period_s, 0.002, 1e-12);
  EXPECT_EQ(s->periods, 50u);
  EXPECT_EQ(rate.samples(), 51u);
}

TEST(RateStatistics, TheWindowKeepsOnlyTheLatestPeriods) {
  RateStatistics rate(10);
  auto t = std::chrono::steady_clock::time_point{};
  rate.add(t);
  for (int i = 0; i < 10; ++i) rate.add(t += 100ms);  // 10 Hz, then pushed out
  for (int i = 0; i < 10; ++i) rate.add(t += 1ms);    // 1 kHz fills the window
  const auto s = rate.summary();
  EXPECT_EQ(s->periods, 10u);
  EXPECT_DOUBLE_EQ(s->rate_hz, 1000.0);
  EXPECT_DOUBLE_EQ(s->max_period_s, 0.001);
  EXPECT_THROW(RateStatistics(0), std::invalid_argument);
}

TEST(Recorder, SplitFilesAreNumberedBeforeTheExtension) {
  EXPECT_EQ(split_file_name("run.mcap", 0), "run_0.mcap");
  EXPECT_EQ(split_file_name("/data/run.mcap", 12), "/data/run_12.mcap");
  EXPECT_EQ(split_file_name("run", 3), "run_3");
}

}  // namespace
}  // namespace groove::topic
