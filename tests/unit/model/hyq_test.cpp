// hal/hyq/hyq.urdf against the figures of ../shared/reference/hyq/FACTS.md, the HyQ joint map,
// and the closed-form leg inverse kinematics.

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "groove/model/centroidal.hpp"
#include "groove/model/configuration.hpp"
#include "groove/model/data.hpp"
#include "groove/model/feet.hpp"
#include "groove/model/joint_map.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/leg_ik.hpp"
#include "groove/model/urdf.hpp"
#include "groove/types/robot.hpp"
#include "model_test_support.hpp"

namespace groove::model {
namespace {

// FACTS.md quotes 4 decimals for positions and 3 for inertias.
constexpr double kPositionTolerance = 5e-5;
constexpr double kInertiaTolerance = 5e-4;

class HyqTest : public ::testing::Test {
 protected:
  HyqTest()
      : model_(load_urdf(testing::hyq_urdf())),
        data_(model_),
        map_(model_, load_joint_map(testing::hyq_joint_map())),
        ik_(model_, map_) {}

  // Base at the identity (base frame = world frame), joints in the project order.
  Eigen::VectorXd pose(const JointVector& joints) const {
    Eigen::VectorXd q = neutral(model_);
    map_.set_positions(joints, q);
    return q;
  }

  // FACTS.md §5.1: HAA -0.2; HFE +0.75 front, -0.75 hind; KFE -1.5 front, +1.5 hind.
  static JointVector standing() {
    JointVector joints;
    for (Leg leg : kLegs) {
      const double s = is_front(leg) ? 1.0 : -1.0;
      joints.segment<3>(3 * index(leg)) << -0.2, 0.75 * s, -1.5 * s;
    }
    return joints;
  }

  Eigen::Vector3d foot(Leg leg) const { return foot_positions(model_, data_, map_)[index(leg)]; }

  Model model_;
  Data data_;
  JointMap map_;
  LegIk ik_;
};

TEST_F(HyqTest, MassesMatchFacts) {
  EXPECT_NEAR(model_.total_mass(), 84.756, 1e-9);
  EXPECT_NEAR(model_.bodies()[model_.base_body()].inertia.mass(), 58.96, 1e-12);
  double leg = 0.0;
  for (const char* link : {"lf_hipassembly", "lf_upperleg", "lf_lowerleg"}) {
    leg += model_.bodies()[model_.body_id(link)].inertia.mass();
  }
  EXPECT_NEAR(leg, 6.449, 1e-12);
}

TEST_F(HyqTest, JointMapIsTheIdentityForTheFileOrder) {
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(map_.model_joint(i), i);
    EXPECT_EQ(map_.idx_v(i), 6 + i);
  }
  EXPECT_EQ(model_.frames()[map_.foot_frame(Leg::RH)].name, "rh_foot");
}

TEST_F(HyqTest, ZeroPoseMatchesFacts) {
  const Eigen::VectorXd q = pose(JointVector::Zero());
  const Eigen::Vector3d com = center_of_mass(model_, data_, q);
  EXPECT_NEAR(com.x(), 0.0070, kPositionTolerance);
  EXPECT_NEAR(com.y(), 0.0000, kPositionTolerance);
  EXPECT_NEAR(com.z(), -0.0552, kPositionTolerance);
  forward_kinematics(model_, data_, q);
  for (Leg leg : kLegs) {
    const Eigen::Vector3d expected((is_front(leg) ? 1 : -1) * 0.3735, (is_left(leg) ? 1 : -1) * 0.207, -0.771);
    EXPECT_LT((foot(leg) - expected).cwiseAbs().maxCoeff(), 1e-12) << kLegNames[index(leg)];
  }
  const CompositeInertia composite = composite_inertia(model_, data_, q);
  const Eigen::Matrix3d& I = composite.I_Com_W;
  EXPECT_NEAR(composite.mass, 84.756, 1e-9);
  EXPECT_NEAR(I(0, 0), 4.272, kInertiaTolerance);
  EXPECT_NEAR(I(1, 1), 12.963, kInertiaTolerance);
  EXPECT_NEAR(I(2, 2), 13.188, kInertiaTolerance);
  EXPECT_NEAR(I(0, 1), 0.028, kInertiaTolerance);
  EXPECT_NEAR(I(0, 2), -0.238, kInertiaTolerance);
  EXPECT_NEAR(I(1, 2), -0.004, kInertiaTolerance);
}

TEST_F(HyqTest, StandingPoseMatchesFacts) {
  const Eigen::VectorXd q = pose(standing());
  const Eigen::Vector3d com = center_of_mass(model_, data_, q);
  EXPECT_NEAR(com.x(), 0.0070, kPositionTolerance);
  EXPECT_NEAR(com.y(), 0.0000, kPositionTolerance);
  EXPECT_NEAR(com.z(), -0.0461, kPositionTolerance);
  forward_kinematics(model_, data_, q);
  for (Leg leg : kLegs) {
    const double sx = is_front(leg) ? 1.0 : -1.0;
    const double sy = is_left(leg) ? 1.0 : -1.0;
    const Eigen::Vector3d p = foot(leg);
    EXPECT_NEAR(p.x(), sx * 0.3674, kPositionTolerance) << kLegNames[index(leg)];
    EXPECT_NEAR(p.y(), sy * 0.3233, kPositionTolerance) << kLegNames[index(leg)];
    EXPECT_NEAR(p.z(), -0.5739, kPositionTolerance) << kLegNames[index(leg)];
    // FACTS.md §2.4: knees at x = ±0.1349, z = -0.329, pointing toward the middle of the body.
    const Eigen::Vector3d knee = frame_pose(model_, data_, model_.frame_id(
        std::string(is_front(leg) ? (is_left(leg) ? "lf" : "rf") : (is_left(leg) ? "lh" : "rh")) + "_lowerleg")).p;
    EXPECT_NEAR(knee.x(), sx * 0.1349, kPositionTolerance);
    EXPECT_NEAR(knee.z(), -0.329, 5e-4);
  }
  const CompositeInertia composite = composite_inertia(model_, data_, q);
  const Eigen::Matrix3d& I = composite.I_Com_W;
  EXPECT_NEAR(I(0, 0), 4.071, kInertiaTolerance);
  EXPECT_NEAR(I(1, 1), 11.328, kInertiaTolerance);
  EXPECT_NEAR(I(2, 2), 12.541, kInertiaTolerance);
  EXPECT_NEAR(I(0, 1), 0.028, kInertiaTolerance);
  EXPECT_NEAR(I(0, 2), -0.232, kInertiaTolerance);
  EXPECT_NEAR(I(1, 2), -0.004, kInertiaTolerance);
}

TEST_F(HyqTest, AxisSignsMatchFacts) {
  // FACTS.md §2.4: standing LF, HAA from -0.1 to -0.2 moves the foot from y = 0.266 to y = 0.323.
  JointVector joints = standing();
  joints[joint_index(Leg::LF, LegJoint::HAA)] = -0.1;
  forward_kinematics(model_, data_, pose(joints));
  EXPECT_NEAR(foot(Leg::LF).y(), 0.266, 1e-3);  // 0.2655 here
  joints[joint_index(Leg::LF, LegJoint::HAA)] = -0.2;
  forward_kinematics(model_, data_, pose(joints));
  EXPECT_NEAR(foot(Leg::LF).y(), 0.323, 5e-4);
  // Positive HFE moves the foot backward.
  joints.setZero();
  joints[joint_index(Leg::RH, LegJoint::HFE)] = 0.1;
  forward_kinematics(model_, data_, pose(joints));
  EXPECT_LT(foot(Leg::RH).x(), -0.3735);
}

TEST_F(HyqTest, StaticFootForcesGiveTheFactsTorques) {
  // FACTS.md §5.3: m g / 4 up on each standing foot, tau = -J^T f, leg weights ignored.
  const Eigen::VectorXd q = pose(standing());
  forward_kinematics(model_, data_, q);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(model_.nv());
  FootForces f_W;
  f_W.fill(Eigen::Vector3d(0.0, 0.0, 84.756 * 9.81 / 4.0));
  add_foot_forces(model_, data_, map_, f_W, tau);
  const JointVector joints = -map_.velocities(tau);
  for (Leg leg : kLegs) {
    const double s = is_front(leg) ? 1.0 : -1.0;
    const LegVector expected(24.2, -1.3 * s, 47.4 * s);
    EXPECT_LT((joints.segment<3>(3 * index(leg)) - expected).cwiseAbs().maxCoeff(), 0.1)
        << kLegNames[index(leg)] << ": " << joints.segment<3>(3 * index(leg)).transpose();
  }
}

TEST_F(HyqTest, FootJacobiansStackTheLegs) {
  std::mt19937 rng(5);
  const testing::State x = testing::random_state(model_, rng);
  forward_kinematics(model_, data_, x.q, x.v);
  Eigen::Matrix<double, 12, Eigen::Dynamic> J(12, model_.nv());
  for (Leg leg : kLegs) foot_jacobian(model_, data_, map_, leg, J.middleRows<3>(3 * index(leg)));
  for (Leg leg : kLegs) {
    const Vector6d twist = frame_velocity(model_, data_, map_.foot_frame(leg), ReferenceFrame::kLocalWorldAligned).vector();
    EXPECT_LT((J.middleRows<3>(3 * index(leg)) * x.v - twist.head<3>()).norm(), 1e-12);
    // A foot moves only with the base and its own leg's joints.
    for (int i = 0; i < kNumJoints; ++i) {
      if (i / kJointsPerLeg != index(leg)) {
        EXPECT_TRUE(J.middleRows<3>(3 * index(leg)).col(map_.idx_v(i)).isZero());
      }
    }
  }
}

TEST_F(HyqTest, PaperMassVariantKeepsTheKinematics) {
  const Model paper = load_urdf(testing::source_path("hal/hyq/hyq_paper_75kg.urdf"));
  EXPECT_NEAR(paper.total_mass(), 75.0, 1e-6);
  EXPECT_NEAR(paper.bodies()[paper.base_body()].inertia.mass(), 47.0, 1e-9);
  const JointMap paper_map(paper, load_joint_map(testing::hyq_joint_map()));
  Data paper_data(paper);
  const Eigen::VectorXd q = pose(standing());
  forward_kinematics(model_, data_, q);
  forward_kinematics(paper, paper_data, q);
  for (Leg leg : kLegs) {
    EXPECT_LT((foot_positions(paper, paper_data, paper_map)[index(leg)] - foot(leg)).norm(), 1e-15);
  }
  // Scaled links keep their centres of mass.
  for (const char* link : {"trunk", "rh_upperleg"}) {
    const int b = model_.frames()[model_.frame_id(link)].body;
    const int b_paper = paper.frames()[paper.frame_id(link)].body;
    EXPECT_LT((paper.bodies()[b_paper].inertia.com() - model_.bodies()[b].inertia.com()).norm(), 1e-9) << link;
  }
}

TEST_F(HyqTest, CollisionSpheresAreTheFeet) {
  ASSERT_EQ(model_.collision_spheres().size(), 4u);
  for (Leg leg : kLegs) {
    const CollisionSphere& sphere = model_.collision_spheres()[index(leg)];
    EXPECT_EQ(sphere.link, model_.frames()[map_.foot_frame(leg)].name);
    EXPECT_DOUBLE_EQ(sphere.radius, 0.02175);
    EXPECT_TRUE(sphere.p_BS.isApprox(Eigen::Vector3d(0.341, 0.0, 0.0)));
  }
}

TEST_F(HyqTest, LegIkRecoversTheStandingPose) {
  const JointVector joints = standing();
  forward_kinematics(model_, data_, pose(joints));
  for (Leg leg : kLegs) {
    const LegIkResult result = ik_.solve(leg, foot(leg), kInwardKnees[index(leg)]);
    EXPECT_EQ(result.status, IkStatus::kOk);
    EXPECT_LT((result.q - joints.segment<3>(3 * index(leg))).cwiseAbs().maxCoeff(), 1e-10)
        << kLegNames[index(leg)] << ": " << result.q.transpose();
  }
}

TEST_F(HyqTest, LegIkInvertsForwardKinematicsAcrossTheWorkspace) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    JointVector joints;
    for (int i = 0; i < kNumJoints; ++i) {
      const Joint& joint = model_.joints()[map_.model_joint(i)];
      // Stay clear of the fully stretched knee, where both knee solutions meet.
      const double margin = i % 3 == 2 ? 0.05 : 0.0;
      joints[i] = joint.lower + margin + (joint.upper - joint.lower - 2.0 * margin) * unit(rng);
    }
    forward_kinematics(model_, data_, pose(joints));
    for (Leg leg : kLegs) {
      // Within HyQ's limits front knees always point backward and hind knees forward.
      const LegIkResult result = ik_.solve(leg, foot(leg), kInwardKnees[index(leg)]);
      EXPECT_EQ(result.status, IkStatus::kOk);
      EXPECT_LT((result.q - joints.segment<3>(3 * index(leg))).cwiseAbs().maxCoeff(), 1e-8)
          << kLegNames[index(leg)];
    }
  }
}

TEST_F(HyqTest, LegIkOtherKneeReachesTheSameFootOutsideTheLimits) {
  forward_kinematics(model_, data_, pose(standing()));
  const Eigen::Vector3d target = foot(Leg::LF);
  const LegIkResult result = ik_.solve(Leg::LF, target, KneeDirection::kForward);
  EXPECT_EQ(result.status, IkStatus::kOutsideLimits);
  EXPECT_GT(result.q[2], 0.0);  // a front knee pointing forward has KFE > 0
  JointVector joints = standing();
  joints.head<3>() = result.q;
  forward_kinematics(model_, data_, pose(joints));
  EXPECT_LT((foot(Leg::LF) - target).norm(), 1e-10);
}

TEST_F(HyqTest, LegIkReportsUnreachableTargets) {
  EXPECT_EQ(ik_.solve(Leg::RF, Eigen::Vector3d(0.4, -0.3, -1.5), KneeDirection::kBackward).status,
            IkStatus::kUnreachable);
  // Closer to the HFE joint than the folded knee allows (|0.350 - 0.341| m).
  EXPECT_EQ(ik_.solve(Leg::RH, Eigen::Vector3d(-0.3735, -0.207, -0.08), KneeDirection::kForward).status,
            IkStatus::kUnreachable);
}

}  // namespace
}  // namespace groove::model
