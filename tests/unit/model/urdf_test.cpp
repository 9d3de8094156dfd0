// Loading URDFs: joint order, base types, fixed-joint merging, frames and spheres, and every
// rejected input with an error naming the element and the problem.

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "groove/model/urdf.hpp"
#include "model_test_support.hpp"

namespace groove::model {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::vector<std::string> joint_names(const Model& model) {
  std::vector<std::string> names;
  for (const Joint& joint : model.joints()) names.push_back(joint.name);
  return names;
}

std::string link(const std::string& name, const std::string& inertia = R"(ixx="1" iyy="1" izz="1")",
                 const std::string& mass = "1") {
  return "<link name=\"" + name + "\"><inertial><mass value=\"" + mass + "\"/><inertia " + inertia +
         R"( ixy="0" ixz="0" iyz="0"/></inertial></link>)";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& extra = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/>" + extra + "</joint>";
}

std::string robot(const std::string& body) { return "<robot name=\"t\">" + body + "</robot>"; }

// The loader's message for `xml`, or "" if it loads.
std::string load_error(const std::string& xml) {
  try {
    parse_urdf(xml, "test.urdf");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfTest, JointsFollowTheFileOrderDepthFirstNotNames) {
  const Model tree = load_urdf(testing::test_urdf("branched_tree.urdf"));
  EXPECT_EQ(joint_names(tree), (std::vector<std::string>{"lift", "shoulder_a", "elbow_a", "shoulder_b",
                                                         "slide_b", "wrist_b", "turret"}));
  const Model quadruped = load_urdf(testing::test_urdf("quadruped_4dof.urdf"));
  std::vector<std::string> expected{"z_lidar_spin"};
  for (const char* leg : {"rr", "fl", "fr", "rl"}) {
    for (const char* j : {"_1_roll", "_2_pitch", "_3_knee", "_4_ankle"}) expected.push_back(leg + std::string(j));
  }
  EXPECT_EQ(joint_names(quadruped), expected);
}

TEST(UrdfTest, HyqJointsAreInTheProjectOrder) {
  const Model hyq = load_urdf(testing::hyq_urdf());
  std::vector<std::string> expected;
  for (const char* leg : {"lf", "rf", "lh", "rh"}) {
    for (const char* j : {"_haa_joint", "_hfe_joint", "_kfe_joint"}) expected.push_back(leg + std::string(j));
  }
  EXPECT_EQ(joint_names(hyq), expected);
  EXPECT_TRUE(hyq.floating_base());
  EXPECT_EQ(hyq.nq(), 19);
  EXPECT_EQ(hyq.nv(), 18);
  for (int k = 0; k < hyq.num_joints(); ++k) {
    EXPECT_EQ(hyq.joints()[k].idx_q, 7 + k);
    EXPECT_EQ(hyq.joints()[k].idx_v, 6 + k);
  }
}

TEST(UrdfTest, BaseTypes) {
  // No world link: a free-flyer root by default, welded by option.
  const Model floating = load_urdf(testing::test_urdf("branched_tree.urdf"));
  EXPECT_TRUE(floating.floating_base());
  EXPECT_EQ(floating.nq(), 7 + 7);
  EXPECT_EQ(floating.nv(), 6 + 7);
  const Model fixed = load_urdf(testing::test_urdf("branched_tree.urdf"), {.fixed_base = true});
  EXPECT_FALSE(fixed.floating_base());
  EXPECT_EQ(fixed.nq(), 7);
  EXPECT_EQ(fixed.joints().front().idx_q, 0);
  // A world root welded by a fixed joint: fixed base, frames placed by the weld.
  const Model arm = load_urdf(testing::test_urdf("arm_world_fixed.urdf"));
  EXPECT_FALSE(arm.floating_base());
  EXPECT_EQ(arm.nv(), 5);
  const Frame& pedestal = arm.frames()[arm.frame_id("pedestal")];
  EXPECT_EQ(pedestal.body, 0);
  EXPECT_TRUE(pedestal.X_BF.p.isApprox(Eigen::Vector3d(0.2, -0.1, 0.5)));
  EXPECT_FALSE(arm.has_frame("world"));
}

TEST(UrdfTest, FixedJointsMergeIntoTheParentAndStayFrames) {
  const Model tree = load_urdf(testing::test_urdf("branched_tree.urdf"));
  EXPECT_EQ(tree.num_bodies(), 1 + 1 + 7);  // universe, base, one per movable joint
  EXPECT_NEAR(tree.total_mass(), 9.15, 1e-12);
  // turret_link (2.0 kg) carries camera (0.1 kg); arm_a2 (0.5 kg) carries tool_a (0.2 kg).
  EXPECT_NEAR(tree.bodies()[tree.body_id("turret_link")].inertia.mass(), 2.1, 1e-12);
  EXPECT_NEAR(tree.bodies()[tree.body_id("arm_a2")].inertia.mass(), 0.7, 1e-12);
  for (const char* name : {"tool_a", "bracket", "camera"}) {
    EXPECT_TRUE(tree.has_frame(name)) << name;
    EXPECT_THROW(tree.body_id(name), std::invalid_argument) << name;
  }
  EXPECT_EQ(tree.frames().size(), 11u);  // every link
  // The massless bracket passes its placement on to shoulder_b's body.
  const Frame& bracket = tree.frames()[tree.frame_id("bracket")];
  EXPECT_EQ(tree.bodies()[bracket.body].name, "carriage");
  EXPECT_EQ(tree.bodies()[tree.body_id("arm_b1")].parent, bracket.body);
}

TEST(UrdfTest, JointLimitsAndTypes) {
  const Model tree = load_urdf(testing::test_urdf("branched_tree.urdf"));
  const Joint& lift = tree.joints()[tree.joint_id("lift")];
  EXPECT_EQ(lift.type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(lift.lower, -0.3);
  EXPECT_DOUBLE_EQ(lift.upper, 0.5);
  EXPECT_DOUBLE_EQ(lift.effort, 200.0);
  const Joint& elbow = tree.joints()[tree.joint_id("elbow_a")];
  EXPECT_EQ(elbow.type, JointType::kContinuous);
  EXPECT_TRUE(std::isinf(elbow.lower) && elbow.lower < 0.0);
  EXPECT_TRUE(std::isinf(elbow.upper) && elbow.upper > 0.0);
  const Body& shoulder = tree.bodies()[tree.joints()[tree.joint_id("shoulder_a")].body];
  EXPECT_NEAR(shoulder.axis.norm(), 1.0, 1e-15);
  EXPECT_TRUE(shoulder.axis.isApprox(Eigen::Vector3d(0.3, -0.4, 0.866).normalized()));
  const Model hyq = load_urdf(testing::hyq_urdf());
  const Joint& kfe = hyq.joints()[hyq.joint_id("lh_kfe_joint")];
  EXPECT_DOUBLE_EQ(kfe.lower, 0.3490658503988659);
  EXPECT_DOUBLE_EQ(kfe.upper, 2.443460952792061);
  EXPECT_DOUBLE_EQ(kfe.effort, 150.0);
  EXPECT_DOUBLE_EQ(kfe.velocity, 12.0);
  EXPECT_DOUBLE_EQ(kfe.damping, 0.1);
}

TEST(UrdfTest, CollisionSpheres) {
  const Model tree = load_urdf(testing::test_urdf("branched_tree.urdf"));
  ASSERT_EQ(tree.collision_spheres().size(), 1u);
  const CollisionSphere& sphere = tree.collision_spheres().front();
  EXPECT_EQ(sphere.link, "hand_b");
  EXPECT_EQ(tree.bodies()[sphere.body].name, "hand_b");
  EXPECT_DOUBLE_EQ(sphere.radius, 0.015);
  EXPECT_TRUE(sphere.p_BS.isApprox(Eigen::Vector3d(0.05, 0.0, 0.0)));
}

TEST(UrdfTest, RejectsAMissingFile) {
  try {
    load_urdf("/nonexistent/robot.urdf");
    FAIL() << "loaded a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("/nonexistent/robot.urdf: file: "), HasSubstr("cannot be read")));
  }
}

TEST(UrdfTest, RejectsMalformedXmlNamingTheElement) {
  EXPECT_THAT(load_error("<robot name=\"t\">\n<link name=\"a\">\n</robot>"),
              AllOf(HasSubstr("test.urdf: <link> at line 2"), HasSubstr("malformed XML")));
  EXPECT_THAT(load_error("<robot name=\"t\"><link name=\"a\" mass=></link></robot>"),
              AllOf(HasSubstr("<link> at line 1"), HasSubstr("malformed attribute")));
  EXPECT_THAT(load_error(""), HasSubstr("malformed XML: empty document"));
  EXPECT_THAT(load_error("<model name=\"t\"/>"), HasSubstr("<model> at line 1: the root element is not <robot>"));
}

TEST(UrdfTest, RejectsMovableJointsWithoutLimits) {
  EXPECT_THAT(load_error(robot(link("a") + link("b") + joint("j", "revolute", "a", "b", ""))),
              HasSubstr("test.urdf: joint 'j': revolute joint has no <limit> element"));
  EXPECT_THAT(load_error(robot(link("a") + link("b") +
                               joint("j", "prismatic", "a", "b", R"(<limit effort="1" velocity="1"/>)"))),
              HasSubstr("joint 'j': <limit> lacks lower, upper"));
  EXPECT_THAT(load_error(robot(link("a") + link("b") +
                               joint("j", "revolute", "a", "b", R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)"))),
              HasSubstr("joint 'j': <limit> lower 1 is above upper -1"));
  // Continuous joints need none.
  EXPECT_EQ(load_error(robot(link("a") + link("b") + joint("j", "continuous", "a", "b", ""))), "");
}

TEST(UrdfTest, RejectsNonPhysicalInertias) {
  EXPECT_THAT(load_error(robot(link("a") + link("b", R"(ixx="-1" iyy="1" izz="1")") + joint("j", "revolute", "a", "b"))),
              HasSubstr("link 'b' <inertial>: inertia is not positive definite"));
  EXPECT_THAT(load_error(robot(link("a") + link("b", R"(ixx="1" iyy="1" izz="1")", "-2") + joint("j", "revolute", "a", "b"))),
              HasSubstr("link 'b' <inertial>: mass -2"));
  EXPECT_THAT(load_error(robot(link("a") + link("b", R"(ixx="1" iyy="1" izz="3")") + joint("j", "revolute", "a", "b"))),
              AllOf(HasSubstr("link 'b'"), HasSubstr("violate I1 + I2 >= I3")));
  // A thin rod whose rounded entries miss the triangle inequality by 1e-6 kg m^2 loads.
  EXPECT_EQ(load_error(robot(link("a") + link("b", R"(ixx="0.000001" iyy="0.012345" izz="0.012347")") +
                             joint("j", "revolute", "a", "b", R"(<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>)"))),
            "");
}

TEST(UrdfTest, RejectsUnsupportedJointTypes) {
  EXPECT_THAT(load_error(robot(link("a") + link("b") + joint("j", "planar", "a", "b"))),
              HasSubstr("test.urdf: joint 'j': unsupported joint type 'planar'"));
  EXPECT_THAT(load_error(robot(link("a") + link("b") + joint("j", "ball", "a", "b"))),
              HasSubstr("joint 'j': unsupported joint type 'ball'"));
}

TEST(UrdfTest, RejectsLoopsAndSecondRoots) {
  EXPECT_THAT(load_error(robot(link("a") + link("b") + link("c") + joint("j1", "revolute", "a", "b") +
                               joint("j2", "revolute", "a", "c") + joint("j3", "revolute", "b", "c"))),
              HasSubstr("link 'c': is the child of two joints, 'j2' and 'j3' (a kinematic loop)"));
  EXPECT_THAT(load_error(robot(link("a") + link("b") + link("c") + joint("j1", "revolute", "a", "b") +
                               joint("j2", "revolute", "c", "c"))),
              HasSubstr("joint 'j2': its parent and child are the same link 'c'"));
  EXPECT_THAT(load_error(robot(link("a") + link("b") + link("c") + joint("j1", "revolute", "a", "b") +
                               joint("j2", "revolute", "c", "b") )),
              HasSubstr("link 'b': is the child of two joints"));
  // A cycle detached from the root.
  EXPECT_THAT(load_error(robot(link("a") + link("b") + link("c") + link("d") + joint("j1", "revolute", "a", "b") +
                               joint("j2", "revolute", "c", "d") + joint("j3", "revolute", "d", "c"))),
              HasSubstr("closes a kinematic loop"));
  EXPECT_THAT(load_error(robot(link("a") + link("b") + link("c") + joint("j1", "revolute", "a", "b"))),
              HasSubstr("link 'c': a second root: links 'a' and 'c' have no parent joint"));
}

TEST(UrdfTest, RejectsOtherStructuralErrors) {
  EXPECT_THAT(load_error(robot(link("a") + joint("j", "revolute", "a", "ghost"))),
              HasSubstr("joint 'j': child link 'ghost' is not defined"));
  EXPECT_THAT(load_error(robot(link("a") + link("a"))), HasSubstr("link 'a': defined twice"));
  EXPECT_THAT(load_error(robot(link("a") + link("b") + link("c") + joint("j", "revolute", "a", "b") +
                               joint("f", "floating", "b", "c"))),
              HasSubstr("joint 'f': a floating joint must have the 'world' root link as its parent"));
  EXPECT_THAT(load_error(robot(link("a") + link("b") +
                               joint("j", "revolute", "a", "b", R"(<axis xyz="0 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>)"))),
              HasSubstr("joint 'j': <axis> (0, 0, 0) is not a direction"));
  // A joint that moves nothing has a singular mass matrix.
  EXPECT_THAT(load_error(robot(link("a") + "<link name=\"b\"/>" + joint("j", "revolute", "a", "b"))),
              HasSubstr("joint 'j': the links it moves have no inertia along its axis"));
  // What urdfdom alone detects is still reported with its message.
  EXPECT_THAT(load_error(robot(link("a") + link("b") +
                               joint("j", "continuous", "a", "b", R"(<origin xyz="a b c"/>)"))),
              AllOf(HasSubstr("test.urdf: urdfdom: "), HasSubstr("joint [j]")));
}

}  // namespace
}  // namespace groove::model
