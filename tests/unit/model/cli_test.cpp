// groove-model, the executable: its JSON against MuJoCo on robot descriptions, including ones
// authored only for the tests and the public HyQ files copied into tests/data/hyq_reference; its errors on bad input.

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "json_reader.hpp"
#include "model_test_support.hpp"

namespace groove::model {
namespace {

using testing::Json;
using testing::JsonReader;
using testing::MujocoRobot;

constexpr double kTolerance = 1e-9;

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string shell_quote(const std::string& arg) {
  std::string quoted = "'";
  for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

RunResult run_groove_model(const std::vector<std::string>& args) {
  const std::filesystem::path err_path =
      std::filesystem::temp_directory_path() / ("groove_model_cli_test_" + std::to_string(getpid()) + ".err");
  std::string command = shell_quote(GROOVE_MODEL_EXE);
  for (const std::string& arg : args) command.append(" ").append(shell_quote(arg));
  command.append(" 2>").append(shell_quote(err_path.string()));
  RunResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("popen failed");
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.out.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = testing::read_file(err_path.string());
  std::filesystem::remove(err_path);
  return result;
}

// What the URDF text itself says, read here without groove: links, and the movable joints in
// depth-first order with children in file order.
struct UrdfOutline {
  std::vector<std::string> links;  // except a `world` root
  std::vector<std::string> movable_joints;
};

UrdfOutline outline(const std::string& path) {
  tinyxml2::XMLDocument doc;
  doc.Parse(testing::read_file(path).c_str());
  const tinyxml2::XMLElement* robot = doc.RootElement();
  std::unordered_map<std::string, std::vector<const tinyxml2::XMLElement*>> children;
  std::set<std::string> has_parent;
  for (const auto* j = robot->FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
    children[j->FirstChildElement("parent")->Attribute("link")].push_back(j);
    has_parent.insert(j->FirstChildElement("child")->Attribute("link"));
  }
  UrdfOutline result;
  std::string root;
  for (const auto* l = robot->FirstChildElement("link"); l != nullptr; l = l->NextSiblingElement("link")) {
    const std::string name = l->Attribute("name");
    if (has_parent.count(name) == 0) root = name;
    result.links.push_back(name);
  }
  if (root == "world") result.links.erase(std::find(result.links.begin(), result.links.end(), "world"));
  auto visit = [&](auto&& self, const std::string& link) -> void {
    for (const tinyxml2::XMLElement* j : children[link]) {
      const std::string type = j->Attribute("type");
      if (type == "revolute" || type == "continuous" || type == "prismatic") {
        result.movable_joints.push_back(j->Attribute("name"));
      }
      self(self, j->FirstChildElement("child")->Attribute("link"));
    }
  };
  visit(visit, root);
  return result;
}

double scale_of(const std::vector<double>& values) {
  double scale = 1.0;
  for (const double x : values) scale = std::max(scale, std::abs(x));
  return scale;
}

struct Robot {
  std::string label;
  std::string path;
};

class CliTest : public ::testing::TestWithParam<Robot> {};

TEST_P(CliTest, JsonAgreesWithMujoco) {
  const std::string path = GetParam().path;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not available";
  const UrdfOutline urdf = outline(path);
  MujocoRobot mujoco(path);
  mj_resetData(mujoco.m, mujoco.d);  // a free base starts at the identity pose

  // Set every other joint; the rest stay 0.
  std::vector<std::string> args{"show", path, "--json"};
  for (std::size_t k = 0; k < urdf.movable_joints.size(); k += 2) {
    const double value = 0.1 + 0.6 * std::cos(1.3 * static_cast<double>(k));
    char text[64];
    std::snprintf(text, sizeof(text), "%.17g", value);
    args.push_back("--set");
    args.push_back(urdf.movable_joints[k] + "=" + text);
    mujoco.d->qpos[mujoco.m->jnt_qposadr[mujoco.joint(urdf.movable_joints[k])]] = value;
  }
  mj_forward(mujoco.m, mujoco.d);

  const RunResult run = run_groove_model(args);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  const Json json = JsonReader::parse(run.out);
  ASSERT_EQ(json.type, Json::Type::kObject);
  std::vector<std::string> keys;
  for (const auto& [key, value] : json.object) keys.push_back(key);
  EXPECT_THAT(keys, ::testing::UnorderedElementsAre("total_mass", "com", "joints", "gravity_torque",
                                                    "joint_mass_matrix", "frames"));

  EXPECT_NEAR(json["total_mass"].number, mj_getTotalmass(mujoco.m), 1e-12 * mj_getTotalmass(mujoco.m));

  const Eigen::Vector3d com = mujoco.com();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(json["com"][k].number, com[k], kTolerance) << "com " << k;

  std::vector<std::string> joints;
  for (const Json& name : json["joints"].array) joints.push_back(name.string);
  EXPECT_EQ(joints, urdf.movable_joints);

  Eigen::VectorXd bias(mujoco.m->nv);
  mj_rne(mujoco.m, mujoco.d, 0, bias.data());  // qvel = 0: gravity only
  std::vector<double> expected_gravity;
  for (const std::string& name : joints) expected_gravity.push_back(bias[mujoco.m->jnt_dofadr[mujoco.joint(name)]]);
  const double g_scale = scale_of(expected_gravity);
  ASSERT_EQ(json["gravity_torque"].object.size(), joints.size());
  for (std::size_t k = 0; k < joints.size(); ++k) {
    EXPECT_NEAR(json["gravity_torque"][joints[k]].number, expected_gravity[k], kTolerance * g_scale) << joints[k];
  }

  const Eigen::MatrixXd M = mujoco.mass_matrix();
  const Json& rows = json["joint_mass_matrix"];
  ASSERT_EQ(rows.array.size(), joints.size());
  const double M_scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  for (std::size_t r = 0; r < joints.size(); ++r) {
    ASSERT_EQ(rows[r].array.size(), joints.size());
    const int dof_r = mujoco.m->jnt_dofadr[mujoco.joint(joints[r])];
    for (std::size_t c = 0; c < joints.size(); ++c) {
      const int dof_c = mujoco.m->jnt_dofadr[mujoco.joint(joints[c])];
      EXPECT_NEAR(rows[r][c].number, M(dof_r, dof_c), kTolerance * M_scale) << joints[r] << ", " << joints[c];
    }
  }

  const Json& frames = json["frames"];
  EXPECT_EQ(frames.object.size(), urdf.links.size());
  for (const std::string& link : urdf.links) {
    const Eigen::Vector3d p = mujoco.body_position(link);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(frames[link][k].number, p[k], kTolerance) << link;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Robots, CliTest,
    ::testing::Values(Robot{"hyq", testing::hyq_urdf()},
                      Robot{"quadruped_4dof", testing::test_urdf("quadruped_4dof.urdf")},
                      Robot{"branched_tree", testing::test_urdf("branched_tree.urdf")},
                      Robot{"arm_world_fixed", testing::test_urdf("arm_world_fixed.urdf")},
                      Robot{"locosim_hyq", std::string(GROOVE_TEST_DATA_DIR) + "/hyq_reference/hyq.urdf"},
                      Robot{"example_robot_data_hyq",
                            std::string(GROOVE_TEST_DATA_DIR) + "/hyq_reference/hyq_no_sensors.example-robot-data.urdf"}),
    [](const ::testing::TestParamInfo<Robot>& info) { return info.param.label; });

TEST(CliErrorTest, MalformedUrdfExitsWithOneLineNamingTheElement) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("groove_model_cli_bad_" + std::to_string(getpid()) + ".urdf");
  std::ofstream(path) << "<robot name=\"bad\">\n  <link name=\"a\"/>\n  <joint name=\"j\" type=\"revolute\">\n</robot>\n";
  const RunResult run = run_groove_model({"show", path.string(), "--json"});
  std::filesystem::remove(path);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, "groove-model: error: " + path.string() + ": <joint> at line 3: malformed XML: not closed by its end tag\n");
}

TEST(CliErrorTest, InvalidModelExitsWithOneLineNamingTheElement) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("groove_model_cli_planar_" + std::to_string(getpid()) + ".urdf");
  std::ofstream(path) << "<robot name=\"bad\"><link name=\"a\"/><link name=\"b\"/>"
                         "<joint name=\"slider\" type=\"planar\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>";
  const RunResult run = run_groove_model({"show", path.string()});
  std::filesystem::remove(path);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_THAT(run.err, ::testing::StartsWith("groove-model: error: " + path.string() +
                                             ": joint 'slider': unsupported joint type 'planar'"));
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1);
}

TEST(CliErrorTest, MissingFileAndUnknownJoint) {
  const RunResult missing = run_groove_model({"show", "/nonexistent/robot.urdf"});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_THAT(missing.err, ::testing::StartsWith("groove-model: error: /nonexistent/robot.urdf: file: cannot be read"));
  const RunResult unknown = run_groove_model({"show", testing::hyq_urdf(), "--set", "knee=1"});
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_THAT(unknown.err, ::testing::HasSubstr("joint 'knee': not a movable joint of the model"));
  const RunResult usage = run_groove_model({"list"});
  EXPECT_EQ(usage.exit_code, 2);
}

TEST(CliTreeTest, PrintsBodiesJointsLimitsMassAndCom) {
  const RunResult run = run_groove_model({"show", testing::hyq_urdf(), "--set", "lf_kfe_joint=-1.5"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, ::testing::HasSubstr("total mass 84.7560 kg"));
  EXPECT_THAT(run.out, ::testing::HasSubstr("CoM in the base frame: ("));
  EXPECT_THAT(run.out, ::testing::HasSubstr("body lf_lowerleg  0.8810 kg  (fixed links: lf_foot)"));
  EXPECT_THAT(run.out, ::testing::HasSubstr("joint lf_kfe_joint  revolute"));
  EXPECT_THAT(run.out, ::testing::HasSubstr("limits [-2.4435, -0.3491] rad"));
  EXPECT_THAT(run.out, ::testing::HasSubstr("q = -1.5000 rad"));
}

}  // namespace
}  // namespace groove::model
