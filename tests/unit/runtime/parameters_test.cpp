#include "groove/runtime/parameters.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace groove::runtime {
namespace {

using ::testing::HasSubstr;

Parameters sample() {
  return Parameters::parse(
      "controller:\n  kp: 400\n  mode: torque\n  enabled: true\n  offset: [0.1, -0.2, 0.3]\n"
      "rate_hz: 1000\n",
      "sample.yaml");
}

// Runs `read` and returns the ParameterError message it must throw.
template <class Read>
std::string error_of(Read read) {
  try {
    read();
  } catch (const ParameterError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no ParameterError thrown";
  return {};
}

TEST(Parameters, ReadsTypedValues) {
  const auto p = sample();
  EXPECT_DOUBLE_EQ(p.get_double("controller.kp", {0, 1e4}), 400.0);
  EXPECT_EQ(p.get_int("rate_hz", 1, 10000), 1000);
  EXPECT_TRUE(p.get_bool("controller.enabled"));
  EXPECT_EQ(p.get_choice("controller.mode", {"torque", "impedance"}), "torque");
  EXPECT_TRUE(p.get_vector3("controller.offset").isApprox(Eigen::Vector3d(0.1, -0.2, 0.3)));
  EXPECT_DOUBLE_EQ(p.get_double("controller.kd", 6.0, {0, 100}), 6.0);
  EXPECT_NO_THROW(p.require_all_used());
  EXPECT_THAT(p.describe(), HasSubstr("controller.kd = 6"));
  EXPECT_THAT(p.describe(), HasSubstr("controller.kp = 400"));
}

TEST(Parameters, ErrorsNameFileKeyAndValue) {
  const auto p = Parameters::parse("a:\n  b: abc\n  c: -5\n  d: maybe\n  e: [1, 2]\n", "bad.yaml");
  EXPECT_EQ(error_of([&] { p.get_double("a.b"); }), "bad.yaml: key 'a.b': value 'abc' is not a finite number");
  EXPECT_EQ(error_of([&] { p.get_double("a.c", {0.0, 10.0}); }), "bad.yaml: key 'a.c': value -5 is outside [0, 10]");
  EXPECT_EQ(error_of([&] { p.get_bool("a.d"); }), "bad.yaml: key 'a.d': value 'maybe' is not a boolean (true or false)");
  EXPECT_EQ(error_of([&] { p.get_vector3("a.e"); }), "bad.yaml: key 'a.e': value '[1, 2]' is not a list of 3 numbers");
  EXPECT_EQ(error_of([&] { p.get_double("a.missing"); }), "bad.yaml: key 'a.missing': missing (required)");
  EXPECT_EQ(error_of([&] { p.get_int("a.c", 0, 10); }), "bad.yaml: key 'a.c': value -5 is outside [0, 10]");
}

TEST(Parameters, RejectsNonFiniteNumbers) {
  const auto p = Parameters::parse("x: .nan\ny: .inf\nz: 1e999\n", "f.yaml");
  EXPECT_THAT(error_of([&] { p.get_double("x"); }), HasSubstr("'.nan' is not a finite number"));
  EXPECT_THAT(error_of([&] { p.get_double("y"); }), HasSubstr("'.inf' is not a finite number"));
  EXPECT_THAT(error_of([&] { p.get_double("z"); }), HasSubstr("'1e999' is not a finite number"));
}

TEST(Parameters, UnknownKeysAreErrors) {
  const auto p = Parameters::parse("a:\n  used: 1\n  typo: 2\n", "t.yaml");
  p.get_double("a.used");
  EXPECT_EQ(error_of([&] { p.require_all_used(); }), "t.yaml: key 'a.typo': unknown parameter (not read by this process)");
}

TEST(Parameters, SyntaxErrorNamesLine) {
  EXPECT_THAT(error_of([] { Parameters::parse("a: [1, 2\nb: 3\n", "s.yaml"); }), ::testing::MatchesRegex("s.yaml:[0-9]+:[0-9]+: YAML syntax error: .*"));
  EXPECT_THAT(error_of([] { Parameters::load("/nonexistent/file.yaml"); }),
              HasSubstr("/nonexistent/file.yaml: cannot open parameter file"));
  EXPECT_THAT(error_of([] { Parameters::parse("- 1\n- 2\n", "list.yaml"); }), HasSubstr("top level must be a map"));
}

TEST(Parameters, OverridesReplaceExistingKeysOnly) {
  auto p = sample();
  p.apply_override("controller.kp=250.5");
  p.apply_override("controller.offset=[1, 2, 3]");
  EXPECT_DOUBLE_EQ(p.get_double("controller.kp"), 250.5);
  EXPECT_TRUE(p.get_vector3("controller.offset").isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_THAT(error_of([&] { p.apply_override("controller.kq=1"); }), HasSubstr("unknown key 'controller.kq'"));
  EXPECT_THAT(error_of([&] { p.apply_override("novalue"); }), HasSubstr("expected key=value"));
}

}  // namespace
}  // namespace groove::runtime
