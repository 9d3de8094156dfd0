// The simulated plant differing from the controllers' model (bridge.yaml sim.payload.*,
// sim.model_error.*, sim.actuators.coulomb_*, sim.noise.latency_ticks): each one checked through
// the physics it must produce, and each key's validation.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "groove/model/urdf.hpp"
#include "groove/testing/allocation_counter.hpp"
#include "hyq_sim.hpp"

namespace groove::sim {
namespace {

using testing::hyq;
using testing::kPeriod;
using testing::make_driver;
using testing::pd_tick;

constexpr double kScale = 1.2;
constexpr double kPayload_kg = 10.0;

std::vector<std::string> mismatch_sets(const char* offset) {
  return {"sim.model_error.mass_scale=1.2", "sim.payload.mass_kg=10", std::string("sim.payload.com_offset_m=") + offset};
}

// The plant weighs scale·m + payload (the controllers' model still m); standing under joint PD,
// the true vertical contact forces carry exactly that weight. The payload's offset moves the CoM by
// payload · R_WB · offset / total mass.
TEST(PlantMismatch, PayloadAndMassScaleAreTheWeightTheFeetCarry) {
  const bridge::LoadedBridge shipped = hyq();
  const bridge::LoadedBridge loaded = hyq(mismatch_sets("[0.05, -0.03, 0.04]"));
  const double m_urdf = shipped.model.total_mass();
  const double m_true = kScale * m_urdf + kPayload_kg;
  EXPECT_EQ(loaded.model.total_mass(), m_urdf) << "the loaded (controllers') model is the URDF's";
  auto driver = make_driver(loaded, loaded.config.sim);
  EXPECT_NEAR(driver->plant().model().total_mass(), m_true, 1e-12 * m_true);

  // The same plant with the payload on the trunk's CoM: at tick 0 both stand in the same pose.
  auto centred = make_driver(loaded, hyq(mismatch_sets("[0, 0, 0]")).config.sim);
  HalState state;
  ASSERT_EQ(driver->read(state), driver::DriverStatus::kOk);
  ASSERT_EQ(centred->read(state), driver::DriverStatus::kOk);
  const GroundTruth& truth = driver->ground_truth();
  const Eigen::Vector3d expected_shift = kPayload_kg * (truth.q_WB * Eigen::Vector3d(0.05, -0.03, 0.04)) / m_true;
  EXPECT_LT((truth.p_WC - centred->ground_truth().p_WC - expected_shift).norm(), 1e-12)
      << "shift " << (truth.p_WC - centred->ground_truth().p_WC).transpose() << ", expected " << expected_shift.transpose();

  // Standing under the tests' joint PD (no gravity compensation: it sags, the URDF robot too).
  const double z0 = truth.p_WB.z();
  for (int k = 0; k < 3000; ++k) {
    ASSERT_TRUE(pd_tick(*driver, loaded.config.standing_q_rad, state)) << driver->last_error();
  }
  ASSERT_EQ(driver->read(state), driver::DriverStatus::kOk);
  const double weight = m_true * loaded.model.gravity().norm();
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (Leg leg : kLegs) {
    EXPECT_TRUE(driver->ground_truth().foot_contact[index(leg)]) << kLegNames[index(leg)];
    total += driver->ground_truth().f_W[index(leg)];
  }
  EXPECT_NEAR(total.z(), weight, 0.005 * weight) << "URDF weight " << m_urdf * loaded.model.gravity().norm() << " N";
  EXPECT_LT(driver->ground_truth().v_WB.norm(), 1e-3) << "at rest";
  RecordProperty("vertical_force_error", std::to_string(total.z() / weight - 1.0));
  RecordProperty("sag_m", std::to_string(z0 - driver->ground_truth().p_WB.z()));
}

// Twelve independent turntables (a disc on a vertical axis each, fixed base, no gravity torque):
// the simplest plant in which one joint's Coulomb friction acts alone.
std::string turntables_urdf() {
  std::string xml = R"(<robot name="turntables"><link name="base"><inertial><mass value="1"/>
    <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>)";
  for (int i = 0; i < kNumJoints; ++i) {
    const std::string n = std::to_string(i);
    xml += R"(<joint name="j)" + n + R"(" type="revolute"><parent link="base"/><child link="disc)" + n +
           R"("/><origin xyz=")" + std::to_string(0.5 * i) + R"( 0 0"/><axis xyz="0 0 1"/>
           <limit effort="100" lower="-1000" upper="1000" velocity="100"/></joint>
           <link name="disc)" + n + R"("><inertial><mass value="1"/>
           <inertia ixx="0.01" iyy="0.01" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
           <collision><geometry><sphere radius="0.02"/></geometry></collision></link>)";
  }
  return xml + "</robot>";
}

// A disc spun up and left to coast decelerates at c / I_zz, whichever way it turns, and comes to
// rest without turning back.
TEST(PlantMismatch, CoulombFrictionDeceleratesAFreeJointAtCOverI) {
  constexpr double kCoulomb_Nm = 0.5;
  constexpr double kIzz = 0.02;
  const model::Model model = model::parse_urdf(turntables_urdf(), "turntables", {.fixed_base = true});
  model::JointMapSpec map{"turntables", {}, {"disc0", "disc1", "disc2", "disc3"}};
  for (int i = 0; i < kNumJoints; ++i) map.joints[static_cast<std::size_t>(i)] = std::string("j").append(std::to_string(i));
  SimConfig config = hyq({"sim.actuators.coulomb_friction_Nm=0.5"}).config.sim;
  config.terrain = Terrain({Surface::plane("ceiling", {0.0, 0.0, 100.0}, -Eigen::Vector3d::UnitZ(), 0.8)});
  config.plant.actuators.tau_max_Nm.setConstant(100.0);
  config.plant.actuators.q_min_rad.setConstant(-1e3);
  config.plant.actuators.q_max_rad.setConstant(1e3);
  config.plant.actuators.viscous_friction_Nm_s_rad.setZero();
  config.initial_pose.q_rad.setZero();
  SimDriver driver(model, map, config);
  ASSERT_EQ(driver.configure({kPeriod, ""}), driver::DriverStatus::kOk);
  ASSERT_EQ(driver.activate(), driver::DriverStatus::kOk);

  // Spin-up: ±2 N m for 0.2 s (even joints forwards, odd backwards) to ±15 rad/s, then coast.
  JointVector direction;
  for (int j = 0; j < kNumJoints; ++j) direction[j] = j % 2 == 0 ? 1.0 : -1.0;
  HalState state;
  driver::TorqueCommand command;
  JointVector qd_start = JointVector::Zero();
  JointVector qd_min_along = JointVector::Constant(1e9);  // the smallest velocity along `direction`
  for (int k = 0; k <= 1500; ++k) {
    ASSERT_EQ(driver.read(state), driver::DriverStatus::kOk);
    if (k == 250) qd_start = state.qd_rad_s;
    if (k == 200) {
      // Friction against the drive as well: (2 − c) / I · 0.2 s, less the regularisation's start-up
      // deficit (c/I · ε/a · ln 2 at most, 2.3 mrad/s at a = 75 rad/s²).
      for (int j = 0; j < kNumJoints; ++j) {
        EXPECT_NEAR(state.qd_rad_s[j] * direction[j], (2.0 - kCoulomb_Nm) / kIzz * 0.2, 3e-3) << j;
      }
    }
    if (k == 450) {
      const JointVector deceleration = (qd_start - state.qd_rad_s).cwiseProduct(direction) / 0.2;
      for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(deceleration[j], kCoulomb_Nm / kIzz, 1e-3 * kCoulomb_Nm / kIzz) << j;
    }
    if (k > 200) qd_min_along = qd_min_along.cwiseMin(state.qd_rad_s.cwiseProduct(direction));
    command.tau_Nm = k < 200 ? JointVector(2.0 * direction) : JointVector::Zero();
    ASSERT_EQ(driver.write(command), driver::DriverStatus::kOk) << driver.last_error();
  }
  // 15 rad/s at 25 rad/s² stops after 0.6 s; 0.7 s later every disc is at rest and none turned back.
  // (1e-4 rad/s: the velocities' absolute integration tolerance.)
  EXPECT_LT(state.qd_rad_s.cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_GT(qd_min_along.minCoeff(), -1e-4);
}

// latency_ticks = 2: hal/state at tick k is what the undelayed driver measured at tick k − 2 (ticks
// 0 and 1: tick 0's), stamped t_k; ground truth is not delayed. Both run the same commands, so their
// plants are identical.
TEST(PlantMismatch, SensorLatencyDeliversTheSampleOfTickKMinusL) {
  const bridge::LoadedBridge loaded = hyq();
  auto prompt = make_driver(loaded, loaded.config.sim);
  auto late = make_driver(loaded, hyq({"sim.noise.latency_ticks=2"}).config.sim);
  std::vector<HalState> measured;
  HalState state, delayed;
  driver::TorqueCommand command;
  for (int k = 0; k < 300; ++k) {
    ASSERT_EQ(prompt->read(state), driver::DriverStatus::kOk);
    ASSERT_EQ(late->read(delayed), driver::DriverStatus::kOk);
    measured.push_back(state);
    const HalState& expected = measured[static_cast<std::size_t>(std::max(k - 2, 0))];
    EXPECT_EQ(delayed.q_rad, expected.q_rad) << "tick " << k;
    EXPECT_EQ(delayed.qd_rad_s, expected.qd_rad_s) << "tick " << k;
    EXPECT_EQ(delayed.imu.specific_force_I, expected.imu.specific_force_I) << "tick " << k;
    EXPECT_EQ(delayed.stamp_ns, state.stamp_ns) << "the delayed sample is the reading of tick " << k;
    EXPECT_EQ(late->ground_truth().p_WB, prompt->ground_truth().p_WB) << "tick " << k;
    // Open loop (the PD of the undelayed readings drives both): the robot sags, q changes every tick.
    command.tau_Nm = 0.3 * (testing::kKp * (loaded.config.standing_q_rad - state.q_rad) - testing::kKd * state.qd_rad_s);
    ASSERT_EQ(prompt->write(command), driver::DriverStatus::kOk);
    ASSERT_EQ(late->write(command), driver::DriverStatus::kOk);
  }
  EXPECT_GT((measured[299].q_rad - measured[297].q_rad).norm(), 1e-6) << "the joints moved: the check means something";
}

TEST(PlantMismatch, ReadAndWriteDoNotAllocate) {
  const bridge::LoadedBridge loaded =
      hyq({"sim.noise.latency_ticks=3", "sim.actuators.coulomb_friction_Nm=1.0", "sim.payload.mass_kg=5"});
  auto driver = make_driver(loaded, loaded.config.sim);
  HalState state;
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(pd_tick(*driver, loaded.config.standing_q_rad, state));
  groove::testing::AllocationCounter allocations;
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(pd_tick(*driver, loaded.config.standing_q_rad, state));
  EXPECT_EQ(allocations.count(), 0u);
}

// Every new key: the error names the file, the key, the value and why.
TEST(PlantMismatch, KeysAreValidated) {
  const struct {
    std::string set;
    std::string expected;
  } cases[] = {
      {"sim.payload.mass_kg=-1", "key 'sim.payload.mass_kg': value -1 is outside [0, 1000]"},
      {"sim.payload.mass_kg=heavy", "key 'sim.payload.mass_kg': value 'heavy' is not a finite number"},
      {"sim.payload.com_offset_m=[0.1, 0.2]",
       "key 'sim.payload.com_offset_m': value '[0.1, 0.2]' is not a list of 3 numbers"},
      {"sim.payload.com_offset_m=[0.1, x, 0]", "key 'sim.payload.com_offset_m[1]': value 'x' is not a finite number"},
      {"sim.model_error.mass_scale=0", "key 'sim.model_error.mass_scale': value 0 is outside [0.01, 100]"},
      {"sim.model_error.mass_scale=-2", "key 'sim.model_error.mass_scale': value -2 is outside [0.01, 100]"},
      {"sim.actuators.coulomb_friction_Nm=-0.1",
       "key 'sim.actuators.coulomb_friction_Nm': value -0.1 is outside [0, 1000]"},
      {"sim.actuators.coulomb_velocity_scale_rad_s=0",
       "key 'sim.actuators.coulomb_velocity_scale_rad_s': value 0 is outside [1e-06, 10]"},
      {"sim.noise.latency_ticks=1.5", "key 'sim.noise.latency_ticks': value '1.5' is not an integer"},
      {"sim.noise.latency_ticks=-1", "key 'sim.noise.latency_ticks': value -1 is outside [0, 1000]"},
  };
  for (const auto& c : cases) {
    try {
      hyq({c.set});
      ADD_FAILURE() << c.set << " was accepted";
    } catch (const std::exception& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("deploy/config/bridge.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find(c.expected), std::string::npos) << what;
    }
  }
  // The same checks on a SimConfig built in code.
  SimConfig config = hyq().config.sim;
  config.mismatch.mass_scale = 0.0;
  EXPECT_THROW(config.validate(), std::invalid_argument);
  config = hyq().config.sim;
  config.mismatch.payload_mass_kg = -1.0;
  EXPECT_THROW(config.validate(), std::invalid_argument);
  config = hyq().config.sim;
  config.sensor_latency_ticks = SimConfig::kMaxSensorLatencyTicks + 1;
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

// The defaults change nothing: the plant's model is the URDF's, bit for bit.
TEST(PlantMismatch, DefaultsLeaveThePlantTheUrdfs) {
  const bridge::LoadedBridge loaded = hyq();
  const model::Model plant = plant_model(loaded.model, loaded.config.sim.mismatch);
  ASSERT_EQ(plant.num_bodies(), loaded.model.num_bodies());
  for (int b = 0; b < plant.num_bodies(); ++b) {
    const auto& a = plant.bodies()[static_cast<std::size_t>(b)].inertia;
    const auto& u = loaded.model.bodies()[static_cast<std::size_t>(b)].inertia;
    EXPECT_EQ(a.mass(), u.mass());
    EXPECT_EQ(a.first_moment(), u.first_moment());
    EXPECT_EQ(a.inertia_about_origin(), u.inertia_about_origin());
  }
  EXPECT_EQ(loaded.config.sim.sensor_latency_ticks, 0);
  EXPECT_EQ(loaded.config.sim.plant.actuators.coulomb_friction_Nm, JointVector::Zero());
}

}  // namespace
}  // namespace groove::sim
