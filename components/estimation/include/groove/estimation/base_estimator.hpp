#pragma once
// Base state estimator: IMU + leg kinematics, a linear Kalman filter on position and velocity with
// the IMU's attitude (the Cheetah-Software structure), chosen over an EKF on the full state because
// the attitude comes from the IMU's own fusion on HyQ-class robots and the remaining problem —
// position and velocity from accelerations and stance-leg kinematics — is linear; the filter is then
// exact, cheap (one 24×24 solve per tick) and has no linearisation to diverge.
//
// @system BaseEstimator (one step per HAL tick)
//   inputs   HalState       joint q, q̇, measured τ (project order); IMU orientation q_WI, gyro ω_I,
//                           specific force f_I (IMU frame = base frame B)
//            FootFlags      the planner's stance schedule of tick k−1 (optional: none at start-up)
//   outputs  BaseState      status; p_WB, q_WB, v_WB (world), ω_B (base axes); covariance of
//                           (p, v, θ); contact probability per foot
//   state    x = [p_WB, v_WB, p_WF_LF, p_WF_RF, p_WF_LH, p_WF_RH] (18), covariance P (18×18);
//            IMU biases (gyro, accelerometer) estimated at start-up
//   params   EstimatorConfig (deploy/config/estimator.yaml)
//
// Start-up: the robot stands (or rests) still for bias_window_s; gyro and accelerometer biases are
// the means over the window minus what a still IMU measures (0 and R_WIᵀ(0, 0, 9.81)). Motion during
// the window (gyro above still_gyro_rad_s) restarts it. Until then the status is kNotConverged and
// no field carries information.
//
// Per tick (k):
//   predict   a_W = R_WB (f_I − b_a) + g;  p += v dt + ½ a_W dt²;  v += a_W dt;  feet constant
//             (process noise small for feet in contact, large for swing feet: a swing foot is free)
//   update    for each foot i: p_WF_i − p_WB = R_WB p_BF_i(q)                        (kinematics)
//                              −v_WB = R_WB (ω_B × p_BF_i + J_i(q) q̇_i)  if in contact (no foot motion)
//             measurement noise large for feet not in contact, and for a stance foot whose
//             velocity residual exceeds slip_velocity_m_s (a slipping foot is down-weighted and
//             the status becomes kDegraded while it slips).
// Contact: a foot is in contact when the planner schedules it AND the force its joint torques
// imply, f_i ≈ −J_i⁻ᵀ (τ_i − g_i(q)), exceeds contact_force_N; with no schedule yet, the force alone
// decides. The probability reported is 1 for both, 0.5 for one, 0 for neither.
// Position origin: p_WB starts at initial_base_position_W (the robot's start pose; on hardware the
// world frame is where the robot started).
//
// No allocation, no exception in step(); a non-finite state puts the estimator back to
// kNotConverged (the outputs never carry NaN).

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "groove/model/data.hpp"
#include "groove/model/joint_map.hpp"
#include "groove/model/model.hpp"
#include "groove/types/hal.hpp"
#include "groove/types/state.hpp"

namespace groove::estimation {

struct EstimatorConfig {
  double rate_hz = 1000.0;
  double bias_window_s = 0.5;
  double still_gyro_rad_s = 0.05;                  // above this the start-up window restarts
  Eigen::Vector3d initial_base_position_W{0.0, 0.0, 0.0};
  double accel_noise_m_s2 = 0.5;                   // σ of the accelerometer (process noise of v)
  double position_process_noise_m = 1e-4;          // σ per tick added to p
  double stance_foot_noise_m = 1e-4;               // σ per tick of a foot in contact
  double swing_foot_noise_m = 1.0;                 // σ per tick of a foot in the air
  double kinematic_position_noise_m = 0.002;       // σ of p_WF − p_WB from the encoders
  double kinematic_velocity_noise_m_s = 0.02;      // σ of the stance-foot velocity measurement
  double no_contact_noise_scale = 1e4;             // measurement σ multiplier for feet not in contact
  double contact_force_N = 40.0;                   // force a stance foot must carry to count
  double slip_velocity_m_s = 0.1;                  // stance-foot velocity residual that means slip
  double slip_noise_scale = 100.0;                 // measurement σ multiplier while slipping
  double orientation_noise_rad = 0.002;            // σ of the IMU attitude (reported covariance)
};

class BaseEstimator {
 public:
  // Throws std::invalid_argument on a config out of range or a model/map mismatch.
  BaseEstimator(const model::Model& model, const model::JointMapSpec& joint_map, const EstimatorConfig& config);

  // One HAL tick. `schedule` is the planner's stance flags of tick k−1, or nullptr when none
  // arrived yet. No allocation, no exception.
  const BaseState& step(const HalState& hal, const FootFlags* schedule);

  void reset();

  const BaseState& state() const { return out_; }
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }
  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }
  // The force each foot's joint torques imply (world axes), last step.
  const FootForces& foot_force_estimate() const { return f_W_; }
  const FootFlags& in_contact() const { return contact_; }
  const FootFlags& slipping() const { return slipping_; }

 private:
  static constexpr int kStates = 6 + 3 * kNumLegs;        // 18
  static constexpr int kMeasurements = 6 * kNumLegs;       // 24
  using StateVector = Eigen::Matrix<double, kStates, 1>;
  using StateMatrix = Eigen::Matrix<double, kStates, kStates>;
  using MeasurementVector = Eigen::Matrix<double, kMeasurements, 1>;

  void leg_kinematics(const HalState& hal, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_B);
  void accumulate_bias(const HalState& hal);
  void initialise_filter();
  void predict(const Eigen::Vector3d& a_W);
  void update();
  void publish(const HalState& hal, const Eigen::Quaterniond& q_WB, const Eigen::Vector3d& w_B);

  const model::Model& model_;
  model::Data data_;
  model::JointMap map_;
  EstimatorConfig config_;
  double dt_ = 1e-3;
  int bias_samples_needed_ = 0;

  // Start-up bias window.
  int bias_samples_ = 0;
  Eigen::Vector3d gyro_sum_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d accel_residual_sum_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d gyro_bias_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d accel_bias_{Eigen::Vector3d::Zero()};
  bool converged_ = false;

  // Filter.
  StateVector x_{StateVector::Zero()};
  StateMatrix P_{StateMatrix::Identity()};

  // Per-tick workspace.
  Eigen::VectorXd q_;
  Eigen::VectorXd gravity_;
  FootPositions p_BF_{};       // foot positions in base axes, relative to the base origin
  FootPositions v_BF_W_{};     // R_WB (ω × p_BF + J q̇): foot velocity relative to the base, world axes
  FootForces f_W_{};
  FootFlags contact_{};
  FootFlags slipping_{};
  model::Matrix3Xd J_foot_;
  BaseState out_;
};

}  // namespace groove::estimation
