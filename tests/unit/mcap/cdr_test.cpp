// The CDR decoder against an independent encoder: fastcdr, through the code fastddsgen generates
// for groove's IDL, and hand-written big-endian bytes.
#include "groove/mcap/cdr.hpp"

#include <gtest/gtest.h>

#include <groove/msg/controlPubSubTypes.h>
#include <groove/msg/halPubSubTypes.h>

#include <cmath>
#include <limits>

namespace groove::mcap {
namespace {

using Type = std::shared_ptr<const CdrType>;

Type primitive(CdrKind kind) {
  auto t = std::make_shared<CdrType>();
  t->kind = kind;
  return t;
}
Type array(Type element, std::vector<std::uint32_t> dimensions) {
  auto t = std::make_shared<CdrType>();
  t->kind = CdrKind::kArray;
  t->element = std::move(element);
  t->dimensions = std::move(dimensions);
  return t;
}
Type structure(std::string name, std::vector<CdrField> fields) {
  auto t = std::make_shared<CdrType>();
  t->kind = CdrKind::kStruct;
  t->name = std::move(name);
  t->fields = std::move(fields);
  return t;
}

// groove::msg::HalState as written in idl/hal.idl and idl/common.idl.
Type hal_state_type() {
  const auto f64 = primitive(CdrKind::kFloat64);
  auto source = std::make_shared<CdrType>();
  source->kind = CdrKind::kString;
  source->bound = 32;
  const auto header = structure("Header", {{"stamp_ns", primitive(CdrKind::kUint64)},
                                           {"tick", primitive(CdrKind::kUint64)},
                                           {"source", source},
                                           {"sequence_number", primitive(CdrKind::kUint32)}});
  const auto vector3 = structure("Vector3", {{"x", f64}, {"y", f64}, {"z", f64}});
  const auto quaternion = structure("Quaternion", {{"w", f64}, {"x", f64}, {"y", f64}, {"z", f64}});
  return structure("groove::msg::HalState", {{"header", header},
                                             {"joint_position", array(f64, {12})},
                                             {"joint_velocity", array(f64, {12})},
                                             {"joint_torque", array(f64, {12})},
                                             {"imu_orientation", quaternion},
                                             {"imu_angular_velocity", vector3},
                                             {"imu_specific_force", vector3},
                                             {"has_contact_switches", primitive(CdrKind::kBool)},
                                             {"contact_switch", array(primitive(CdrKind::kBool), {4})}});
}

template <class PubSubType, class Message>
std::vector<std::uint8_t> serialize(Message& message) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&message, &payload));
  return {payload.data, payload.data + payload.length};
}

const Value& at(const Value& root, std::string_view path) {
  const auto found = find_field(root, path);
  EXPECT_TRUE(found.has_value()) << path;
  static const Value missing;
  return found ? **found : missing;
}

TEST(Cdr, DecodesWhatFastCdrEncodesFieldByField) {
  msg::HalState state;
  state.header().stamp_ns(0xFEDCBA9876543210ULL);
  state.header().tick(77);
  state.header().source("groove-bridge");
  state.header().sequence_number(4'000'000'000u);
  for (std::size_t i = 0; i < 12; ++i) {
    state.joint_position()[i] = std::sin(0.3 * static_cast<double>(i)) * 1e-7;
    state.joint_velocity()[i] = -1.0 / (1.0 + static_cast<double>(i));
    state.joint_torque()[i] = std::numeric_limits<double>::max() / (1.0 + static_cast<double>(i));
  }
  state.imu_orientation().w(0.5);
  state.imu_orientation().z(-0.25);
  state.imu_angular_velocity().y(std::numeric_limits<double>::denorm_min());
  state.imu_specific_force().z(-9.81);
  state.has_contact_switches(true);
  state.contact_switch() = {true, false, false, true};

  const auto payload = serialize<msg::HalStatePubSubType>(state);
  const Value value = decode_cdr(*hal_state_type(), payload);

  EXPECT_EQ(at(value, "header.stamp_ns").unsigned_integer, 0xFEDCBA9876543210ULL);
  EXPECT_EQ(at(value, "header.tick").unsigned_integer, 77u);
  EXPECT_EQ(at(value, "header.source").text, "groove-bridge");
  EXPECT_EQ(at(value, "header.sequence_number").unsigned_integer, 4'000'000'000u);
  for (std::size_t i = 0; i < 12; ++i) {
    const std::string index = "[" + std::to_string(i) + "]";
    EXPECT_EQ(at(value, "joint_position" + index).real, state.joint_position()[i]);
    EXPECT_EQ(at(value, "joint_velocity" + index).real, state.joint_velocity()[i]);
    EXPECT_EQ(at(value, "joint_torque" + index).real, state.joint_torque()[i]);
  }
  EXPECT_EQ(at(value, "imu_orientation.w").real, 0.5);
  EXPECT_EQ(at(value, "imu_orientation.z").real, -0.25);
  EXPECT_EQ(at(value, "imu_angular_velocity.y").real, std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(at(value, "imu_specific_force.z").real, -9.81);
  EXPECT_TRUE(at(value, "has_contact_switches").boolean);
  EXPECT_TRUE(at(value, "contact_switch[0]").boolean);
  EXPECT_FALSE(at(value, "contact_switch[1]").boolean);
  EXPECT_TRUE(at(value, "contact_switch[3]").boolean);
  EXPECT_EQ(at(value, "joint_position").items.size(), 12u);
}

TEST(Cdr, TruncatedPayloadsNameTheFieldTheyStopIn) {
  msg::HalState state;
  const auto payload = serialize<msg::HalStatePubSubType>(state);
  const auto type = hal_state_type();
  for (std::size_t length = 0; length < payload.size(); ++length) {
    try {
      decode_cdr(*type, std::span(payload).first(length));
      FAIL() << "length " << length << " decoded";
    } catch (const CdrError& error) {
      if (length >= 4) {
        EXPECT_NE(std::string(error.what()).find("field '"), std::string::npos) << error.what();
      }
    }
  }
}

TEST(Cdr, DecodesBigEndianEnumsSequencesAndNestedArrays) {
  auto mode = std::make_shared<CdrType>();
  mode->kind = CdrKind::kEnum;
  mode->name = "Mode";
  mode->enumerators = {{0, "IDLE"}, {1, "RUNNING"}};
  auto samples = std::make_shared<CdrType>();
  samples->kind = CdrKind::kSequence;
  samples->element = primitive(CdrKind::kInt16);
  samples->bound = 8;
  auto label = std::make_shared<CdrType>();
  label->kind = CdrKind::kString;
  const auto type = structure("T", {{"flag", primitive(CdrKind::kOctet)},
                                    {"mode", mode},
                                    {"unknown_mode", mode},
                                    {"samples", samples},
                                    {"grid", array(primitive(CdrKind::kUint16), {2, 3})},
                                    {"label", label},
                                    {"value", primitive(CdrKind::kFloat64)}});
  const std::vector<std::uint8_t> payload = {
      0x00, 0x00, 0x00, 0x00,                          // CDR_BE, options
      0x07, 0x00, 0x00, 0x00,                          // flag, padding to 4
      0x00, 0x00, 0x00, 0x01,                          // mode RUNNING
      0x00, 0x00, 0x00, 0x09,                          // unknown_mode 9
      0x00, 0x00, 0x00, 0x02, 0xFF, 0xFE, 0x00, 0x03,  // samples [-2, 3]
      0x00, 0x01, 0x00, 0x02, 0x00, 0x03,              // grid row 0
      0x00, 0x04, 0x00, 0x05, 0x00, 0x06,              // grid row 1
      0x00, 0x00, 0x00, 0x03, 'h', 'i', 0x00,          // label "hi"
      0x00,                                            // padding to 8 (body offset 40)
      0x40, 0x09, 0x21, 0xFB, 0x54, 0x44, 0x2D, 0x18,  // value pi
  };
  const Value v = decode_cdr(*type, payload);
  EXPECT_EQ(at(v, "flag").unsigned_integer, 7u);
  EXPECT_EQ(at(v, "mode").text, "RUNNING");
  EXPECT_EQ(at(v, "unknown_mode").text, "");
  EXPECT_EQ(at(v, "unknown_mode").integer, 9);
  ASSERT_EQ(at(v, "samples").items.size(), 2u);
  EXPECT_EQ(at(v, "samples[0]").integer, -2);
  EXPECT_EQ(at(v, "samples[1]").integer, 3);
  EXPECT_EQ(at(v, "grid[1][2]").unsigned_integer, 6u);
  EXPECT_EQ(at(v, "grid[0][1]").unsigned_integer, 2u);
  EXPECT_EQ(at(v, "label").text, "hi");
  EXPECT_EQ(at(v, "value").real, 3.141592653589793);
}

TEST(Cdr, RejectsEncapsulationsThatAreNotPlainCdr) {
  const auto type = structure("T", {{"a", primitive(CdrKind::kUint32)}});
  const std::vector<std::uint8_t> parameter_list = {0x00, 0x03, 0x00, 0x00, 1, 0, 0, 0};
  EXPECT_THROW(decode_cdr(*type, parameter_list), CdrError);
  const std::vector<std::uint8_t> over_long_sequence = {0x00, 0x01, 0x00, 0x00, 0xFF, 0xFF, 0xFF, 0x7F};
  auto sequence = std::make_shared<CdrType>();
  sequence->kind = CdrKind::kSequence;
  sequence->element = primitive(CdrKind::kFloat64);
  EXPECT_THROW(decode_cdr(*structure("S", {{"s", sequence}}), over_long_sequence), CdrError);
}

TEST(Cdr, FieldPathsAreCheckedAgainstTheType) {
  const auto type = hal_state_type();
  EXPECT_EQ(check_field_path(*type, ""), "");
  EXPECT_EQ(check_field_path(*type, "header.stamp_ns"), "");
  EXPECT_EQ(check_field_path(*type, "joint_position[11]"), "");
  EXPECT_EQ(check_field_path(*type, "imu_orientation.w"), "");
  EXPECT_NE(check_field_path(*type, "joint_position[12]").find("12 elements"), std::string::npos);
  EXPECT_NE(check_field_path(*type, "header.stamp").find("fields: stamp_ns, tick, source, sequence_number"),
            std::string::npos);
  EXPECT_NE(check_field_path(*type, "header[0]").find("not a list"), std::string::npos);
  EXPECT_NE(check_field_path(*type, "header..tick").find("not a field path"), std::string::npos);
}

}  // namespace
}  // namespace groove::mcap
