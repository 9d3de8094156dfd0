// SimDriver as a RobotDriver: lifecycle and timing, bit-identical lockstep runs through the
// SafetyLayer, disturbances, the resting start, and no allocation per tick.
#include "groove/sim/sim_driver.hpp"

#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "groove/driver/safety_layer.hpp"
#include "groove/sim/disturbance_yaml.hpp"
#include "groove/testing/allocation_counter.hpp"
#include "hyq_sim.hpp"

namespace groove::sim {
namespace {

using testing::hyq;
using testing::kPeriod;
using testing::make_driver;

Disturbance named(const char* body, const Eigen::Vector3d& force_W, double duration_s) {
  Disturbance d;
  std::snprintf(d.body.data(), d.body.size(), "%s", body);
  d.force_W = force_W;
  d.duration_s = duration_s;
  return d;
}

TEST(SimDriver, TimePassesInWriteAndStampsAreSimulatedTime) {
  const bridge::LoadedBridge loaded = hyq();
  SimDriver driver(loaded.model, loaded.joint_map, loaded.config.sim);
  HalState state;
  EXPECT_EQ(driver.read(state), driver::DriverStatus::kNotActive);
  EXPECT_EQ(driver.configure({kPeriod, "plant.yaml"}), driver::DriverStatus::kInvalidConfig);
  EXPECT_NE(driver.last_error().find("SimConfig"), std::string_view::npos) << driver.last_error();
  ASSERT_EQ(driver.configure({kPeriod, ""}), driver::DriverStatus::kOk);
  ASSERT_EQ(driver.activate(), driver::DriverStatus::kOk);
  driver::TorqueCommand command;
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(driver.read(state), driver::DriverStatus::kOk);
    EXPECT_EQ(state.stamp_ns, k * 1'000'000);
    ASSERT_EQ(driver.read(state), driver::DriverStatus::kOk);  // reading again does not advance
    EXPECT_EQ(state.stamp_ns, k * 1'000'000);
    ASSERT_EQ(driver.write(command), driver::DriverStatus::kOk);
  }
  EXPECT_EQ(driver.ticks(), 3u);
  EXPECT_DOUBLE_EQ(driver.time_s(), 3 * kPeriod);
  // Standing pose: the base starts at FACTS.md §5.1's 0.5957 m with the spheres touching.
  ASSERT_EQ(driver.deactivate(), driver::DriverStatus::kOk);
  ASSERT_EQ(driver.configure({kPeriod, ""}), driver::DriverStatus::kOk);
  ASSERT_EQ(driver.activate(), driver::DriverStatus::kOk);
  ASSERT_EQ(driver.read(state), driver::DriverStatus::kOk);
  EXPECT_NEAR(driver.ground_truth().p_WB.z(), 0.5957, 5e-4);
  EXPECT_EQ(driver.ticks(), 0u) << "configure restarts the simulation";
}

// The lockstep loop of the bridge without DDS: SafetyLayer in front of the driver, a joint-PD
// controller answering every tick, noisy sensors, an activation request at tick 5 and a push.
std::vector<HalState> lockstep_run(const bridge::LoadedBridge& loaded, int ticks) {
  SimConfig config = loaded.config.sim;
  config.joint_noise.q_stddev_rad.setConstant(1e-4);
  config.joint_noise.qd_stddev_rad_s.setConstant(1e-2);
  config.imu_noise.gyro_stddev_rad_s.setConstant(1e-3);
  config.imu_noise.accel_stddev_m_s2.setConstant(1e-2);
  config.disturbances.push_back({0.3, named("trunk", {0.0, 80.0, 0.0}, 0.1)});
  auto driver = make_driver(loaded, config);
  driver::SafetyLayer safety(loaded.config.safety);
  std::vector<HalState> states;
  HalState state;
  JointCommand command;
  command.q_des_rad = loaded.config.standing_q_rad;
  command.kp_Nm_rad.setConstant(testing::kKp);
  command.kd_Nm_s_rad.setConstant(testing::kKd);
  const ModeRequest activate = ModeRequest::kActivate;
  for (int k = 0; k < ticks; ++k) {
    EXPECT_EQ(driver->read(state), driver::DriverStatus::kOk);
    state.tick = static_cast<std::uint64_t>(k);
    states.push_back(state);
    command.tick = state.tick;
    driver::SafetyInputs inputs{&command, {}, false};
    if (k == 5) inputs.mode_requests = {&activate, 1};
    const driver::SafetyOutput& out = safety.step(state, inputs);
    EXPECT_EQ(driver->write(out.torque), driver::DriverStatus::kOk) << driver->last_error();
  }
  EXPECT_EQ(safety.mode(), HalMode::kActive);
  return states;
}

bool bit_identical(const HalState& a, const HalState& b) {
  const auto same = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return a.tick == b.tick && a.stamp_ns == b.stamp_ns && same(a.q_rad, b.q_rad) && same(a.qd_rad_s, b.qd_rad_s) &&
         same(a.tau_measured_Nm, b.tau_measured_Nm) && same(a.imu.q_WI.coeffs(), b.imu.q_WI.coeffs()) &&
         same(a.imu.w_I, b.imu.w_I) && same(a.imu.specific_force_I, b.imu.specific_force_I);
}

TEST(SimDriver, TwoLockstepRunsAreBitIdentical) {
  const bridge::LoadedBridge loaded = hyq();
  const std::vector<HalState> first = lockstep_run(loaded, 1000);
  const std::vector<HalState> second = lockstep_run(loaded, 1000);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t k = 0; k < first.size(); ++k) ASSERT_TRUE(bit_identical(first[k], second[k])) << "tick " << k;
  // The run is not trivially static: the push moved the robot.
  EXPECT_GT((first.back().q_rad - first.front().q_rad).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(SimDriver, DisturbancesPushTheBaseAndExpire) {
  const bridge::LoadedBridge loaded = hyq();
  auto driver = make_driver(loaded, loaded.config.sim);
  EXPECT_EQ(driver->add_disturbance(named("no_such_link", {1.0, 0.0, 0.0}, 0.1)), DisturbanceStatus::kUnknownBody);
  EXPECT_EQ(driver->add_disturbance(named("trunk", {1.0, 0.0, 0.0}, 0.0)), DisturbanceStatus::kInvalid);
  EXPECT_EQ(driver->add_disturbance(named("trunk", {NAN, 0.0, 0.0}, 0.1)), DisturbanceStatus::kInvalid);
  HalState state;
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(testing::pd_tick(*driver, loaded.config.standing_q_rad, state));
  ASSERT_EQ(driver->add_disturbance(named("trunk", {0.0, 150.0, 0.0}, 0.05)), DisturbanceStatus::kOk);
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(testing::pd_tick(*driver, loaded.config.standing_q_rad, state));
  EXPECT_GT(driver->ground_truth().v_WB.y(), 0.02) << "pushed towards +y";
  ASSERT_TRUE(testing::pd_tick(*driver, loaded.config.standing_q_rad, state));
  EXPECT_EQ(driver->active_disturbances(), 0u) << "expired after 50 ms";
  for (std::size_t i = 0; i < SimDriver::kMaxActiveDisturbances; ++i) {
    ASSERT_EQ(driver->add_disturbance(named("lf_foot", {0.0, 0.0, 1.0}, 1.0)), DisturbanceStatus::kOk);
  }
  EXPECT_EQ(driver->add_disturbance(named("lf_foot", {0.0, 0.0, 1.0}, 1.0)), DisturbanceStatus::kTooMany);
}

TEST(SimDriver, DisturbanceScheduleFilesAreValidated) {
  const auto schedule = parse_disturbance_yaml(
      "disturbances:\n  - {body: trunk, start_s: 2.0, duration_s: 0.1, force: [0, 150, 0]}\n", "push.yaml");
  ASSERT_EQ(schedule.size(), 1u);
  EXPECT_STREQ(schedule[0].disturbance.body.data(), "trunk");
  EXPECT_EQ(schedule[0].disturbance.force_W, Eigen::Vector3d(0, 150, 0));
  EXPECT_EQ(schedule[0].disturbance.torque_W, Eigen::Vector3d::Zero());
  try {
    parse_disturbance_yaml("disturbances:\n  - {body: trunk, start_s: 1, duration_s: -1, force: [0, 0, 0]}\n",
                           "bad.yaml");
    FAIL() << "a negative duration must be rejected";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2: key 'disturbances[0].duration_s': value -1 is outside (0, inf]"), std::string::npos) << e.what();
  }
  // A link the model lacks is rejected when the driver is built.
  const bridge::LoadedBridge loaded = hyq();
  SimConfig config = loaded.config.sim;
  config.disturbances.push_back({1.0, named("wing", {0, 0, 1}, 0.1)});
  EXPECT_THROW(SimDriver(loaded.model, loaded.joint_map, config), std::invalid_argument);
}

// The resting start: legs folded, feet on the ground, joints only damped (the SafetyLayer's
// idle mode). The robot sinks onto its joint stops and comes to rest, without a NaN.
TEST(SimDriver, RestingStartSettlesUnderDamping) {
  const bridge::LoadedBridge loaded = hyq({"bridge.start=resting"});
  ASSERT_EQ(loaded.config.start, bridge::StartPose::kResting);
  auto driver = make_driver(loaded, loaded.config.sim);
  driver::SafetyLayer safety(loaded.config.safety);
  HalState state;
  for (int k = 0; k < 3000; ++k) {
    ASSERT_EQ(driver->read(state), driver::DriverStatus::kOk);
    state.tick = static_cast<std::uint64_t>(k);
    ASSERT_TRUE(state.q_rad.allFinite() && state.qd_rad_s.allFinite());
    const driver::SafetyOutput& out = safety.step(state, {});
    ASSERT_EQ(out.status.mode, HalMode::kIdle);
    ASSERT_EQ(driver->write(out.torque), driver::DriverStatus::kOk) << driver->last_error();
  }
  EXPECT_LT(state.qd_rad_s.cwiseAbs().maxCoeff(), 0.01);
  EXPECT_LT(driver->ground_truth().v_WB.norm(), 0.01);
  for (Leg leg : kLegs) EXPECT_TRUE(driver->ground_truth().foot_contact[index(leg)]) << kLegNames[index(leg)];
}

TEST(SimDriver, ReadAndWriteDoNotAllocate) {
  const bridge::LoadedBridge loaded = hyq();
  auto driver = make_driver(loaded, loaded.config.sim);
  HalState state;
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(testing::pd_tick(*driver, loaded.config.standing_q_rad, state));
  const Disturbance push = named("trunk", {0.0, 50.0, 0.0}, 0.02);
  groove::testing::AllocationCounter allocations;
  ASSERT_EQ(driver->add_disturbance(push), DisturbanceStatus::kOk);
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(testing::pd_tick(*driver, loaded.config.standing_q_rad, state));
  EXPECT_EQ(allocations.count(), 0u);
}

}  // namespace
}  // namespace groove::sim
