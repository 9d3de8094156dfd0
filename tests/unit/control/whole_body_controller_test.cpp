#include "groove/control/whole_body_controller.hpp"

#include <random>

#include <gtest/gtest.h>

#include "groove/model/kinematics.hpp"
#include "groove/model/urdf.hpp"
#include "groove/testing/allocation_counter.hpp"

namespace groove::control {
namespace {

const std::string kUrdf = std::string(GROOVE_SOURCE_DIR) + "/hal/hyq/hyq.urdf";
const std::string kJointMap = std::string(GROOVE_SOURCE_DIR) + "/hal/hyq/hyq_joint_map.yaml";

// HyQ's standing posture (FACTS.md §5.1): HAA −0.2, HFE ±0.75, KFE ∓1.5.
JointVector standing_joints() {
  JointVector q;
  for (const Leg leg : kLegs) {
    const double sign = is_front(leg) ? 1.0 : -1.0;
    q.segment<3>(joint_index(leg, LegJoint::HAA)) << -0.2, sign * 0.75, -sign * 1.5;
  }
  return q;
}

class WbcTest : public ::testing::Test {
 protected:
  WbcTest() : model_(model::load_urdf(kUrdf)), map_spec_(model::load_joint_map(kJointMap)), data_(model_) {}

  // Standing robot at rest, base 0.5957 m above flat ground (FACTS §5.1), and a reference that holds
  // the current CoM and a level base with all four feet in stance on flat ground.
  void stand(WholeBodyController& wbc) {
    hal_.q_rad = standing_joints();
    hal_.qd_rad_s.setZero();
    base_.p_WB = {0.0, 0.0, 0.5957};
    base_.q_WB.setIdentity();
    base_.v_WB.setZero();
    base_.w_WB_B.setZero();
    base_.status = EstimatorStatus::kOk;
    reference_ = PlannerReference{};
    reference_.stance = {true, true, true, true};
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      reference_.n_W[i] = Eigen::Vector3d::UnitZ();
      reference_.mu[i] = 0.5;
    }
    // One step to learn the CoM the controller computes, then hold it.
    wbc.step(hal_, base_, reference_, command_, report_);
    reference_.p_WC = wbc.com_position();
  }

  model::Model model_;
  model::JointMapSpec map_spec_;
  model::Data data_;
  HalState hal_;
  BaseState base_;
  PlannerReference reference_;
  JointCommand command_;
  GrfReport report_;
};

TEST_F(WbcTest, StandingForcesCarryTheWeightSymmetrically) {
  WholeBodyController wbc(model_, map_spec_, WbcConfig{});
  stand(wbc);
  ASSERT_EQ(wbc.step(hal_, base_, reference_, command_, report_), WbcStatus::kOk);
  ASSERT_EQ(report_.qp_status, QpStatus::kOptimal);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const auto& f : report_.f_W) total += f;
  EXPECT_NEAR(total.z(), wbc.mass() * 9.81, 1e-3 * wbc.mass() * 9.81);
  // Left-right mirror symmetry of HyQ ([U] is symmetric in y): x and z equal, y opposite.
  for (const auto& [left, right] : {std::pair{Leg::LF, Leg::RF}, std::pair{Leg::LH, Leg::RH}}) {
    const auto& fl = report_.f_W[static_cast<std::size_t>(index(left))];
    const auto& fr = report_.f_W[static_cast<std::size_t>(index(right))];
    EXPECT_NEAR(fl.x(), fr.x(), 1e-6);
    EXPECT_NEAR(fl.y(), -fr.y(), 1e-6);
    EXPECT_NEAR(fl.z(), fr.z(), 1e-6);
  }
  // HyQ's HAA axes are mirrored (−x left, +x right), so a mirror-symmetric stance has equal torques
  // left and right. Not to 1e-6: [U]'s lower legs are not exact mirror images (CoM y = +4e-5 m on
  // both sides), which moves the gravity torques by about 2e-3 N m.
  for (int j = 0; j < kJointsPerLeg; ++j) {
    EXPECT_NEAR(command_.tau_ff_Nm[joint_index(Leg::LF, static_cast<LegJoint>(j))],
                command_.tau_ff_Nm[joint_index(Leg::RF, static_cast<LegJoint>(j))], 5e-3);
  }
}

TEST_F(WbcTest, FeasibleWrenchIsReproduced) {
  WbcConfig config;
  config.alpha = 1e-10;
  config.f_min_N = 0.0;
  WholeBodyController wbc(model_, map_spec_, config);
  stand(wbc);
  // A modest CoM push and a small orientation error: the wrench stays well inside what four feet
  // in their pyramids can produce, so the QP must reproduce it.
  reference_.p_WC += Eigen::Vector3d(0.01, -0.01, 0.005);
  reference_.q_WB = Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX());
  ASSERT_EQ(wbc.step(hal_, base_, reference_, command_, report_), WbcStatus::kOk);
  EXPECT_LT((report_.achieved_wrench - report_.desired_wrench).cwiseAbs().maxCoeff(), 1e-6)
      << "desired " << report_.desired_wrench.transpose() << "\nachieved " << report_.achieved_wrench.transpose();
}

TEST_F(WbcTest, HandoverMovesTheLoadOffAFootContinuously) {
  // The planner's unloading ramp before LH lifts: the CoM stands on the LF-RH diagonal, so LF, RF
  // and RH can carry the robot alone. As LH's load fraction goes from 1 to the smallest one, its
  // force must fall steadily to nearly nothing while the feet still carry the whole weight.
  WbcConfig config;
  config.f_min_N = 0.0;
  WholeBodyController wbc(model_, map_spec_, config);
  stand(wbc);
  const auto lh = static_cast<std::size_t>(index(Leg::LH));
  const double weight_N = wbc.mass() * 9.81;
  double first_N = 0.0, previous_N = 0.0, largest_step_N = 0.0;
  constexpr int kSteps = 250;  // a 0.25 s ramp at 1 kHz
  for (int k = 0; k <= kSteps; ++k) {
    const double s = static_cast<double>(k) / kSteps;
    reference_.load_fraction[lh] = std::max(0.01, 1.0 - s * s * s * (10.0 - 15.0 * s + 6.0 * s * s));
    ASSERT_EQ(wbc.step(hal_, base_, reference_, command_, report_), WbcStatus::kOk);
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    for (const auto& f : report_.f_W) total += f;
    EXPECT_NEAR(total.z(), weight_N, 1e-3 * weight_N) << "at load fraction " << reference_.load_fraction[lh];
    const double lh_N = report_.f_W[lh].z();
    if (k == 0) first_N = lh_N;
    if (k > 0) {
      EXPECT_LE(lh_N, previous_N + 1e-9) << "LH's load rises at tick " << k;
      largest_step_N = std::max(largest_step_N, previous_N - lh_N);
    }
    previous_N = lh_N;
  }
  RecordProperty("lh_start_N", std::to_string(first_N));
  RecordProperty("lh_end_N", std::to_string(previous_N));
  RecordProperty("largest_step_N", std::to_string(largest_step_N));
  EXPECT_GT(first_N, 0.2 * weight_N);
  EXPECT_LT(previous_N, 0.01 * first_N) << "LH still carries load at the end of the ramp";
  // Spread over the ramp: no tick moves more than 3 % of the load (a switch would move all of it).
  EXPECT_LT(largest_step_N, 0.03 * first_N);
}

TEST_F(WbcTest, ForcesStayInsideThePyramidsForRandomReferences) {
  WbcConfig config;
  WholeBodyController wbc(model_, map_spec_, config);
  stand(wbc);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d com = reference_.p_WC;
  for (int trial = 0; trial < 500; ++trial) {
    reference_.p_WC = com + 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    reference_.a_WC = 3.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    reference_.q_WB = Eigen::AngleAxisd(0.3 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1.0).normalized());
    // Tilted contact normals (a groove-like stance) and a random swing leg.
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      reference_.stance[i] = true;
      reference_.n_W[i] = Eigen::Vector3d(0.5 * u(rng), (i % 2 == 0 ? -1.0 : 1.0) * 0.7, 1.0).normalized();
      reference_.mu[i] = 0.3 + 0.2 * (u(rng) + 1.0);
    }
    reference_.stance[static_cast<std::size_t>(trial % 5 < 4 ? trial % 5 : 0)] = trial % 5 == 4;
    const WbcStatus status = wbc.step(hal_, base_, reference_, command_, report_);
    ASSERT_TRUE(status == WbcStatus::kOk || status == WbcStatus::kQpFallback);
    if (status != WbcStatus::kOk) continue;
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      if (!reference_.stance[i]) {
        EXPECT_TRUE(report_.f_W[i].isZero());
        continue;
      }
      const Eigen::Vector3d& f = report_.f_W[i];
      const Eigen::Vector3d& n = reference_.n_W[i];
      EXPECT_GE(n.dot(f), config.f_min_N - 1e-9);
      EXPECT_GE(report_.friction_margin_N[i], -1e-9) << "trial " << trial << " leg " << i;
    }
    EXPECT_TRUE(command_.tau_ff_Nm.allFinite());
  }
}

TEST_F(WbcTest, TorqueMapAgreesWithVirtualWork) {
  WholeBodyController wbc(model_, map_spec_, WbcConfig{});
  stand(wbc);
  ASSERT_EQ(wbc.step(hal_, base_, reference_, command_, report_), WbcStatus::kOk);
  // Gravity torques of the legs alone: the same step with zero force is not available, so compute
  // g from the model independently through the virtual work of the link weights.
  const model::JointMap map(model_, map_spec_);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model_.nq());
  q.head<3>() = base_.p_WB;
  q[3] = 1.0;
  map.set_positions(hal_.q_rad, q);
  // Potential energy V(q) of the links (base fixed) and foot positions, by finite differences:
  // τ_j = ∂V/∂q_j − f · ∂p_foot/∂q_j  is the torque that holds the pose against gravity and f.
  auto potential = [&](const Eigen::VectorXd& qq) {
    model::forward_kinematics(model_, data_, qq);
    double V = 0.0;
    for (int b = 1; b < model_.num_bodies(); ++b) {
      const auto& inertia = model_.bodies()[static_cast<std::size_t>(b)].inertia;
      V += inertia.mass() * 9.81 * data_.X_WB[static_cast<std::size_t>(b)].transform_point(inertia.com()).z();
    }
    return V;
  };
  auto foot = [&](const Eigen::VectorXd& qq, Leg leg) {
    model::forward_kinematics(model_, data_, qq);
    return model::frame_pose(model_, data_, map.foot_frame(leg)).p;
  };
  const double h = 1e-6;
  for (int slot = 0; slot < kNumJoints; ++slot) {
    const Leg leg = kLegs[static_cast<std::size_t>(slot / kJointsPerLeg)];
    Eigen::VectorXd qp = q, qm = q;
    qp[map.idx_q(slot)] += h;
    qm[map.idx_q(slot)] -= h;
    const double dV = (potential(qp) - potential(qm)) / (2 * h);
    const Eigen::Vector3d dp = (foot(qp, leg) - foot(qm, leg)) / (2 * h);
    const double expected = dV - report_.f_W[static_cast<std::size_t>(index(leg))].dot(dp);
    EXPECT_NEAR(command_.tau_ff_Nm[slot], expected, 1e-4) << "joint slot " << slot;
  }
}

TEST_F(WbcTest, QuasiStaticTorquesMatchTheReferenceFigures) {
  // FACTS.md §5.3: m g / 4 = 207.9 N straight up on each foot, leg weights ignored, gives per leg
  // (HAA, HFE, KFE) ≈ (+24.2, −1.3, +47.4) N m front and (+24.2, +1.3, −47.4) N m hind. The
  // controller's map minus its gravity part is −Jᵀ f (checked by virtual work above); apply it to
  // that force with the foot Jacobian taken by finite differences of the foot positions.
  const model::JointMap map(model_, map_spec_);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model_.nq());
  q[3] = 1.0;
  map.set_positions(standing_joints(), q);
  const Eigen::Vector3d f(0.0, 0.0, 207.9);
  const double h = 1e-6;
  for (const Leg leg : kLegs) {
    Eigen::Vector3d tau;
    for (int j = 0; j < kJointsPerLeg; ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[map.idx_q(index(leg) * kJointsPerLeg + j)] += h;
      qm[map.idx_q(index(leg) * kJointsPerLeg + j)] -= h;
      model::forward_kinematics(model_, data_, qp);
      const Eigen::Vector3d p_plus = model::frame_pose(model_, data_, map.foot_frame(leg)).p;
      model::forward_kinematics(model_, data_, qm);
      const Eigen::Vector3d p_minus = model::frame_pose(model_, data_, map.foot_frame(leg)).p;
      tau[j] = -f.dot((p_plus - p_minus) / (2 * h));
    }
    const double sign = is_front(leg) ? 1.0 : -1.0;
    EXPECT_NEAR(tau[0], 24.2, 0.1) << kLegNames[static_cast<std::size_t>(index(leg))];
    EXPECT_NEAR(tau[1], -1.3 * sign, 0.1) << kLegNames[static_cast<std::size_t>(index(leg))];
    EXPECT_NEAR(tau[2], 47.4 * sign, 0.1) << kLegNames[static_cast<std::size_t>(index(leg))];
  }
}

TEST_F(WbcTest, InfeasibleQpFadesOutTheLastForces) {
  WbcConfig config;
  config.fallback_blend_s = 0.01;  // 10 ticks at 1 kHz
  WholeBodyController wbc(model_, map_spec_, config);
  stand(wbc);
  ASSERT_EQ(wbc.step(hal_, base_, reference_, command_, report_), WbcStatus::kOk);
  const FootForces feasible = report_.f_W;
  reference_.mu = {-1.0, -1.0, -1.0, -1.0};  // no pyramid: not a usable reference
  std::array<double, 12> scale{};
  for (int tick = 0; tick < 12; ++tick) {
    const WbcStatus status = wbc.step(hal_, base_, reference_, command_, report_);
    EXPECT_NE(status, WbcStatus::kOk);
    EXPECT_TRUE(report_.holding_last_forces);
    EXPECT_TRUE(command_.tau_ff_Nm.allFinite());
    scale[static_cast<std::size_t>(tick)] = report_.f_W[0].z() / feasible[0].z();
  }
  EXPECT_NEAR(scale[0], 1.0, 1e-12);
  EXPECT_NEAR(scale[5], 0.5, 1e-12);
  EXPECT_EQ(scale[11], 0.0);
  // A usable reference again: back to optimal forces.
  reference_.mu = {0.5, 0.5, 0.5, 0.5};
  EXPECT_EQ(wbc.step(hal_, base_, reference_, command_, report_), WbcStatus::kOk);
  EXPECT_FALSE(report_.holding_last_forces);
}

TEST_F(WbcTest, JointImpedanceTargetsAreTheCurrentPoseAtZeroErrorAndCorrectAnError) {
  WbcConfig config;
  config.joint_kp_Nm_rad = {150.0, 150.0, 150.0};
  config.joint_kd_Nm_s_rad = {6.0, 6.0, 6.0};
  WholeBodyController wbc(model_, map_spec_, config);
  stand(wbc);
  ASSERT_EQ(wbc.step(hal_, base_, reference_, command_, report_), WbcStatus::kOk);
  // The robot is where the planner wants it: the targets are the joints it has, at rest, so the
  // low-level loop adds no torque.
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(command_.q_des_rad[j], hal_.q_rad[j], 1e-9) << j;
    EXPECT_NEAR(command_.qd_des_rad_s[j], 0.0, 1e-9) << j;
    EXPECT_DOUBLE_EQ(command_.kp_Nm_rad[j], 150.0);
  }
  // The CoM 2 cm too low: the targets stretch every leg (raise the base by 2 cm with the feet
  // where they are), checked by forward kinematics of the targets.
  const JointVector q_now = hal_.q_rad;
  reference_.p_WC.z() += 0.02;
  ASSERT_EQ(wbc.step(hal_, base_, reference_, command_, report_), WbcStatus::kOk);
  const model::JointMap map(model_, map_spec_);
  Eigen::VectorXd q(model_.nq());
  q.head<3>() = base_.p_WB;
  q.segment<4>(3) << 1.0, 0.0, 0.0, 0.0;
  map.set_positions(q_now, q);
  model::forward_kinematics(model_, data_, q);
  FootPositions feet_now{};
  for (const Leg leg : kLegs) feet_now[index(leg)] = model::frame_pose(model_, data_, map.foot_frame(leg)).p;
  q.head<3>() = base_.p_WB + Eigen::Vector3d(0.0, 0.0, 0.02);
  map.set_positions(command_.q_des_rad, q);
  model::forward_kinematics(model_, data_, q);
  for (const Leg leg : kLegs) {
    const Eigen::Vector3d p = model::frame_pose(model_, data_, map.foot_frame(leg)).p;
    EXPECT_LT((p - feet_now[index(leg)]).norm(), 1e-9) << kLegNames[index(leg)];
  }
}

TEST_F(WbcTest, StepDoesNotAllocate) {
  WholeBodyController wbc(model_, map_spec_, WbcConfig{});
  stand(wbc);
  testing::AllocationCounter allocations;
  for (int i = 0; i < 100; ++i) wbc.step(hal_, base_, reference_, command_, report_);
  EXPECT_EQ(allocations.count(), 0U);
}

TEST(RotationVector, IsTheLogMap) {
  for (double angle : {0.0, 1e-9, 0.3, 2.0, M_PI - 1e-6}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
    const Eigen::Vector3d e = rotation_vector(Eigen::AngleAxisd(angle, axis).toRotationMatrix());
    EXPECT_TRUE(e.isApprox(angle * axis, 1e-9) || angle == 0.0) << angle;
    EXPECT_LE(e.norm(), M_PI + 1e-12);
  }
  EXPECT_NEAR(rotation_vector(Eigen::AngleAxisd(-2.5, Eigen::Vector3d::UnitY()).toRotationMatrix()).y(), -2.5, 1e-12);
}

}  // namespace
}  // namespace groove::control
