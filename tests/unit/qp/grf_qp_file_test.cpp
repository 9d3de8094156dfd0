// The grf_qp v1 reader: exact values from a copy of two shared instances (data/), and one clear
// message naming file, line and field for every kind of malformed input.

#include "grf_qp_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace groove::qp::bench {
namespace {

using ::testing::HasSubstr;

const std::string kSample = std::string(GROOVE_QP_TEST_DATA) + "/grf_qp_sample.txt";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes `text` with its first occurrence of `from` replaced by `to`; returns the path.
std::string write_variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = read_text(kSample);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    read_grf_qp_file(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(GrfQpFile, ReadsTheExactValues) {
  const std::vector<GrfQpInstance> instances = read_grf_qp_file(kSample);
  ASSERT_EQ(instances.size(), 2u);
  const GrfQpInstance& flat = instances[0];
  EXPECT_EQ(flat.line, 2);
  EXPECT_EQ(flat.id, 0);
  EXPECT_EQ(flat.family, "flat4");
  EXPECT_EQ(flat.num_feet, 4);
  EXPECT_EQ(flat.legs[3], Leg::RH);
  EXPECT_EQ(flat.mass_kg, 75.0);
  EXPECT_EQ(flat.mu, 0.5);
  EXPECT_EQ(flat.f_max_N, 1500.0);
  EXPECT_EQ(flat.feet[1].p_CF_W, Eigen::Vector3d(0.4181, -0.265, -0.6205));
  EXPECT_EQ(flat.A(3, 1), 0.6205);
  EXPECT_EQ(flat.b[0], 45.3981);
  EXPECT_EQ(flat.S[5], 10.0);
  EXPECT_EQ(flat.alpha, 0.009705);
  EXPECT_EQ(flat.num_rows, 20);
  EXPECT_EQ(flat.row_foot[5], 1);
  EXPECT_EQ(flat.row_c[1], Eigen::Vector3d(-1.0, -0.0, -0.5));
  EXPECT_EQ(flat.dlo[0], -1e30);
  EXPECT_EQ(flat.dhi[4], 1500.0);
  EXPECT_EQ(flat.fref[0], 16.12944625163769);
  EXPECT_EQ(flat.fref[11], 301.83277841396864);
  EXPECT_EQ(flat.objref, 1833.9543598608075);
  EXPECT_EQ(flat.yref[2], 0.10777689601418404);

  const GrfQpInstance& groove = instances[1];
  EXPECT_EQ(groove.family, "groove3");
  EXPECT_EQ(groove.num_feet, 3);
  EXPECT_EQ(groove.legs[2], Leg::LH);
  EXPECT_EQ(groove.num_rows, 15);
  EXPECT_EQ(groove.feet[0].n_W, Eigen::Vector3d(0.0, -0.766044443118978, 0.6427876096865394));
}

TEST(GrfQpFile, StructuredProblemComesFromTheFileData) {
  const std::vector<GrfQpInstance> instances = read_grf_qp_file(kSample);
  const GrfQpInstance& groove = instances[1];
  const GrfProblem problem = to_grf_problem(groove);
  EXPECT_EQ(problem.stance, (FootFlags{true, true, true, false}));
  EXPECT_EQ(problem.feet[index(Leg::RF)].p_CF_W, groove.feet[1].p_CF_W);
  EXPECT_EQ(problem.feet[index(Leg::RF)].num_rows, 5);
  EXPECT_EQ(problem.feet[index(Leg::RF)].rows[2].c, groove.row_c[7]);
  EXPECT_EQ(problem.alpha, groove.alpha);
  EXPECT_EQ(problem.wrench_des, groove.b);

  GrfQpInstance broken = groove;
  broken.A(4, 3) += 1e-3;  // no longer [I; [p]x]
  try {
    to_grf_problem(broken);
    FAIL() << "accepted a wrench map that is not [I; [p]x]";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("instance 0 (groove3, line 52)"));
    EXPECT_THAT(e.what(), HasSubstr("foot 1"));
  }
}

TEST(GrfQpFile, MissingFileIsNamed) {
  EXPECT_THAT(error_of("/nonexistent/grf.txt"), HasSubstr("/nonexistent/grf.txt: cannot open file"));
}

TEST(GrfQpFile, MalformedNumberNamesFileLineAndField) {
  const std::string path = write_variant("bad_number.txt", "b 45.3981 ", "b 45.39x1 ");
  EXPECT_THAT(error_of(path), HasSubstr(path + ":21: field 'b': cannot read '45.39x1' as a number"));
}

TEST(GrfQpFile, WrongCountNamesTheField) {
  const std::string path = write_variant("short_fref.txt", "fref 16.12944625163769 ", "fref ");
  EXPECT_THAT(error_of(path), HasSubstr(":48: field 'fref': expected 12 values, got 11"));
}

TEST(GrfQpFile, MissingLineNamesTheExpectedKey) {
  const std::string path = write_variant("no_alpha.txt", "alpha 0.009705\n", "");
  EXPECT_THAT(error_of(path), HasSubstr(":23: field 'alpha': expected a line starting with 'alpha', got 'W'"));
}

TEST(GrfQpFile, UnknownLegIsRejected) {
  const std::string path = write_variant("bad_leg.txt", "legs LF RF LH RH", "legs LF RF XX RH");
  EXPECT_THAT(error_of(path), HasSubstr(":5: field 'legs': unknown leg 'XX'"));
}

TEST(GrfQpFile, TruncatedFileIsReported) {
  std::string text = read_text(kSample);
  text = text.substr(0, text.find("dhi"));
  const std::string path = ::testing::TempDir() + "truncated.txt";
  std::ofstream(path) << text;
  EXPECT_THAT(error_of(path), HasSubstr("field 'dhi': file ends"));
}

}  // namespace
}  // namespace groove::qp::bench
