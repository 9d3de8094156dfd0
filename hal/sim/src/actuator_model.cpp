#include "groove/sim/actuator_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace groove::sim {

namespace {

[[noreturn]] void reject(const char* field, int joint, double value, const char* what) {
  std::ostringstream msg;
  msg << "ActuatorConfig." << field;
  if (joint >= 0) msg << "[" << joint << "]";
  msg << " = " << value << ": " << what;
  throw std::invalid_argument(msg.str());
}

}  // namespace

void ActuatorConfig::validate() const {
  for (int j = 0; j < kNumJoints; ++j) {
    if (!(tau_max_Nm[j] > 0.0) || !std::isfinite(tau_max_Nm[j])) {
      reject("tau_max_Nm", j, tau_max_Nm[j], "must be finite and > 0");
    }
    if (!std::isfinite(q_min_rad[j])) reject("q_min_rad", j, q_min_rad[j], "must be finite");
    if (!(q_max_rad[j] > q_min_rad[j]) || !std::isfinite(q_max_rad[j])) {
      reject("q_max_rad", j, q_max_rad[j], "must be finite and > q_min_rad");
    }
    if (!(viscous_friction_Nm_s_rad[j] >= 0.0) || !std::isfinite(viscous_friction_Nm_s_rad[j])) {
      reject("viscous_friction_Nm_s_rad", j, viscous_friction_Nm_s_rad[j], "must be finite and >= 0");
    }
    if (!(coulomb_friction_Nm[j] >= 0.0) || !std::isfinite(coulomb_friction_Nm[j])) {
      reject("coulomb_friction_Nm", j, coulomb_friction_Nm[j], "must be finite and >= 0");
    }
  }
  if (!(stop_stiffness_Nm_rad > 0.0) || !std::isfinite(stop_stiffness_Nm_rad)) {
    reject("stop_stiffness_Nm_rad", -1, stop_stiffness_Nm_rad, "must be finite and > 0");
  }
  if (!(stop_damping_Nm_s_rad >= 0.0) || !std::isfinite(stop_damping_Nm_s_rad)) {
    reject("stop_damping_Nm_s_rad", -1, stop_damping_Nm_s_rad, "must be finite and >= 0");
  }
  if (!(coulomb_velocity_scale_rad_s > 0.0) || !std::isfinite(coulomb_velocity_scale_rad_s)) {
    reject("coulomb_velocity_scale_rad_s", -1, coulomb_velocity_scale_rad_s, "must be finite and > 0");
  }
  if (!(lag_time_constant_s >= 0.0) || !std::isfinite(lag_time_constant_s)) {
    reject("lag_time_constant_s", -1, lag_time_constant_s, "must be finite and >= 0 (0: no lag)");
  }
}

ActuatorModel::ActuatorModel(const ActuatorConfig& config) : config_(config) { config_.validate(); }

void ActuatorModel::reset(double t0, const JointVector& tau_Nm) {
  t_k_ = t0;
  target_ = tau_Nm.cwiseMax(-config_.tau_max_Nm).cwiseMin(config_.tau_max_Nm);
  tau_at_k_ = target_;
}

void ActuatorModel::set_command(double t_k, const JointVector& tau_cmd_Nm) {
  actuator_torque(t_k, tau_at_k_);
  t_k_ = t_k;
  target_ = tau_cmd_Nm.cwiseMax(-config_.tau_max_Nm).cwiseMin(config_.tau_max_Nm);
}

void ActuatorModel::actuator_torque(double t, JointVector& tau_Nm) const {
  if (config_.lag_time_constant_s == 0.0) {
    tau_Nm = target_;
    return;
  }
  const double decay = std::exp(-(t - t_k_) / config_.lag_time_constant_s);
  tau_Nm = target_ + decay * (tau_at_k_ - target_);
}

void ActuatorModel::stop_torque(const JointVector& q_rad, const JointVector& qd_rad_s,
                                JointVector& tau_Nm) const {
  const double k = config_.stop_stiffness_Nm_rad;
  const double d = config_.stop_damping_Nm_s_rad;
  for (int j = 0; j < kNumJoints; ++j) {
    const double q = q_rad[j];
    if (q > config_.q_max_rad[j]) {
      tau_Nm[j] = std::min(0.0, -k * (q - config_.q_max_rad[j]) - d * qd_rad_s[j]);
    } else if (q < config_.q_min_rad[j]) {
      tau_Nm[j] = std::max(0.0, -k * (q - config_.q_min_rad[j]) - d * qd_rad_s[j]);
    } else {
      tau_Nm[j] = 0.0;
    }
  }
}

void ActuatorModel::joint_torque(double t, const JointVector& q_rad, const JointVector& qd_rad_s,
                                 JointVector& tau_Nm) const {
  JointVector stop;
  stop_torque(q_rad, qd_rad_s, stop);
  actuator_torque(t, tau_Nm);
  const JointVector coulomb_Nm =
      config_.coulomb_friction_Nm.cwiseProduct((qd_rad_s / config_.coulomb_velocity_scale_rad_s).array().tanh().matrix());
  tau_Nm += stop - config_.viscous_friction_Nm_s_rad.cwiseProduct(qd_rad_s) - coulomb_Nm;
}

}  // namespace groove::sim
