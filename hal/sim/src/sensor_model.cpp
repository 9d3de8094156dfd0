#include "groove/sim/sensor_model.hpp"

#include <stdexcept>
#include <string>

namespace groove::sim {

namespace {

template <typename Vec>
void require_valid(const Vec& bias, const Vec& stddev, const char* bias_name,
                   const char* stddev_name) {
  for (int i = 0; i < bias.size(); ++i) {
    if (!std::isfinite(bias[i])) {
      throw std::invalid_argument(std::string("sensor noise ") + bias_name + "[" +
                                  std::to_string(i) + "] = " + std::to_string(bias[i]) +
                                  ": must be finite");
    }
    if (!(stddev[i] >= 0.0) || !std::isfinite(stddev[i])) {
      throw std::invalid_argument(std::string("sensor noise ") + stddev_name + "[" +
                                  std::to_string(i) + "] = " + std::to_string(stddev[i]) +
                                  ": must be finite and >= 0");
    }
  }
}

}  // namespace

SensorModel::SensorModel(const JointSensorNoise& joints, const ImuNoise& imu, std::uint64_t seed)
    : joints_(joints), imu_(imu), engine_(seed) {
  require_valid(joints.q_bias_rad, joints.q_stddev_rad, "q_bias_rad", "q_stddev_rad");
  require_valid(joints.qd_bias_rad_s, joints.qd_stddev_rad_s, "qd_bias_rad_s", "qd_stddev_rad_s");
  require_valid(joints.tau_bias_Nm, joints.tau_stddev_Nm, "tau_bias_Nm", "tau_stddev_Nm");
  require_valid(imu.orientation_bias_rad, imu.orientation_stddev_rad, "orientation_bias_rad",
                "orientation_stddev_rad");
  require_valid(imu.gyro_bias_rad_s, imu.gyro_stddev_rad_s, "gyro_bias_rad_s", "gyro_stddev_rad_s");
  require_valid(imu.accel_bias_m_s2, imu.accel_stddev_m_s2, "accel_bias_m_s2", "accel_stddev_m_s2");
}

template <typename Vec>
void SensorModel::corrupt(Vec& value, const Vec& bias, const Vec& stddev) {
  for (int i = 0; i < value.size(); ++i) {
    value[i] += bias[i];
    if (stddev[i] > 0.0) value[i] += stddev[i] * unit_normal_(engine_);
  }
}

void SensorModel::measure_joints(const JointVector& q_rad, const JointVector& qd_rad_s,
                                 const JointVector& tau_Nm, HalState& state) {
  state.q_rad = q_rad;
  state.qd_rad_s = qd_rad_s;
  state.tau_measured_Nm = tau_Nm;
  corrupt(state.q_rad, joints_.q_bias_rad, joints_.q_stddev_rad);
  corrupt(state.qd_rad_s, joints_.qd_bias_rad_s, joints_.qd_stddev_rad_s);
  corrupt(state.tau_measured_Nm, joints_.tau_bias_Nm, joints_.tau_stddev_Nm);
}

ImuReading SensorModel::measure_imu(const Eigen::Quaterniond& q_WI, const Eigen::Vector3d& w_I,
                                    const Eigen::Vector3d& specific_force_I) {
  ImuReading r;
  Eigen::Vector3d rotation_error_I = Eigen::Vector3d::Zero();
  corrupt(rotation_error_I, imu_.orientation_bias_rad, imu_.orientation_stddev_rad);
  const double angle = rotation_error_I.norm();
  const Eigen::Quaterniond error =
      angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_error_I / angle))
                  : Eigen::Quaterniond::Identity();
  r.q_WI = (q_WI * error).normalized();
  r.w_I = w_I;
  corrupt(r.w_I, imu_.gyro_bias_rad_s, imu_.gyro_stddev_rad_s);
  r.specific_force_I = specific_force_I;
  corrupt(r.specific_force_I, imu_.accel_bias_m_s2, imu_.accel_stddev_m_s2);
  return r;
}

}  // namespace groove::sim
