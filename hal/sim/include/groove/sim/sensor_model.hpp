#pragma once
// What the simulated robot's sensors report, from the plant's true values: per channel a
// constant bias plus white Gaussian noise, y = x + b + σ n with n ~ N(0, 1), drawn from one
// seeded std::mt19937_64 so a run is reproducible from its seed. Channels with σ = 0 draw
// nothing, so the sequence depends on the seed and on which channels are noisy.
//
//   encoders        q (rad) and q̇ (rad/s), per joint, project order
//   joint torques   τ (N m), per joint: the actuator's output torque (what HyQ's load cells see),
//                   before joint friction and limit stops
//   IMU             orientation q_WI: the true one rotated in the IMU frame by
//                   exp(bias + σ n) (rotation vector, rad); gyro w_I (rad/s) and
//                   accelerometer specific force (m/s², a − g in the IMU frame), per axis
//
// Everything per sample is allocation-free (the engine and the normal distribution keep their
// state inline).

#include <cstdint>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "groove/types/hal.hpp"

namespace groove::sim {

struct JointSensorNoise {
  JointVector q_bias_rad{JointVector::Zero()};
  JointVector q_stddev_rad{JointVector::Zero()};
  JointVector qd_bias_rad_s{JointVector::Zero()};
  JointVector qd_stddev_rad_s{JointVector::Zero()};
  JointVector tau_bias_Nm{JointVector::Zero()};
  JointVector tau_stddev_Nm{JointVector::Zero()};
};

struct ImuNoise {
  Eigen::Vector3d orientation_bias_rad{Eigen::Vector3d::Zero()};    // rotation vector, IMU frame
  Eigen::Vector3d orientation_stddev_rad{Eigen::Vector3d::Zero()};
  Eigen::Vector3d gyro_bias_rad_s{Eigen::Vector3d::Zero()};
  Eigen::Vector3d gyro_stddev_rad_s{Eigen::Vector3d::Zero()};
  Eigen::Vector3d accel_bias_m_s2{Eigen::Vector3d::Zero()};
  Eigen::Vector3d accel_stddev_m_s2{Eigen::Vector3d::Zero()};
};

class SensorModel {
 public:
  // Throws std::invalid_argument naming the field for a non-finite value or a negative σ.
  SensorModel(const JointSensorNoise& joints, const ImuNoise& imu, std::uint64_t seed);

  // Fills state.q_rad, qd_rad_s and tau_measured_Nm from the true values.
  void measure_joints(const JointVector& q_rad, const JointVector& qd_rad_s,
                      const JointVector& tau_Nm, HalState& state);
  // The IMU reading from the true orientation, angular velocity and specific force.
  ImuReading measure_imu(const Eigen::Quaterniond& q_WI, const Eigen::Vector3d& w_I,
                         const Eigen::Vector3d& specific_force_I);

 private:
  template <typename Vec>
  void corrupt(Vec& value, const Vec& bias, const Vec& stddev);

  JointSensorNoise joints_;
  ImuNoise imu_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
};

}  // namespace groove::sim
