// Physics of the simulated HyQ (RobotPlant inside SimDriver): conservation laws in free flight,
// static equilibrium after a drop, stick and slip on a 30° slope, agreement with the RK4 oracle,
// disturbances and sensors.
#include <cmath>
#include <cstdio>
#include <string>
#include <numbers>

#include <gtest/gtest.h>

#include "groove/model/centroidal.hpp"
#include "groove/model/energy.hpp"
#include "groove/model/leg_ik.hpp"
#include "groove/model/urdf.hpp"
#include "hyq_sim.hpp"

namespace groove::sim {
namespace {

using testing::hyq;
using testing::kPeriod;
using testing::make_driver;
using testing::pd_tick;

// Linear momentum, angular momentum about the CoM (world axes) and kinetic energy of a state.
struct Invariants {
  Eigen::Vector3d p;
  Eigen::Vector3d L;
  double energy;
};

Invariants invariants(const model::Model& model, std::span<const double> x) {
  model::Data data(model);
  const Eigen::Map<const Eigen::VectorXd> q(x.data(), model.nq());
  const Eigen::Map<const Eigen::VectorXd> v(x.data() + model.nq(), model.nv());
  const Eigen::Matrix<double, 6, 1> h = model::centroidal_momentum_matrix(model, data, q) * v;
  return {h.head<3>(), h.tail<3>(), model::kinetic_energy(model, data, q, v)};
}

std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", value);
  return text;
}

Disturbance push(const char* body, const Eigen::Vector3d& force_W, const Eigen::Vector3d& torque_W,
                 double duration_s) {
  Disturbance d;
  std::snprintf(d.body.data(), d.body.size(), "%s", body);
  d.force_W = force_W;
  d.torque_W = torque_W;
  d.duration_s = duration_s;
  return d;
}

// Zero gravity, no contact, no joint friction, joint stops out of reach. A push on the trunk
// gives the robot momentum (and the impulse must be exactly F T), joint torques set the legs
// swinging; then with zero torques linear and angular momentum and kinetic energy must stay
// constant to < 1e-6 relative over 5 s (tight tolerances: this checks ABA, the kinematics and
// the integration, not the shipped accuracy settings).
TEST(PlantPhysics, ZeroGravityConservesMomentumAndEnergy) {
  bridge::LoadedBridge loaded = hyq();
  loaded.model = model::load_urdf(testing::source_path("hal/hyq/hyq.urdf"), {.gravity_W = Eigen::Vector3d::Zero()});
  SimConfig config = loaded.config.sim;
  // A ceiling far above: no contact, and nothing for the initial pose to be lowered onto.
  config.terrain = Terrain({Surface::plane("ceiling", {0.0, 0.0, 100.0}, -Eigen::Vector3d::UnitZ(), 0.8)});
  config.plant.actuators.viscous_friction_Nm_s_rad.setZero();
  config.plant.actuators.q_min_rad.setConstant(-1e3);
  config.plant.actuators.q_max_rad.setConstant(1e3);
  config.integrator.method = CvodeConfig::Method::kAdams;
  config.integrator.iteration = CvodeConfig::Iteration::kFixedPoint;
  config.tolerances = {.relative = 1e-11, .position = 1e-13, .velocity = 1e-13, .anchor_m = 1e-13};
  const Eigen::Vector3d force_W(30.0, -20.0, 50.0);
  const Eigen::Vector3d torque_W(2.0, 5.0, -3.0);
  constexpr double kPush = 0.1;
  config.disturbances.push_back({0.0, push("trunk", force_W, torque_W, kPush)});
  auto driver = make_driver(loaded, config);

  HalState state;
  driver::TorqueCommand command;
  constexpr int kDriveTicks = 200;
  for (int k = 0; k < kDriveTicks; ++k) {
    ASSERT_EQ(driver->read(state), driver::DriverStatus::kOk);
    for (int j = 0; j < kNumJoints; ++j) command.tau_Nm[j] = 3.0 * std::sin(0.02 * k + j);
    ASSERT_EQ(driver->write(command), driver::DriverStatus::kOk) << driver->last_error();
    if (k + 1 == static_cast<int>(kPush / kPeriod)) {
      // Joint torques are internal: the only external impulse is the push.
      const Invariants after_push = invariants(loaded.model, driver->plant_state());
      EXPECT_LT((after_push.p - kPush * force_W).norm(), 1e-9 * (kPush * force_W).norm());
    }
  }
  command.tau_Nm.setZero();
  const Invariants start = invariants(loaded.model, driver->plant_state());
  ASSERT_GT(start.energy, 0.1);
  ASSERT_GT(start.L.norm(), 0.1);
  double p_drift = 0.0, L_drift = 0.0, e_drift = 0.0;
  for (int k = 0; k < 5000; ++k) {
    ASSERT_EQ(driver->write(command), driver::DriverStatus::kOk) << driver->last_error();
    if (k % 100 == 99) {
      const Invariants now = invariants(loaded.model, driver->plant_state());
      p_drift = std::max(p_drift, (now.p - start.p).norm() / start.p.norm());
      L_drift = std::max(L_drift, (now.L - start.L).norm() / start.L.norm());
      e_drift = std::max(e_drift, std::abs(now.energy - start.energy) / start.energy);
    }
  }
  EXPECT_LT(p_drift, 1e-6);
  EXPECT_LT(L_drift, 1e-6);
  EXPECT_LT(e_drift, 1e-6);
  // The legs really moved (the test is not trivially satisfied by a rigid robot).
  ASSERT_EQ(driver->read(state), driver::DriverStatus::kOk);
  EXPECT_GT(state.qd_rad_s.cwiseAbs().maxCoeff(), 0.1);
  RecordProperty("momentum_drift", scientific(p_drift));
  RecordProperty("angular_momentum_drift", scientific(L_drift));
  RecordProperty("energy_drift", scientific(e_drift));
}

// Dropped from 5 cm onto flat ground under joint PD: comes to rest on its four feet, and the
// contact forces then carry exactly its weight.
TEST(PlantPhysics, DroppedRobotRestsWithContactForcesEqualToWeight) {
  const bridge::LoadedBridge loaded = hyq({"sim.poses.standing.clearance_m=0.05"});
  auto driver = make_driver(loaded, loaded.config.sim);
  const double weight = loaded.model.total_mass() * 9.81;
  HalState state;
  for (int k = 0; k < 3000; ++k) {
    ASSERT_TRUE(pd_tick(*driver, loaded.config.standing_q_rad, state)) << driver->last_error();
    if (k == 0) {
      const GroundTruth& t = driver->ground_truth();
      for (bool contact : t.foot_contact) EXPECT_FALSE(contact) << "starts in the air";
    }
  }
  ASSERT_EQ(driver->read(state), driver::DriverStatus::kOk);
  const GroundTruth& truth = driver->ground_truth();
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  double min_load = weight;
  for (Leg leg : kLegs) {
    EXPECT_TRUE(truth.foot_contact[index(leg)]) << kLegNames[index(leg)];
    total += truth.f_W[index(leg)];
    min_load = std::min(min_load, truth.f_W[index(leg)].z());
  }
  EXPECT_NEAR(total.z(), weight, 0.005 * weight);
  RecordProperty("vertical_force_error", scientific(total.z() / weight - 1.0));
  EXPECT_LT(total.head<2>().norm(), 0.005 * weight);
  EXPECT_GT(min_load, 0.15 * weight);  // all four feet carry load
  EXPECT_LT(truth.v_WB.norm(), 1e-3);
  // At rest the accelerometer reads the reaction to gravity, the gyro nothing.
  EXPECT_NEAR((truth.q_WB.conjugate() * Eigen::Vector3d::UnitZ()).dot(state.imu.specific_force_I), 9.81, 0.01);
  EXPECT_LT(state.imu.w_I.norm(), 1e-3);
}

// A standing posture on the 30° incline (terrain_slope30.yaml: rises towards +x): base parallel
// to the slope, feet 0.55 m below it and shifted 0.25 m downhill in the base frame, so that the
// vertical through the CoM (≈ 0.52 m above the slope) meets it 0.05 m from the middle of the
// support polygon instead of 0.30 m (the nominal stance would nearly tip over backwards). 0.25 m
// keeps the front HFE (1.14 rad) inside its range (upper limit 1.22 rad).
JointVector slope_posture(const bridge::LoadedBridge& loaded) {
  const model::JointMap map(loaded.model, loaded.joint_map);
  const model::LegIk ik(loaded.model, map);
  constexpr double kFootDepth = 0.55;  // foot centres below the base, base frame, m
  constexpr double kShift = 0.25;      // downhill (−x of the base), m
  JointVector q;
  for (Leg leg : kLegs) {
    const Eigen::Vector3d p_BF((is_front(leg) ? 0.3674 : -0.3674) - kShift, is_left(leg) ? 0.3233 : -0.3233,
                               -kFootDepth);
    const model::LegIkResult r = ik.solve(leg, p_BF, model::kInwardKnees[index(leg)]);
    EXPECT_EQ(r.status, model::IkStatus::kOk) << kLegNames[index(leg)];
    q.segment<3>(kJointsPerLeg * index(leg)) = r.q;
  }
  return q;
}

SimConfig on_slope(const bridge::LoadedBridge& loaded, const JointVector& q) {
  SimConfig config = loaded.config.sim;
  config.initial_pose.q_rad = q;
  config.initial_pose.rpy_rad = Eigen::Vector3d(0.0, -30.0 * std::numbers::pi / 180.0, 0.0);
  return config;
}

// μ 0.7 > tan 30°: after settling (the PD sag and the elastic deflection of the stick springs) no
// foot moves by more than 1 mm over 10 s.
TEST(PlantPhysics, SlopeWithHighFrictionHoldsEveryFoot) {
  const bridge::LoadedBridge loaded = hyq({"sim.terrain=terrain_slope30.yaml"});
  const JointVector q = slope_posture(loaded);
  auto driver = make_driver(loaded, on_slope(loaded, q));
  HalState state;
  // The PD posture sags by ≈ 6 cm under the weight; the feet find their final stick positions
  // within the first 2 s.
  for (int k = 0; k < 3000; ++k) ASSERT_TRUE(pd_tick(*driver, q, state)) << driver->last_error();
  const FootPositions settled = driver->ground_truth().p_WF;
  double drift = 0.0;
  for (int k = 0; k < 10000; ++k) {
    ASSERT_TRUE(pd_tick(*driver, q, state)) << driver->last_error();
    for (Leg leg : kLegs) {
      drift = std::max(drift, (driver->ground_truth().p_WF[index(leg)] - settled[index(leg)]).norm());
    }
  }
  for (Leg leg : kLegs) EXPECT_TRUE(driver->ground_truth().foot_contact[index(leg)]) << kLegNames[index(leg)];
  EXPECT_LT(drift, 1e-3);
  RecordProperty("foot_drift_m", scientific(drift));
}

// μ 0.3 < tan 30°: the same robot slides down, its base accelerating at close to
// g (sin θ − μ cos θ) = 2.36 m/s² while all feet slide.
TEST(PlantPhysics, SlopeWithLowFrictionSlides) {
  const bridge::LoadedBridge loaded = hyq({"sim.terrain=terrain_slope30_mu03.yaml"});
  const JointVector q = slope_posture(loaded);
  auto driver = make_driver(loaded, on_slope(loaded, q));
  HalState state;
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(pd_tick(*driver, q, state)) << driver->last_error();
  const Eigen::Vector3d p0 = driver->ground_truth().p_WB;
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(pd_tick(*driver, q, state)) << driver->last_error();
  const Eigen::Vector3d p1 = driver->ground_truth().p_WB;
  const Eigen::Vector3d v1 = driver->ground_truth().v_WB;
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(pd_tick(*driver, q, state)) << driver->last_error();
  const Eigen::Vector3d v2 = driver->ground_truth().v_WB;
  const Eigen::Vector3d downhill(-std::cos(std::numbers::pi / 6), 0.0, -std::sin(std::numbers::pi / 6));
  EXPECT_GT((p1 - p0).dot(downhill), 0.1);
  const double a = (v2 - v1).dot(downhill) / 0.5;
  const double expected = 9.81 * (std::sin(std::numbers::pi / 6) - 0.3 * std::cos(std::numbers::pi / 6));
  EXPECT_NEAR(a, expected, 0.1 * expected);
  for (Leg leg : kLegs) EXPECT_GT(driver->ground_truth().v_slip_W[index(leg)].norm(), 0.1) << kLegNames[index(leg)];
}

// Base trajectory of a 2 cm drop and landing under joint PD over 1 s: the worst distance
// between CVODE with `sets` and RK4 at 0.1 ms (10 steps per tick; itself within 1e-9 m of RK4 at
// 25 µs).
double drop_error_against_rk4(const std::vector<std::string>& sets) {
  std::vector<std::string> all{"sim.poses.standing.clearance_m=0.02"};
  all.insert(all.end(), sets.begin(), sets.end());
  const bridge::LoadedBridge loaded = hyq(all);
  SimConfig oracle_config = loaded.config.sim;
  oracle_config.rk4_step_s = 1e-4;
  auto cvode = make_driver(loaded, loaded.config.sim);
  auto oracle = make_driver(loaded, oracle_config);
  HalState a, b;
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    EXPECT_TRUE(pd_tick(*cvode, loaded.config.standing_q_rad, a)) << cvode->last_error();
    EXPECT_TRUE(pd_tick(*oracle, loaded.config.standing_q_rad, b)) << oracle->last_error();
    worst = std::max(worst, (cvode->ground_truth().p_WB - oracle->ground_truth().p_WB).norm());
  }
  return worst;
}

// The shipped tolerances (relative 1e-4) keep the landing within 0.2 mm of the oracle (measured:
// 0.06 mm, most of it at the impact), and the error falls with the tolerance (measured: 3.2 µm
// at relative 1e-6).
TEST(PlantPhysics, IntegratorAgreesWithRk4OracleAndConverges) {
  const double shipped = drop_error_against_rk4({});
  const double tight = drop_error_against_rk4({"sim.tolerances.relative=1e-6", "sim.tolerances.position=1e-8",
                                               "sim.tolerances.velocity=1e-6", "sim.tolerances.anchor_m=1e-8"});
  EXPECT_LT(shipped, 2e-4);
  EXPECT_LT(tight, 1e-5);
  EXPECT_LT(tight, 0.2 * shipped);
  RecordProperty("shipped_error_m", scientific(shipped));
  RecordProperty("tight_error_m", scientific(tight));
}

}  // namespace
}  // namespace groove::sim
