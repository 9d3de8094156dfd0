#include "groove/estimation/base_estimator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "groove/model/kinematics.hpp"
#include "groove/model/rnea.hpp"

namespace groove::estimation {
namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("EstimatorConfig: " + message);
}

bool positive(double value) { return value > 0.0 && std::isfinite(value); }

// What a still accelerometer measures, in the world: −g.
const Eigen::Vector3d kStillSpecificForce_W{0.0, 0.0, 9.81};

}  // namespace

BaseEstimator::BaseEstimator(const model::Model& model, const model::JointMapSpec& joint_map,
                             const EstimatorConfig& config)
    : model_(model),
      data_(model),
      map_(model, joint_map),
      config_(config),
      q_(model.nq()),
      gravity_(model.nv()),
      J_foot_(model::Matrix3Xd::Zero(3, model.nv())) {
  require(model.floating_base(), "the estimator needs a floating-base model");
  require(positive(config.rate_hz), "rate_hz must be > 0");
  require(config.bias_window_s >= 0.0 && std::isfinite(config.bias_window_s), "bias_window_s must be >= 0");
  require(positive(config.still_gyro_rad_s), "still_gyro_rad_s must be > 0");
  require(config.initial_base_position_W.allFinite(), "initial_base_position_W must be finite");
  for (double noise : {config.accel_noise_m_s2, config.position_process_noise_m, config.stance_foot_noise_m,
                       config.swing_foot_noise_m, config.kinematic_position_noise_m,
                       config.kinematic_velocity_noise_m_s, config.orientation_noise_rad}) {
    require(positive(noise), "every noise sigma must be > 0");
  }
  require(config.no_contact_noise_scale >= 1.0 && config.slip_noise_scale >= 1.0, "noise scales must be >= 1");
  require(config.contact_force_N >= 0.0 && positive(config.slip_velocity_m_s), "contact/slip thresholds");
  dt_ = 1.0 / config.rate_hz;
  bias_samples_needed_ = static_cast<int>(std::lround(config.bias_window_s * config.rate_hz));
  reset();
}

void BaseEstimator::reset() {
  bias_samples_ = 0;
  gyro_sum_.setZero();
  accel_residual_sum_.setZero();
  converged_ = false;
  x_.setZero();
  P_.setIdentity();
  out_ = BaseState{};
  for (auto& flag : contact_) flag = false;
  for (auto& flag : slipping_) flag = false;
}

void BaseEstimator::leg_kinematics(const HalState& hal, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_B) {
  // Base at the origin with its true attitude: frame positions are then R_WB p_BF (world axes,
  // relative to the base), the Jacobians are in world axes, and g(q) points the right way.
  const Eigen::Quaterniond q_WB(R_WB);
  q_.head<3>().setZero();
  q_[3] = q_WB.w();
  q_[4] = q_WB.x();
  q_[5] = q_WB.y();
  q_[6] = q_WB.z();
  map_.set_positions(hal.q_rad, q_);
  gravity_ = model::generalized_gravity(model_, data_, q_);
  model::forward_kinematics(model_, data_, q_);  // the body poses frame_pose and point_jacobian read
  const JointVector g_joints = map_.velocities(gravity_);
  const Eigen::Vector3d w_W = R_WB * w_B;
  for (const Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    const int frame = map_.foot_frame(leg);
    const Eigen::Vector3d p_rel_W = model::frame_pose(model_, data_, frame).p;
    model::point_jacobian(model_, data_, model_.frames()[static_cast<std::size_t>(frame)].body, p_rel_W, J_foot_);
    Eigen::Matrix3d J_leg;
    for (int j = 0; j < kJointsPerLeg; ++j) J_leg.col(j) = J_foot_.col(map_.idx_v(index(leg) * kJointsPerLeg + j));
    const auto slot = index(leg) * kJointsPerLeg;
    p_BF_[i] = p_rel_W;
    v_BF_W_[i] = w_W.cross(p_rel_W) + J_leg * hal.qd_rad_s.segment<3>(slot);
    // τ = g − Jᵀ f  ⇒  Jᵀ f = g − τ. A stretched leg (singular J) cannot tell its force.
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(J_leg.transpose());
    const double det = J_leg.determinant();
    f_W_[i] = std::abs(det) > 1e-6 ? Eigen::Vector3d(lu.solve(g_joints.segment<3>(slot) - hal.tau_measured_Nm.segment<3>(slot)))
                                   : Eigen::Vector3d::Zero();
  }
}

void BaseEstimator::accumulate_bias(const HalState& hal) {
  if (hal.imu.w_I.norm() > config_.still_gyro_rad_s) {  // moving: start the window again
    bias_samples_ = 0;
    gyro_sum_.setZero();
    accel_residual_sum_.setZero();
    return;
  }
  gyro_sum_ += hal.imu.w_I;
  accel_residual_sum_ += hal.imu.specific_force_I - hal.imu.q_WI.toRotationMatrix().transpose() * kStillSpecificForce_W;
  ++bias_samples_;
}

void BaseEstimator::initialise_filter() {
  const double n = static_cast<double>(std::max(bias_samples_, 1));
  gyro_bias_ = bias_samples_ > 0 ? Eigen::Vector3d(gyro_sum_ / n) : Eigen::Vector3d::Zero();
  accel_bias_ = bias_samples_ > 0 ? Eigen::Vector3d(accel_residual_sum_ / n) : Eigen::Vector3d::Zero();
  x_.setZero();
  x_.head<3>() = config_.initial_base_position_W;
  for (std::size_t i = 0; i < kNumLegs; ++i) x_.segment<3>(6 + 3 * static_cast<int>(i)) = x_.head<3>() + p_BF_[i];
  P_.setZero();
  P_.diagonal().head<3>().setConstant(1e-6);
  P_.diagonal().segment<3>(3).setConstant(1e-4);
  P_.diagonal().tail<3 * kNumLegs>().setConstant(1e-4);
  converged_ = true;
}

void BaseEstimator::predict(const Eigen::Vector3d& a_W) {
  x_.head<3>() += x_.segment<3>(3) * dt_ + 0.5 * a_W * dt_ * dt_;
  x_.segment<3>(3) += a_W * dt_;
  // x⁺ = F x with F = [I dt·I 0; 0 I 0; 0 0 I]: P = F P Fᵀ + Q, written out for the two blocks it changes.
  P_.topRows<3>() += dt_ * P_.middleRows<3>(3);
  P_.leftCols<3>() += dt_ * P_.middleCols<3>(3);
  const double sp = config_.position_process_noise_m;
  const double sv = config_.accel_noise_m_s2 * dt_;
  P_.diagonal().head<3>().array() += sp * sp;
  P_.diagonal().segment<3>(3).array() += sv * sv;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    const double s = contact_[i] ? config_.stance_foot_noise_m : config_.swing_foot_noise_m;
    P_.diagonal().segment<3>(6 + 3 * static_cast<int>(i)).array() += s * s;
  }
}

void BaseEstimator::update() {
  Eigen::Matrix<double, kMeasurements, kStates> H = Eigen::Matrix<double, kMeasurements, kStates>::Zero();
  MeasurementVector y, sigma;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    const int row = 6 * static_cast<int>(i);
    const int foot = 6 + 3 * static_cast<int>(i);
    // p_WF_i − p_WB = R p_BF_i
    H.block<3, 3>(row, 0) = -Eigen::Matrix3d::Identity();
    H.block<3, 3>(row, foot) = Eigen::Matrix3d::Identity();
    y.segment<3>(row) = p_BF_[i];
    // v_WB = −(foot velocity relative to the base) for a foot that does not move.
    H.block<3, 3>(row + 3, 3) = Eigen::Matrix3d::Identity();
    y.segment<3>(row + 3) = -v_BF_W_[i];
    const Eigen::Vector3d velocity_residual = y.segment<3>(row + 3) - x_.segment<3>(3);
    slipping_[i] = contact_[i] && velocity_residual.norm() > config_.slip_velocity_m_s;
    const double scale = !contact_[i] ? config_.no_contact_noise_scale : slipping_[i] ? config_.slip_noise_scale : 1.0;
    // A swing foot's position state follows its kinematics (its process noise is large); a
    // slipping foot's anchor is not trusted either.
    sigma.segment<3>(row).setConstant(config_.kinematic_position_noise_m);
    sigma.segment<3>(row + 3).setConstant(config_.kinematic_velocity_noise_m_s * scale);
    if (slipping_[i]) sigma.segment<3>(row).array() *= config_.slip_noise_scale;
  }
  const Eigen::Matrix<double, kStates, kMeasurements> PHt = P_ * H.transpose();
  Eigen::Matrix<double, kMeasurements, kMeasurements> S = H * PHt;
  S.diagonal() += sigma.cwiseProduct(sigma);
  const Eigen::LLT<Eigen::Matrix<double, kMeasurements, kMeasurements>> llt(S);
  const MeasurementVector innovation = y - H * x_;
  x_ += PHt * llt.solve(innovation);
  P_ -= PHt * llt.solve(PHt.transpose());
  P_ = 0.5 * (P_ + P_.transpose());
}

void BaseEstimator::publish(const HalState& hal, const Eigen::Quaterniond& q_WB, const Eigen::Vector3d& w_B) {
  out_.tick = hal.tick;
  if (!converged_) {
    out_.status = EstimatorStatus::kNotConverged;
    return;
  }
  bool any_slip = false;
  for (bool slip : slipping_) any_slip = any_slip || slip;
  out_.status = any_slip ? EstimatorStatus::kDegraded : EstimatorStatus::kOk;
  out_.p_WB = x_.head<3>();
  out_.v_WB = x_.segment<3>(3);
  out_.q_WB = q_WB;
  out_.w_WB_B = w_B;
  out_.covariance.setZero();
  out_.covariance.topLeftCorner<6, 6>() = P_.topLeftCorner<6, 6>();
  out_.covariance.bottomRightCorner<3, 3>().diagonal().setConstant(config_.orientation_noise_rad * config_.orientation_noise_rad);
}

const BaseState& BaseEstimator::step(const HalState& hal, const FootFlags* schedule) {
  const Eigen::Quaterniond q_WB = hal.imu.q_WI.normalized();
  const Eigen::Matrix3d R_WB = q_WB.toRotationMatrix();
  const Eigen::Vector3d w_B = hal.imu.w_I - gyro_bias_;
  leg_kinematics(hal, R_WB, w_B);
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    const bool loaded = f_W_[i].norm() > config_.contact_force_N;
    const bool scheduled = schedule != nullptr && (*schedule)[i];
    contact_[i] = schedule != nullptr ? (scheduled && loaded) : loaded;
    out_.contact_probability[i] =
        schedule == nullptr ? (loaded ? 1.0 : 0.0) : 0.5 * (scheduled ? 1.0 : 0.0) + 0.5 * (loaded ? 1.0 : 0.0);
  }
  if (!converged_) {
    accumulate_bias(hal);
    if (bias_samples_ >= bias_samples_needed_) initialise_filter();
    publish(hal, q_WB, w_B);
    return out_;
  }
  const Eigen::Vector3d a_W = R_WB * (hal.imu.specific_force_I - accel_bias_) - kStillSpecificForce_W;
  predict(a_W);
  update();
  if (!x_.allFinite() || !P_.allFinite()) {
    reset();
    publish(hal, q_WB, w_B);
    return out_;
  }
  publish(hal, q_WB, w_B);
  return out_;
}

}  // namespace groove::estimation
