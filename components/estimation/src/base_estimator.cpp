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

// Longest gap between readings the prediction bridges; a longer one counts as this long (an IMU
// integration over more is no estimate anyway, and the legs re-anchor the state).
constexpr double kMaxBridgedGap_s = 0.1;

// χ² bound of a stance foot's velocity innovation (3 degrees of freedom, 1e-4 false-alarm
// probability per tick on consistent data).
constexpr double kInnovationGate = 21.1;

// What a still accelerometer measures, in the world: −g.
const Eigen::Vector3d kStillSpecificForce_W{0.0, 0.0, 9.81};

// SO(3) exponential and logarithm (rotation vectors, rad).
Eigen::Matrix3d exp_so3(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd rotation(R);
  return rotation.angle() * rotation.axis();
}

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
  require(config.initial_base_position_W.allFinite(), "initial_base_position_W must be finite");
  require(std::isfinite(config.initial_base_yaw_rad), "initial_base_yaw_rad must be finite");
  for (double noise : {config.gyro_noise_rad_s, config.gyro_bias_prior_rad_s, config.gyro_bias_walk_rad_s_sqrt_s,
                       config.orientation_noise_rad, config.accel_noise_m_s2, config.accel_bias_prior_m_s2,
                       config.accel_bias_walk_m_s2_sqrt_s, config.position_process_noise_m_sqrt_s,
                       config.stance_foot_noise_m_sqrt_s, config.swing_foot_noise_m_sqrt_s,
                       config.initial_velocity_noise_m_s, config.kinematic_position_noise_m,
                       config.kinematic_velocity_noise_m_s}) {
    require(positive(noise), "every noise sigma must be > 0");
  }
  require(config.no_contact_noise_scale >= 1.0 && std::isfinite(config.no_contact_noise_scale),
          "no_contact_noise_scale must be >= 1");
  require(config.contact_force_N >= 0.0 && std::isfinite(config.contact_force_N), "contact_force_N must be >= 0");
  require(positive(config.slip_velocity_m_s), "slip_velocity_m_s must be > 0");
  require(config.slip_filter_time_s >= 0.0 && std::isfinite(config.slip_filter_time_s),
          "slip_filter_time_s must be >= 0");
  dt_ = 1.0 / config.rate_hz;
  // The foot frame is the centre of the foot's contact sphere (model/feet.hpp).
  for (const Leg leg : kLegs) {
    const auto& frame = model.frames()[static_cast<std::size_t>(map_.foot_frame(leg))];
    double radius = 0.0;
    for (const auto& sphere : model.collision_spheres()) {
      if (sphere.body == frame.body && (sphere.p_BS - frame.X_BF.p).norm() < 1e-9) radius = sphere.radius;
    }
    if (radius <= 0.0) {
      throw std::invalid_argument("BaseEstimator: foot frame '" + frame.name + "' is not the centre of a collision sphere");
    }
    foot_radius_m_[static_cast<std::size_t>(index(leg))] = radius;
  }
  reset();
}

void BaseEstimator::reset() {
  converged_ = false;
  q_WI_to_W_.setIdentity();
  R_WB_.setIdentity();
  gyro_bias_.setZero();
  w_B_.setZero();
  P_attitude_.setIdentity();
  x_.setZero();
  P_.setIdentity();
  out_ = BaseState{};
  for (auto& flag : contact_) flag = false;
  for (auto& flag : slipping_) flag = false;
  for (auto& residual : slip_residual_W_) residual.setZero();
  last_tick_ = 0;
}

bool BaseEstimator::reading_valid(const HalState& hal) const {
  return hal.q_rad.allFinite() && hal.qd_rad_s.allFinite() && hal.tau_measured_Nm.allFinite() &&
         hal.imu.q_WI.coeffs().allFinite() && hal.imu.q_WI.norm() > 0.5 && hal.imu.w_I.allFinite() &&
         hal.imu.specific_force_I.allFinite();
}

void BaseEstimator::leg_kinematics(const HalState& hal, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_B,
                                   const ContactSchedule* schedule) {
  // Base at the origin with its attitude: frame positions are then R_WB p_BF (world axes, relative
  // to the base), the Jacobians are in world axes, and g(q) points the right way.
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
    const int body = model_.frames()[static_cast<std::size_t>(frame)].body;
    const Eigen::Vector3d p_rel_W = model::frame_pose(model_, data_, frame).p;
    const auto slot = index(leg) * kJointsPerLeg;
    const auto leg_velocity = [&](const Eigen::Vector3d& p_W) {
      model::point_jacobian(model_, data_, body, p_W, J_foot_);
      Eigen::Vector3d v = w_W.cross(p_W);
      for (int j = 0; j < kJointsPerLeg; ++j) v += J_foot_.col(map_.idx_v(slot + j)) * hal.qd_rad_s[slot + j];
      return v;
    };
    Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();
    if (schedule != nullptr && schedule->n_W[i].allFinite() && std::abs(schedule->n_W[i].norm() - 1.0) < 1e-3) {
      n_W = schedule->n_W[i];
    }
    p_BF_W_[i] = p_rel_W;
    v_BC_W_[i] = leg_velocity(p_rel_W - foot_radius_m_[i] * n_W);
    v_BF_W_[i] = leg_velocity(p_rel_W);
    Eigen::Matrix3d J_leg;  // the foot centre's, from the last point_jacobian
    for (int j = 0; j < kJointsPerLeg; ++j) J_leg.col(j) = J_foot_.col(map_.idx_v(slot + j));
    // τ = g − Jᵀ f  ⇒  Jᵀ f = g − τ. A stretched leg (singular J) cannot tell its force.
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(J_leg.transpose());
    const double det = J_leg.determinant();
    f_W_[i] = std::abs(det) > 1e-6 ? Eigen::Vector3d(lu.solve(g_joints.segment<3>(slot) - hal.tau_measured_Nm.segment<3>(slot)))
                                   : Eigen::Vector3d::Zero();
  }
}

void BaseEstimator::detect_contacts(const ContactSchedule* schedule) {
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    const bool loaded = f_W_[i].norm() > config_.contact_force_N;
    const bool scheduled = schedule != nullptr && schedule->stance[i];
    contact_[i] = schedule != nullptr ? (scheduled && loaded) : loaded;
    if (!contact_[i]) {
      slipping_[i] = false;
      slip_residual_W_[i].setZero();
    }
    out_.contact_probability[i] =
        schedule == nullptr ? (loaded ? 1.0 : 0.0) : 0.5 * (scheduled ? 1.0 : 0.0) + 0.5 * (loaded ? 1.0 : 0.0);
  }
}

void BaseEstimator::initialise(const HalState& hal) {
  // The world frame: the robot's heading at start-up is initial_base_yaw_rad.
  const Eigen::Matrix3d R_meas = hal.imu.q_WI.normalized().toRotationMatrix();
  const double imu_yaw = std::atan2(R_meas(1, 0), R_meas(0, 0));
  q_WI_to_W_ = Eigen::Quaterniond(Eigen::AngleAxisd(config_.initial_base_yaw_rad - imu_yaw, Eigen::Vector3d::UnitZ()));
  R_WB_ = q_WI_to_W_.toRotationMatrix() * R_meas;
  gyro_bias_.setZero();
  P_attitude_.setZero();
  P_attitude_.diagonal().head<3>().setConstant(config_.orientation_noise_rad * config_.orientation_noise_rad);
  P_attitude_.diagonal().tail<3>().setConstant(config_.gyro_bias_prior_rad_s * config_.gyro_bias_prior_rad_s);
  w_B_ = hal.imu.w_I;

  leg_kinematics(hal, R_WB_, w_B_, nullptr);
  x_.setZero();
  x_.segment<3>(kPos) = config_.initial_base_position_W;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    x_.segment<3>(kFeet + 3 * static_cast<int>(i)) = x_.segment<3>(kPos) + p_BF_W_[i];
  }
  P_.setZero();
  P_.diagonal().segment<3>(kPos).setConstant(1e-8);
  P_.diagonal().segment<3>(kVel).setConstant(config_.initial_velocity_noise_m_s * config_.initial_velocity_noise_m_s);
  P_.diagonal().segment<3>(kBiasA).setConstant(config_.accel_bias_prior_m_s2 * config_.accel_bias_prior_m_s2);
  P_.diagonal().tail<3 * kNumLegs>().setConstant(config_.kinematic_position_noise_m * config_.kinematic_position_noise_m);
  converged_ = true;
}

void BaseEstimator::attitude_step(const HalState& hal, double dt) {
  // Error state δ = (δθ, δb_g), R_true = R Exp(δθ) (base axes). Predict: R ← R Exp(ω dt) with
  // ω = ω_I − b_g, δθ' = Exp(ω dt)ᵀ δθ − dt δb_g.
  const Eigen::Vector3d w_B = hal.imu.w_I - gyro_bias_;
  const Eigen::Matrix3d dR = exp_so3(w_B * dt);
  R_WB_ = R_WB_ * dR;
  AttitudeMatrix F = AttitudeMatrix::Identity();
  F.topLeftCorner<3, 3>() = dR.transpose();
  F.topRightCorner<3, 3>() = -dt * Eigen::Matrix3d::Identity();
  P_attitude_ = F * P_attitude_ * F.transpose();
  // Gyro noise σ per sample over dt / dt_ samples.
  const double s_theta = config_.gyro_noise_rad_s * std::sqrt(dt * dt_);
  const double s_bias = config_.gyro_bias_walk_rad_s_sqrt_s * std::sqrt(dt);
  P_attitude_.diagonal().head<3>().array() += s_theta * s_theta;
  P_attitude_.diagonal().tail<3>().array() += s_bias * s_bias;

  // Update with the IMU's attitude: z = Log(Rᵀ R_meas) = δθ + noise.
  const Eigen::Matrix3d R_meas = q_WI_to_W_.toRotationMatrix() * hal.imu.q_WI.normalized().toRotationMatrix();
  const Eigen::Vector3d z = log_so3(R_WB_.transpose() * R_meas);
  Eigen::Matrix3d S = P_attitude_.topLeftCorner<3, 3>();
  S.diagonal().array() += config_.orientation_noise_rad * config_.orientation_noise_rad;
  const Eigen::LLT<Eigen::Matrix3d> llt(S);
  const Eigen::Matrix<double, 6, 3> PHt = P_attitude_.leftCols<3>();
  const Eigen::Matrix<double, 6, 1> correction = PHt * llt.solve(z);
  R_WB_ = R_WB_ * exp_so3(correction.head<3>());
  // Keep R_WB a rotation despite round-off.
  R_WB_ = Eigen::Quaterniond(R_WB_).normalized().toRotationMatrix();
  gyro_bias_ += correction.tail<3>();
  P_attitude_ -= PHt * llt.solve(PHt.transpose());
  P_attitude_ = 0.5 * (P_attitude_ + P_attitude_.transpose());
  w_B_ = hal.imu.w_I - gyro_bias_;
}

void BaseEstimator::predict(const Eigen::Vector3d& f_I, double dt) {
  const Eigen::Vector3d a_W = R_WB_ * (f_I - x_.segment<3>(kBiasA)) - kStillSpecificForce_W;
  x_.segment<3>(kPos) += x_.segment<3>(kVel) * dt + 0.5 * a_W * dt * dt;
  x_.segment<3>(kVel) += a_W * dt;
  StateMatrix F = StateMatrix::Identity();
  F.block<3, 3>(kPos, kVel).diagonal().setConstant(dt);
  F.block<3, 3>(kPos, kBiasA) = -0.5 * dt * dt * R_WB_;
  F.block<3, 3>(kVel, kBiasA) = -dt * R_WB_;
  P_ = F * P_ * F.transpose();
  const double sqrt_dt = std::sqrt(dt);
  const double sp = config_.position_process_noise_m_sqrt_s * sqrt_dt;
  const double sv = config_.accel_noise_m_s2 * std::sqrt(dt * dt_);  // σ per sample over dt / dt_ samples
  const double sb = config_.accel_bias_walk_m_s2_sqrt_s * sqrt_dt;
  P_.diagonal().segment<3>(kPos).array() += sp * sp;
  P_.diagonal().segment<3>(kVel).array() += sv * sv;
  P_.diagonal().segment<3>(kBiasA).array() += sb * sb;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    const bool anchored = contact_[i] && !slipping_[i];
    const int foot = kFeet + 3 * static_cast<int>(i);
    // A foot that rolls on the ground: its centre moves with its velocity relative to the contact point.
    if (anchored) x_.segment<3>(foot) += (v_BF_W_[i] - v_BC_W_[i]) * dt;
    const double s = (anchored ? config_.stance_foot_noise_m_sqrt_s : config_.swing_foot_noise_m_sqrt_s) * sqrt_dt;
    P_.diagonal().segment<3>(foot).array() += s * s;
  }
}

void BaseEstimator::detect_slip(double dt) {
  // Against the predicted base velocity, which the accelerometer carried from the last tick: a
  // foot that moves on the ground makes its kinematic velocity leave it. Two tests: the
  // innovation against its covariance (a foot kicked or sliding fast is out at once), and the
  // disagreement low-passed against slip_velocity_m_s (a slow slide, past the encoder noise).
  const double alpha = config_.slip_filter_time_s > 0.0 ? std::min(1.0, dt / config_.slip_filter_time_s) : 1.0;
  Eigen::Matrix3d S = P_.block<3, 3>(kVel, kVel);
  S.diagonal().array() += config_.kinematic_velocity_noise_m_s * config_.kinematic_velocity_noise_m_s;
  const Eigen::LLT<Eigen::Matrix3d> llt(S);
  int in_contact = 0, slipping = 0;
  Eigen::Vector3d mean_W = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    if (!contact_[i]) continue;
    const Eigen::Vector3d residual = -v_BC_W_[i] - x_.segment<3>(kVel);
    slip_residual_W_[i] += alpha * (residual - slip_residual_W_[i]);
    const double threshold = slipping_[i] ? 0.5 * config_.slip_velocity_m_s : config_.slip_velocity_m_s;
    slipping_[i] = residual.dot(llt.solve(residual)) > kInnovationGate || slip_residual_W_[i].norm() > threshold;
    ++in_contact;
    slipping += slipping_[i] ? 1 : 0;
    mean_W += -v_BC_W_[i];
  }
  if (in_contact < 2 || slipping < in_contact) return;
  // Every stance foot disagrees with the prediction. If they agree with each other, the
  // prediction is what is wrong (the accelerometer carried an error the legs had not corrected
  // yet): trust the legs again and widen the velocity covariance by the disagreement. Feet that
  // slide down two walls of a groove, or kick, do not agree.
  mean_W /= static_cast<double>(in_contact);
  double spread = 0.0;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    if (contact_[i]) spread = std::max(spread, (-v_BC_W_[i] - mean_W).norm());
  }
  if (spread > 0.5 * config_.slip_velocity_m_s) return;
  const Eigen::Vector3d offset = mean_W - x_.segment<3>(kVel);
  P_.block<3, 3>(kVel, kVel).diagonal() += offset.cwiseProduct(offset);
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    slipping_[i] = false;
    slip_residual_W_[i].setZero();
  }
}

void BaseEstimator::update() {
  Eigen::Matrix<double, kMeasurements, kStates> H = Eigen::Matrix<double, kMeasurements, kStates>::Zero();
  MeasurementVector y, sigma;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    const int row = 6 * static_cast<int>(i);
    const int foot = kFeet + 3 * static_cast<int>(i);
    // p_WF_i − p_WB = R p_BF_i
    H.block<3, 3>(row, kPos) = -Eigen::Matrix3d::Identity();
    H.block<3, 3>(row, foot) = Eigen::Matrix3d::Identity();
    y.segment<3>(row) = p_BF_W_[i];
    // v_WB = −(foot velocity relative to the base) for a foot that does not move.
    H.block<3, 3>(row + 3, kVel) = Eigen::Matrix3d::Identity();
    y.segment<3>(row + 3) = -v_BC_W_[i];
    const bool anchored = contact_[i] && !slipping_[i];
    sigma.segment<3>(row).setConstant(config_.kinematic_position_noise_m);
    sigma.segment<3>(row + 3).setConstant(config_.kinematic_velocity_noise_m_s *
                                          (anchored ? 1.0 : config_.no_contact_noise_scale));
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

void BaseEstimator::publish(const HalState& hal) {
  out_.tick = hal.tick;
  if (!converged_) {
    out_.status = EstimatorStatus::kNotConverged;
    return;
  }
  bool any_slip = false;
  for (bool slip : slipping_) any_slip = any_slip || slip;
  out_.status = any_slip ? EstimatorStatus::kDegraded : EstimatorStatus::kOk;
  out_.p_WB = x_.segment<3>(kPos);
  out_.v_WB = x_.segment<3>(kVel);
  out_.q_WB = Eigen::Quaterniond(R_WB_).normalized();
  out_.w_WB_B = w_B_;
  out_.covariance.setZero();
  out_.covariance.topLeftCorner<6, 6>() = P_.topLeftCorner<6, 6>();
  out_.covariance.bottomRightCorner<3, 3>() = R_WB_ * P_attitude_.topLeftCorner<3, 3>() * R_WB_.transpose();
}

const BaseState& BaseEstimator::step(const HalState& hal, const ContactSchedule* schedule) {
  if (!reading_valid(hal)) {
    out_.tick = hal.tick;
    if (converged_) out_.status = EstimatorStatus::kDegraded;
    return out_;
  }
  if (!converged_) {
    initialise(hal);
    detect_contacts(schedule);
    last_tick_ = hal.tick;
    publish(hal);
    return out_;
  }
  // The time since the last reading used: one tick, or more when readings were lost.
  const std::uint64_t ticks = hal.tick > last_tick_ ? hal.tick - last_tick_ : 1;
  const double dt = std::min(dt_ * static_cast<double>(ticks), std::max(dt_, kMaxBridgedGap_s));
  last_tick_ = hal.tick;
  attitude_step(hal, dt);
  leg_kinematics(hal, R_WB_, w_B_, schedule);
  detect_contacts(schedule);
  predict(hal.imu.specific_force_I, dt);
  detect_slip(dt);
  update();
  if (!x_.allFinite() || !P_.allFinite() || !R_WB_.allFinite() || !P_attitude_.allFinite()) reset();
  publish(hal);
  return out_;
}

}  // namespace groove::estimation
