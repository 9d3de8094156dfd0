#include "groove/runtime/conversions.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "groove/runtime/topics.hpp"
#include "groove/testing/allocation_counter.hpp"

namespace groove::runtime {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class Random {
 public:
  double uniform(double lo = -10, double hi = 10) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  Eigen::Vector3d vector() { return {uniform(), uniform(), uniform()}; }
  JointVector joints() {
    JointVector v;
    for (int i = 0; i < kNumJoints; ++i) v[i] = uniform();
    return v;
  }
  Eigen::Quaterniond rotation() { return Eigen::Quaterniond(uniform(), uniform(), uniform(), uniform()).normalized(); }
  bool flag() { return uniform() > 0; }

 private:
  std::mt19937_64 rng_{20261213};
};

// Serialises through the generated CDR type support and back, as DDS does between processes.
template <class Message>
Message through_cdr(const Message& message) {
  typename PubSubTypeOf<Message>::type type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<Message*>(&message))());
  EXPECT_TRUE(type.serialize(const_cast<Message*>(&message), &payload));
  Message out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

HalState random_hal_state(Random& r) {
  HalState s;
  s.tick = 123456789;
  s.stamp_ns = 987654321;
  s.q_rad = r.joints();
  s.qd_rad_s = r.joints();
  s.tau_measured_Nm = r.joints();
  s.imu.q_WI = r.rotation();
  s.imu.w_I = r.vector();
  s.imu.specific_force_I = r.vector();
  s.has_contact_switches = true;
  s.contact_switch = {true, false, true, true};
  return s;
}

TEST(HalConversions, StateRoundTripsExactlyThroughCdr) {
  Random r;
  const HalState in = random_hal_state(r);
  msg::HalState message;
  to_msg(in, message);
  HalState out;
  ASSERT_TRUE(from_msg(through_cdr(message), out).ok());
  EXPECT_EQ(out.tick, in.tick);
  EXPECT_EQ(out.stamp_ns, in.stamp_ns);
  EXPECT_EQ(out.q_rad, in.q_rad);
  EXPECT_EQ(out.qd_rad_s, in.qd_rad_s);
  EXPECT_EQ(out.tau_measured_Nm, in.tau_measured_Nm);
  EXPECT_TRUE(out.imu.q_WI.coeffs().isApprox(in.imu.q_WI.coeffs(), 1e-15));
  EXPECT_EQ(out.imu.w_I, in.imu.w_I);
  EXPECT_EQ(out.imu.specific_force_I, in.imu.specific_force_I);
  EXPECT_EQ(out.contact_switch, in.contact_switch);
}

TEST(HalConversions, RejectsNonFiniteAndLeavesOutputUnchanged) {
  Random r;
  msg::HalState message;
  to_msg(random_hal_state(r), message);
  HalState out;
  out.tick = 42;
  for (double bad : {kNaN, kInf, -kInf}) {
    msg::HalState corrupt = message;
    corrupt.joint_velocity()[7] = bad;
    const auto result = from_msg(corrupt, out);
    EXPECT_EQ(result.status, ConversionStatus::kNonFinite);
    EXPECT_STREQ(result.field, "joint_velocity");
    EXPECT_EQ(out.tick, 42U);
  }
  msg::HalState corrupt = message;
  corrupt.imu_orientation().w(2.0);
  EXPECT_EQ(from_msg(corrupt, out).status, ConversionStatus::kOutOfRange);
  corrupt = message;
  corrupt.imu_specific_force().z(kNaN);
  EXPECT_STREQ(from_msg(corrupt, out).field, "imu_specific_force");
}

TEST(ControlConversions, CommandRoundTripAndGainChecks) {
  Random r;
  JointCommand in;
  in.tick = 77;
  in.tau_ff_Nm = r.joints();
  in.q_des_rad = r.joints();
  in.qd_des_rad_s = r.joints();
  in.kp_Nm_rad = r.joints().cwiseAbs();
  in.kd_Nm_s_rad = r.joints().cwiseAbs();
  msg::WbcCommand message;
  to_msg(in, message);
  JointCommand out;
  ASSERT_TRUE(from_msg(through_cdr(message), out).ok());
  EXPECT_EQ(out.tick, 77U);
  EXPECT_EQ(out.tau_ff_Nm, in.tau_ff_Nm);
  EXPECT_EQ(out.q_des_rad, in.q_des_rad);
  EXPECT_EQ(out.kp_Nm_rad, in.kp_Nm_rad);
  EXPECT_EQ(out.kd_Nm_s_rad, in.kd_Nm_s_rad);

  message.kp()[3] = -1.0;
  const auto result = from_msg(message, out);
  EXPECT_EQ(result.status, ConversionStatus::kOutOfRange);
  EXPECT_STREQ(result.field, "kp");
  message.kp()[3] = 1.0;
  message.tau_ff()[0] = kNaN;
  EXPECT_STREQ(from_msg(message, out).field, "tau_ff");
}

TEST(ControlConversions, PureTorqueCommandIgnoresTargets) {
  JointCommand in;
  in.tau_ff_Nm.setConstant(5.0);
  msg::WbcCommand message;
  to_msg(in, message);
  EXPECT_FALSE(message.has_joint_targets());
  message.q_des()[0] = kNaN;  // unused without targets: not an error, not copied
  JointCommand out;
  ASSERT_TRUE(from_msg(message, out).ok());
  EXPECT_TRUE(out.q_des_rad.isZero());
}

TEST(ControlConversions, GrfReportRoundTrip) {
  Random r;
  GrfReport in;
  in.tick = 5;
  in.stance = {true, true, false, true};
  for (auto& f : in.f_W) f = r.vector();
  in.qp_status = QpStatus::kIterationLimit;
  in.qp_iterations = 9;
  in.qp_solve_time_us = 1.25;
  in.desired_wrench << 1, 2, 3, 4, 5, 6;
  in.achieved_wrench << 6, 5, 4, 3, 2, 1;
  in.friction_margin_N = {1, 2, 3, 4};
  in.joint_saturated[4] = true;
  in.holding_last_forces = true;
  for (int j = 0; j < kNumJoints; ++j) in.feedback_torque_Nm[j] = 0.5 * j - 2.0;
  msg::WbcGrf message;
  to_msg(in, message);
  GrfReport out;
  ASSERT_TRUE(from_msg(through_cdr(message), out).ok());
  EXPECT_EQ(out.stance, in.stance);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(out.f_W[leg], in.f_W[leg]);
  EXPECT_EQ(out.qp_status, QpStatus::kIterationLimit);
  EXPECT_EQ(out.desired_wrench, in.desired_wrench);
  EXPECT_EQ(out.achieved_wrench, in.achieved_wrench);
  EXPECT_EQ(out.joint_saturated, in.joint_saturated);
  EXPECT_TRUE(out.holding_last_forces);
  EXPECT_EQ(out.feedback_torque_Nm, in.feedback_torque_Nm);
  message.feedback_torque()[7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_STREQ(from_msg(message, out).field, "feedback_torque");
  message.feedback_torque()[7] = 0.0;
  message.qp_status(static_cast<msg::QpStatus>(17));
  EXPECT_EQ(from_msg(message, out).status, ConversionStatus::kUnknownEnum);
}

TEST(EstimationConversions, RoundTripKeepsCovarianceLayout) {
  Random r;
  BaseState in;
  in.tick = 11;
  in.status = EstimatorStatus::kDegraded;
  in.p_WB = r.vector();
  in.q_WB = r.rotation();
  in.v_WB = r.vector();
  in.w_WB_B = r.vector();
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) in.covariance(i, j) = 10 * i + j;
  in.contact_probability = {0.0, 0.25, 0.5, 1.0};
  msg::EstimatorState message;
  to_msg(in, message);
  EXPECT_EQ(message.covariance()[9 * 2 + 5], 25.0);  // row-major on the wire
  BaseState out;
  ASSERT_TRUE(from_msg(through_cdr(message), out).ok());
  EXPECT_EQ(out.status, EstimatorStatus::kDegraded);
  EXPECT_EQ(out.covariance, in.covariance);
  EXPECT_EQ(out.p_WB, in.p_WB);
  EXPECT_EQ(out.contact_probability, in.contact_probability);
  message.contact_probability()[2] = 1.5;
  EXPECT_STREQ(from_msg(message, out).field, "contact_probability");
}

TEST(PlanningConversions, RoundTripAndStanceChecks) {
  Random r;
  PlannerReference in;
  in.tick = 99;
  in.mode = PlannerMode::kCrawl;
  in.gait_phase = 0.375;
  in.p_WC = r.vector();
  in.v_WC = r.vector();
  in.a_WC = r.vector();
  in.q_WB = r.rotation();
  in.w_WB = r.vector();
  in.wd_WB = r.vector();
  in.stance = {true, true, true, false};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    in.n_W[leg] = r.vector().normalized();
    in.mu[leg] = 0.5;
    in.p_WF[leg] = r.vector();
    in.v_WF[leg] = r.vector();
    in.a_WF[leg] = r.vector();
  }
  msg::PlannerReference message;
  to_msg(in, message);
  PlannerReference out;
  ASSERT_TRUE(from_msg(through_cdr(message), out).ok());
  EXPECT_EQ(out.mode, PlannerMode::kCrawl);
  EXPECT_EQ(out.stance, in.stance);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_TRUE(out.n_W[leg].isApprox(in.n_W[leg], 1e-15));
    EXPECT_EQ(out.p_WF[leg], in.p_WF[leg]);
  }
  msg::PlannerReference bad = message;
  bad.contact_normal()[1].z(bad.contact_normal()[1].z() + 0.5);
  EXPECT_STREQ(from_msg(bad, out).field, "contact_normal");
  bad = message;
  bad.friction_coefficient()[0] = -0.1;
  EXPECT_STREQ(from_msg(bad, out).field, "friction_coefficient");
  bad = message;
  bad.friction_coefficient()[3] = -0.1;  // swing foot: its mu is not used
  EXPECT_TRUE(from_msg(bad, out).ok());
}

TEST(OperatorAndSystemConversions, RoundTripAndLimits) {
  OperatorCommand in;
  in.action = OperatorAction::kCrawl;
  in.forward_speed_m_s = 0.05;
  in.step_length_m = 0.1;
  in.yaw_rate_rad_s = -0.1;
  msg::OperatorCommand message;
  to_msg(in, message);
  OperatorCommand out;
  ASSERT_TRUE(from_msg(through_cdr(message), out).ok());
  EXPECT_EQ(out.action, OperatorAction::kCrawl);
  EXPECT_EQ(out.step_length_m, 0.1);
  message.forward_speed(50.0);
  EXPECT_STREQ(from_msg(message, out).field, "forward_speed");

  msg::ModeRequest request;
  to_msg(ModeRequest::kEStop, request);
  ModeRequest mode = ModeRequest::kActivate;
  ASSERT_TRUE(from_msg(through_cdr(request), mode).ok());
  EXPECT_EQ(mode, ModeRequest::kEStop);
  request.request(static_cast<msg::ModeRequestKind>(9));
  EXPECT_EQ(from_msg(request, mode).status, ConversionStatus::kUnknownEnum);
  EXPECT_EQ(mode, ModeRequest::kEStop);
}

TEST(SimConversions, GroundTruthAndDisturbance) {
  Random r;
  GroundTruth in;
  in.tick = 3;
  in.p_WB = r.vector();
  in.q_WB = r.rotation();
  in.p_WC = r.vector();
  in.foot_contact = {true, false, true, false};
  for (int leg = 0; leg < kNumLegs; ++leg) in.f_W[leg] = r.vector();
  in.n_contact_W[0] = r.vector().normalized();
  in.n_contact_W[2] = r.vector().normalized();
  in.mu_contact = {0.7, 0.0, 0.55, 0.0};
  msg::GroundTruth message;
  to_msg(in, message);
  GroundTruth out;
  ASSERT_TRUE(from_msg(through_cdr(message), out).ok());
  EXPECT_EQ(out.p_WB, in.p_WB);
  EXPECT_EQ(out.foot_contact, in.foot_contact);
  EXPECT_EQ(out.f_W[2], in.f_W[2]);
  EXPECT_EQ(out.n_contact_W[0], in.n_contact_W[0]);
  EXPECT_EQ(out.n_contact_W[2], in.n_contact_W[2]);
  EXPECT_EQ(out.mu_contact, in.mu_contact);
  message.foot_contact_mu()[1] = -0.1;  // no surface has a negative μ
  EXPECT_STREQ(from_msg(message, out).field, "foot_contact_mu");
  message.foot_contact_mu()[1] = 0.0;

  Disturbance push;
  std::snprintf(push.body.data(), push.body.size(), "%s", "trunk");
  push.force_W = {0, 100, 0};
  push.duration_s = 0.2;
  msg::Disturbance push_message;
  to_msg(push, push_message);
  Disturbance received;
  ASSERT_TRUE(from_msg(through_cdr(push_message), received).ok());
  EXPECT_STREQ(received.body.data(), "trunk");
  EXPECT_EQ(received.force_W, push.force_W);
  push_message.duration_s(-1.0);
  EXPECT_STREQ(from_msg(push_message, received).field, "duration_s");
}

TEST(Conversions, FromMsgDoesNotAllocate) {
  Random r;
  msg::HalState state_message;
  to_msg(random_hal_state(r), state_message);
  msg::WbcCommand command_message;
  to_msg(JointCommand{}, command_message);
  HalState state;
  JointCommand command;
  testing::AllocationCounter allocations;
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(from_msg(state_message, state).ok());
    ASSERT_TRUE(from_msg(command_message, command).ok());
    to_msg(state, state_message);
  }
  EXPECT_EQ(allocations.count(), 0U);
}

}  // namespace
}  // namespace groove::runtime
