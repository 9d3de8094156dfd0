// Sensor models: ideal pass-through, bias, noise statistics, reproducible seeding, no allocation.
#include "groove/sim/sensor_model.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "groove/testing/allocation_counter.hpp"

namespace groove::sim {
namespace {

JointVector ramp(double scale) {
  JointVector v;
  for (int j = 0; j < kNumJoints; ++j) v[j] = scale * (j - 4);
  return v;
}

TEST(SensorModel, IdealByDefault) {
  SensorModel sensors(JointSensorNoise{}, ImuNoise{}, 1);
  HalState s;
  sensors.measure_joints(ramp(0.1), ramp(0.5), ramp(3.0), s);
  EXPECT_EQ(s.q_rad, ramp(0.1));
  EXPECT_EQ(s.qd_rad_s, ramp(0.5));
  EXPECT_EQ(s.tau_measured_Nm, ramp(3.0));
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const ImuReading imu = sensors.measure_imu(q, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0, 0, 9.81));
  EXPECT_TRUE(imu.q_WI.isApprox(q, 1e-15));
  EXPECT_EQ(imu.w_I, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(imu.specific_force_I, Eigen::Vector3d(0, 0, 9.81));
}

TEST(SensorModel, BiasesAreAdded) {
  JointSensorNoise joints;
  joints.q_bias_rad[3] = 0.01;
  joints.tau_bias_Nm[11] = -2.0;
  ImuNoise imu;
  imu.gyro_bias_rad_s = Eigen::Vector3d(0.001, -0.002, 0.003);
  imu.accel_bias_m_s2 = Eigen::Vector3d(0.05, 0.0, -0.1);
  imu.orientation_bias_rad = Eigen::Vector3d(0.0, 0.0, 0.02);  // 0.02 rad yaw offset
  SensorModel sensors(joints, imu, 1);
  HalState s;
  sensors.measure_joints(JointVector::Zero(), JointVector::Zero(), JointVector::Zero(), s);
  EXPECT_DOUBLE_EQ(s.q_rad[3], 0.01);
  EXPECT_DOUBLE_EQ(s.tau_measured_Nm[11], -2.0);
  EXPECT_DOUBLE_EQ(s.q_rad[2], 0.0);
  const ImuReading r = sensors.measure_imu(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                                           Eigen::Vector3d(0, 0, 9.81));
  EXPECT_TRUE(r.w_I.isApprox(imu.gyro_bias_rad_s));
  EXPECT_TRUE(r.specific_force_I.isApprox(Eigen::Vector3d(0.05, 0.0, 9.71)));
  EXPECT_NEAR(r.q_WI.angularDistance(Eigen::Quaterniond::Identity()), 0.02, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(r.q_WI).axis().z(), 1.0, 1e-12);
}

TEST(SensorModel, NoiseHasTheConfiguredMeanAndStandardDeviation) {
  JointSensorNoise joints;
  joints.q_stddev_rad.setConstant(1e-3);
  joints.q_bias_rad[0] = 5e-4;
  joints.tau_stddev_Nm[6] = 0.5;
  ImuNoise imu;
  imu.gyro_stddev_rad_s = Eigen::Vector3d(0.01, 0.02, 0.03);
  imu.accel_stddev_m_s2 = Eigen::Vector3d::Constant(0.1);
  SensorModel sensors(joints, imu, 42);
  constexpr int kSamples = 200000;
  double sum_q0 = 0, sum_q0_sq = 0, sum_tau = 0, sum_tau_sq = 0, sum_gz = 0, sum_gz_sq = 0;
  double sum_cross = 0;  // q[1]·q[2]: independent channels
  HalState s;
  for (int i = 0; i < kSamples; ++i) {
    sensors.measure_joints(JointVector::Zero(), JointVector::Zero(), JointVector::Zero(), s);
    const ImuReading r = sensors.measure_imu(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                                             Eigen::Vector3d::Zero());
    sum_q0 += s.q_rad[0];
    sum_q0_sq += s.q_rad[0] * s.q_rad[0];
    sum_tau += s.tau_measured_Nm[6];
    sum_tau_sq += s.tau_measured_Nm[6] * s.tau_measured_Nm[6];
    sum_gz += r.w_I.z();
    sum_gz_sq += r.w_I.z() * r.w_I.z();
    sum_cross += s.q_rad[1] * s.q_rad[2];
  }
  const auto mean = [](double sum) { return sum / kSamples; };
  const auto stddev = [&](double sum, double sum_sq) {
    return std::sqrt(sum_sq / kSamples - mean(sum) * mean(sum));
  };
  // The sample mean's standard error is σ/√N ≈ σ · 0.0022: allow 5 of them.
  EXPECT_NEAR(mean(sum_q0), 5e-4, 5 * 1e-3 / std::sqrt(kSamples));
  EXPECT_NEAR(stddev(sum_q0, sum_q0_sq), 1e-3, 0.01 * 1e-3);
  EXPECT_NEAR(mean(sum_tau), 0.0, 5 * 0.5 / std::sqrt(kSamples));
  EXPECT_NEAR(stddev(sum_tau, sum_tau_sq), 0.5, 0.01 * 0.5);
  EXPECT_NEAR(mean(sum_gz), 0.0, 5 * 0.03 / std::sqrt(kSamples));
  EXPECT_NEAR(stddev(sum_gz, sum_gz_sq), 0.03, 0.01 * 0.03);
  EXPECT_NEAR(mean(sum_cross) / (1e-3 * 1e-3), 0.0, 5.0 / std::sqrt(kSamples))
      << "channels are uncorrelated";
}

TEST(SensorModel, OrientationNoiseIsASmallRotationOfTheConfiguredSize) {
  ImuNoise imu;
  imu.orientation_stddev_rad = Eigen::Vector3d::Constant(0.01);
  SensorModel sensors(JointSensorNoise{}, imu, 7);
  const Eigen::Quaterniond truth(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()));
  double sum_sq = 0.0;
  constexpr int kSamples = 50000;
  for (int i = 0; i < kSamples; ++i) {
    const ImuReading r = sensors.measure_imu(truth, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    ASSERT_NEAR(r.q_WI.norm(), 1.0, 1e-12);
    const double angle = r.q_WI.angularDistance(truth);
    sum_sq += angle * angle;
  }
  // The rotation-vector error has 3 independent axes of σ: E[angle²] = 3 σ².
  EXPECT_NEAR(sum_sq / kSamples, 3.0 * 1e-4, 0.02 * 3.0 * 1e-4);
}

TEST(SensorModel, SameSeedSameSequenceOtherSeedOtherSequence) {
  JointSensorNoise joints;
  joints.qd_stddev_rad_s.setConstant(0.05);
  ImuNoise imu;
  imu.accel_stddev_m_s2 = Eigen::Vector3d::Constant(0.2);
  const auto run = [&](std::uint64_t seed) {
    SensorModel sensors(joints, imu, seed);
    HalState s;
    double acc = 0.0;
    std::vector<double> trace;
    for (int i = 0; i < 100; ++i) {
      sensors.measure_joints(JointVector::Zero(), JointVector::Zero(), JointVector::Zero(), s);
      trace.push_back(s.qd_rad_s[7]);
      acc += sensors.measure_imu(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                                 Eigen::Vector3d::Zero()).specific_force_I.x();
    }
    trace.push_back(acc);
    return trace;
  };
  EXPECT_EQ(run(123), run(123));
  EXPECT_NE(run(123), run(124));
}

TEST(SensorModel, RejectsNegativeOrNonFiniteNoise) {
  JointSensorNoise joints;
  joints.tau_stddev_Nm[4] = -1.0;
  try {
    SensorModel(joints, ImuNoise{}, 0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tau_stddev_Nm[4]"), std::string::npos) << e.what();
  }
  ImuNoise imu;
  imu.gyro_bias_rad_s.x() = std::nan("");
  EXPECT_THROW(SensorModel(JointSensorNoise{}, imu, 0), std::invalid_argument);
}

TEST(SensorModel, SamplingDoesNotAllocate) {
  JointSensorNoise joints;
  joints.q_stddev_rad.setConstant(1e-3);
  ImuNoise imu;
  imu.orientation_stddev_rad.setConstant(1e-3);
  imu.gyro_stddev_rad_s.setConstant(1e-3);
  SensorModel sensors(joints, imu, 3);
  HalState s;
  const groove::testing::AllocationCounter allocations;
  for (int i = 0; i < 1000; ++i) {
    sensors.measure_joints(JointVector::Zero(), JointVector::Zero(), JointVector::Zero(), s);
    s.imu = sensors.measure_imu(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                                Eigen::Vector3d::Zero());
  }
  EXPECT_EQ(allocations.count(), 0u);
}

}  // namespace
}  // namespace groove::sim
