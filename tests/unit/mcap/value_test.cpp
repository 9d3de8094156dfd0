// YAML and JSON forms of decoded messages: the YAML is read back with yaml-cpp (an independent
// parser) and must give every value exactly; the forms are also pinned for small examples.
#include "groove/mcap/value.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>

namespace groove::mcap {
namespace {

Value real(double v) {
  Value out;
  out.kind = Value::Kind::kFloat;
  out.real = v;
  return out;
}
Value text(std::string s) {
  Value out;
  out.kind = Value::Kind::kString;
  out.text = std::move(s);
  return out;
}
Value uint(std::uint64_t v) {
  Value out;
  out.kind = Value::Kind::kUint;
  out.unsigned_integer = v;
  return out;
}
Value list(std::vector<Value> items) {
  Value out;
  out.kind = Value::Kind::kList;
  out.items = std::move(items);
  return out;
}
Value record(std::vector<std::pair<std::string, Value>> fields) {
  Value out;
  out.kind = Value::Kind::kStruct;
  out.fields = std::move(fields);
  return out;
}
Value enumerator(std::int64_t v, std::string name) {
  Value out;
  out.kind = Value::Kind::kEnum;
  out.integer = v;
  out.text = std::move(name);
  return out;
}

Value example() {
  const auto vec = [](double x, double y, double z) { return record({{"x", real(x)}, {"y", real(y)}, {"z", real(z)}}); };
  return record({
      {"header", record({{"stamp_ns", uint(18446744073709551615ULL)}, {"source", text("groove-wbc")}})},
      {"status", enumerator(1, "ESTIMATOR_STATUS_OK")},
      {"covariance", list({real(0.1), real(1.0), real(-2.5e-300)})},
      {"desired_force", list({vec(1, 2, 3), vec(0.1, 0.2, 0.30000000000000004)})},
      {"grid", list({list({uint(1), uint(2)}), list({uint(3)})})},
      {"empty", list({})},
      {"tricky", list({text(""), text("true"), text("1.5"), text("a: b"), text("- x"), text("line\nbreak")})},
  });
}

TEST(Value, YamlReadsBackExactlyWithAnIndependentParser) {
  const YAML::Node yaml = YAML::Load(to_yaml(example()));
  EXPECT_EQ(yaml["header"]["stamp_ns"].as<std::uint64_t>(), 18446744073709551615ULL);
  EXPECT_EQ(yaml["header"]["source"].as<std::string>(), "groove-wbc");
  EXPECT_EQ(yaml["status"].as<std::string>(), "ESTIMATOR_STATUS_OK");
  EXPECT_EQ(yaml["covariance"][0].as<double>(), 0.1);
  EXPECT_EQ(yaml["covariance"][2].as<double>(), -2.5e-300);
  EXPECT_EQ(yaml["desired_force"][1]["z"].as<double>(), 0.30000000000000004);
  EXPECT_EQ(yaml["desired_force"][0]["x"].as<double>(), 1.0);
  EXPECT_EQ(yaml["grid"][0][1].as<int>(), 2);
  EXPECT_EQ(yaml["grid"][1][0].as<int>(), 3);
  EXPECT_TRUE(yaml["empty"].IsSequence());
  EXPECT_EQ(yaml["empty"].size(), 0u);
  const std::vector<std::string> tricky = {"", "true", "1.5", "a: b", "- x", "line\nbreak"};
  for (std::size_t i = 0; i < tricky.size(); ++i) EXPECT_EQ(yaml["tricky"][i].as<std::string>(), tricky[i]);
}

TEST(Value, YamlHasTheLayoutOfRos2TopicEcho) {
  const Value v = record({{"a", uint(1)},
                          {"v", list({real(1.5), real(2.0)})},
                          {"p", list({record({{"x", real(1)}, {"y", real(2)}})})},
                          {"n", record({{"b", text("s")}})}});
  EXPECT_EQ(to_yaml(v), "a: 1\nv:\n- 1.5\n- 2.0\np:\n- x: 1.0\n  y: 2.0\nn:\n  b: s\n");
  EXPECT_EQ(to_yaml(real(3)), "3.0\n");
}

TEST(Value, NonFiniteFloats) {
  const Value v = list({real(std::numeric_limits<double>::infinity()), real(-std::numeric_limits<double>::infinity()),
                        real(std::nan(""))});
  EXPECT_EQ(to_yaml(v), "- .inf\n- -.inf\n- .nan\n");
  EXPECT_EQ(to_json(v), "[null,null,null]");
  const YAML::Node yaml = YAML::Load(to_yaml(v));
  EXPECT_TRUE(std::isinf(yaml[0].as<double>()));
  EXPECT_TRUE(std::isnan(yaml[2].as<double>()));
}

TEST(Value, JsonIsCompactAndEscaped) {
  const Value v = record({{"s", text("q\"\\\n\x01")}, {"e", enumerator(3, "")}, {"l", list({real(0.5), uint(7)})},
                          {"b", record({})}});
  EXPECT_EQ(to_json(v), R"({"s":"q\"\\\n\u0001","e":3,"l":[0.5,7],"b":{}})");
}

TEST(Value, FindFieldFollowsNamesAndIndexes) {
  const Value v = example();
  ASSERT_TRUE(find_field(v, "desired_force[1].y").has_value());
  EXPECT_EQ((*find_field(v, "desired_force[1].y"))->real, 0.2);
  EXPECT_EQ((*find_field(v, "grid[1][0]"))->unsigned_integer, 3u);
  EXPECT_EQ(*find_field(v, ""), &v);
  EXPECT_FALSE(find_field(v, "desired_force[2]").has_value());
  EXPECT_FALSE(find_field(v, "header.nothing").has_value());
  EXPECT_FALSE(find_field(v, "header[0]").has_value());
  EXPECT_FALSE(find_field(v, "header.").has_value());
}

}  // namespace
}  // namespace groove::mcap
