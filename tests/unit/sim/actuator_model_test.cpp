// Actuator model: saturation, the first-order lag against its analytic response, viscous and
// Coulomb friction, one-sided joint-limit stops.
#include "groove/sim/actuator_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "groove/sim/integrator.hpp"
#include "groove/testing/allocation_counter.hpp"

namespace groove::sim {
namespace {

ActuatorConfig config() {
  ActuatorConfig c;
  c.tau_max_Nm.setConstant(150.0);
  c.q_min_rad.setConstant(-1.0);
  c.q_max_rad.setConstant(1.0);
  c.stop_stiffness_Nm_rad = 5000.0;
  c.stop_damping_Nm_s_rad = 50.0;
  return c;
}

TEST(ActuatorModel, WithoutLagTheSaturatedCommandIsApplied) {
  ActuatorModel act(config());
  JointVector cmd = JointVector::Constant(20.0);
  cmd[2] = 400.0;
  cmd[9] = -151.0;
  act.set_command(0.0, cmd);
  JointVector tau;
  act.actuator_torque(0.0005, tau);
  EXPECT_DOUBLE_EQ(tau[0], 20.0);
  EXPECT_DOUBLE_EQ(tau[2], 150.0);
  EXPECT_DOUBLE_EQ(tau[9], -150.0);
}

TEST(ActuatorModel, LagFollowsTheFirstOrderResponseAcrossTicks) {
  ActuatorConfig c = config();
  c.lag_time_constant_s = 0.01;
  ActuatorModel act(c);
  act.reset(0.0, JointVector::Zero());
  // A step to 100 N m at t = 0, then to −50 N m at t = 0.02.
  act.set_command(0.0, JointVector::Constant(100.0));
  JointVector tau;
  act.actuator_torque(0.01, tau);
  EXPECT_NEAR(tau[5], 100.0 * (1.0 - std::exp(-1.0)), 1e-9);
  act.set_command(0.02, JointVector::Constant(-50.0));
  const double at_switch = 100.0 * (1.0 - std::exp(-2.0));
  act.actuator_torque(0.02, tau);
  EXPECT_NEAR(tau[5], at_switch, 1e-9) << "continuous at the tick";
  act.actuator_torque(0.025, tau);
  EXPECT_NEAR(tau[5], -50.0 + (at_switch + 50.0) * std::exp(-0.5), 1e-9);
}

// The lag's closed form equals integrating T τ̇ = τ_cmd − τ tick by tick.
class LagOde final : public ContinuousSystem {
 public:
  int state_size() const override { return 1; }
  int input_size() const override { return 1; }
  bool derivatives(double, std::span<const double> x, std::span<const double> u,
                   std::span<double> xdot) override {
    xdot[0] = (u[0] - x[0]) / 0.004;
    return true;
  }
};

TEST(ActuatorModel, LagClosedFormMatchesTheOde) {
  ActuatorConfig c = config();
  c.lag_time_constant_s = 0.004;
  ActuatorModel act(c);
  act.reset(0.0, JointVector::Constant(10.0));
  LagOde ode;
  Rk4Integrator rk4(ode, 1e-5);
  std::array<double, 1> u{10.0};
  rk4.initialize(0.0, std::array<double, 1>{10.0}, u);
  JointVector tau;
  for (int k = 0; k < 50; ++k) {
    u[0] = 80.0 * std::sin(0.3 * k);
    JointVector cmd = JointVector::Constant(u[0]);
    act.set_command(k * 1e-3, cmd);
    ASSERT_EQ(rk4.advance_to((k + 1) * 1e-3, u), IntegratorStatus::kOk);
    act.actuator_torque((k + 1) * 1e-3, tau);
    EXPECT_NEAR(tau[0], rk4.state()[0], 1e-8) << "tick " << k;
  }
}

TEST(ActuatorModel, JointTorqueAddsViscousFrictionAndStops) {
  ActuatorConfig c = config();
  c.viscous_friction_Nm_s_rad.setConstant(0.1);
  ActuatorModel act(c);
  act.set_command(0.0, JointVector::Constant(10.0));
  JointVector q = JointVector::Zero();
  JointVector qd = JointVector::Constant(2.0);
  q[1] = 1.01;   // 0.01 rad beyond the upper limit, moving further out
  q[4] = -1.02;  // beyond the lower limit, moving back in fast
  qd[4] = 3.0;
  JointVector tau;
  act.joint_torque(0.0, q, qd, tau);
  EXPECT_NEAR(tau[0], 10.0 - 0.2, 1e-12) << "inside the range: actuator − b q̇";
  EXPECT_NEAR(tau[1], 10.0 - 0.2 - 5000.0 * 0.01 - 50.0 * 2.0, 1e-9);
  // Lower stop: −k (q − q_min) − d q̇ = 100 − 150 < 0 would pull towards the stop: clamped to 0.
  EXPECT_NEAR(tau[4], 10.0 - 0.3, 1e-12);
}

// τ = −c tanh(q̇/ε): −c for a joint moving forwards, +c backwards (to 1e-12 once |q̇| ≥ 15 ε),
// zero at rest, c tanh(1) at q̇ = ε; on top of the viscous part, per joint.
TEST(ActuatorModel, CoulombFrictionOpposesTheMotion) {
  ActuatorConfig c = config();
  c.viscous_friction_Nm_s_rad.setConstant(0.1);
  c.coulomb_friction_Nm.setConstant(3.0);
  c.coulomb_friction_Nm[5] = 0.0;
  c.coulomb_velocity_scale_rad_s = 0.02;
  ActuatorModel act(c);
  act.set_command(0.0, JointVector::Zero());
  JointVector qd = JointVector::Zero();
  qd[0] = 0.5;
  qd[1] = -0.5;
  qd[2] = 0.02;
  qd[3] = -1e-9;
  qd[5] = 0.5;
  JointVector tau;
  act.joint_torque(0.0, JointVector::Zero(), qd, tau);
  EXPECT_NEAR(tau[0], -3.0 - 0.05, 1e-12);
  EXPECT_NEAR(tau[1], 3.0 + 0.05, 1e-12);
  EXPECT_NEAR(tau[2], -3.0 * std::tanh(1.0) - 0.002, 1e-12);
  EXPECT_GT(tau[3], 0.0) << "opposes even a tiny backward motion";
  EXPECT_LT(tau[3], 1e-6);
  EXPECT_EQ(tau[4], 0.0) << "at rest";
  EXPECT_NEAR(tau[5], -0.05, 1e-12) << "c = 0 on this joint: viscous only";
}

TEST(ActuatorModel, StopsOnlyEverPushBackIntoTheRange) {
  ActuatorModel act(config());
  JointVector tau;
  for (double q : {-1.2, -1.0001, -0.5, 0.0, 0.9, 1.0001, 1.3}) {
    for (double qd : {-10.0, -0.1, 0.0, 0.1, 10.0}) {
      act.stop_torque(JointVector::Constant(q), JointVector::Constant(qd), tau);
      if (q > 1.0) {
        EXPECT_LE(tau[0], 0.0);
      } else if (q < -1.0) {
        EXPECT_GE(tau[0], 0.0);
      } else {
        EXPECT_EQ(tau[0], 0.0);
      }
    }
  }
}

TEST(ActuatorModel, ConfigIsValidated) {
  try {
    ActuatorConfig{}.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tau_max_Nm[0]"), std::string::npos) << e.what();
  }
  ActuatorConfig c = config();
  c.lag_time_constant_s = -0.1;
  EXPECT_THROW(ActuatorModel{c}, std::invalid_argument);
  c = config();
  c.viscous_friction_Nm_s_rad[3] = -1.0;
  EXPECT_THROW(ActuatorModel{c}, std::invalid_argument);
  c = config();
  c.coulomb_friction_Nm[7] = -0.5;
  try {
    ActuatorModel{c};
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("coulomb_friction_Nm[7] = -0.5"), std::string::npos) << e.what();
  }
  c = config();
  c.coulomb_velocity_scale_rad_s = 0.0;
  EXPECT_THROW(ActuatorModel{c}, std::invalid_argument);
}

TEST(ActuatorModel, PerStepCallsDoNotAllocate) {
  ActuatorConfig c = config();
  c.lag_time_constant_s = 0.002;
  c.coulomb_friction_Nm.setConstant(1.0);
  ActuatorModel act(c);
  JointVector tau;
  JointVector q = JointVector::Constant(0.99);
  const groove::testing::AllocationCounter allocations;
  for (int k = 0; k < 1000; ++k) {
    act.set_command(k * 1e-3, JointVector::Constant(0.1 * k));
    q[0] = 0.99 + 1e-5 * k;
    act.joint_torque(k * 1e-3 + 5e-4, q, JointVector::Constant(1e-3 * k), tau);
  }
  EXPECT_EQ(allocations.count(), 0u);
}

}  // namespace
}  // namespace groove::sim
