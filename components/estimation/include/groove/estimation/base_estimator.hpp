#pragma once
// Base state estimator: IMU + leg kinematics, in two filters that run one after the other each tick
// (components/estimation/README.md gives the choice and the measured figures):
//
// 1. Attitude: an error-state Kalman filter on the rotation R_WB and the gyro bias b_g. The gyro
//    integrates the attitude (R ← R Exp((ω_I − b_g) dt)); the IMU's own attitude output q_WI, a
//    noisy absolute measurement of it, corrects the rotation and, through the rate it implies,
//    the gyro bias. Its yaw is re-referenced at start-up so that the estimator's world frame has
//    the heading initial_base_yaw_rad where the robot started (the IMU's heading is arbitrary).
// 2. Translation: a linear Kalman filter on x = [p_WB, v_WB, b_a, p_WF_LF, p_WF_RF, p_WF_LH,
//    p_WF_RH] (21) with the accelerometer as the input and leg kinematics as the measurements
//    (the Cheetah-Software structure, with the accelerometer bias b_a, base axes, as a state).
//    Given the attitude from filter 1 both the model and the measurements are linear, so the
//    filter is exact for them and has no linearisation to diverge.
//
// @system BaseEstimator (one step per HAL tick)
//   inputs   HalState       joint q, q̇, measured τ (project order); IMU orientation q_WI, gyro ω_I,
//                           specific force f_I (IMU frame = base frame B)
//            ContactSchedule the planner's stance flags and terrain normals of tick k−1 (optional:
//                           none at start-up)
//   outputs  BaseState      status; p_WB, q_WB, v_WB (world), ω_B = ω_I − b_g (base axes);
//                           covariance of (p, v, θ), world axes; contact probability per foot
//   state    R_WB, b_g and their 6×6 error covariance; x (21) and its covariance P (21×21);
//            per foot: in contact, slipping
//   params   EstimatorConfig (deploy/config/estimator.yaml; σ per sample are at rate_hz)
//
// Start-up: the filters initialise on the first reading (p_WB = initial_base_position_W, v = 0,
// biases 0 with their turn-on priors as covariance), so the controller can hold the robot from
// the first tick: until then the status is kNotConverged and no field carries information. The
// biases converge while the robot stands up (the stance feet make v_WB observable, which makes b_a
// observable; the IMU attitude makes b_g observable); there is no still window before, because a
// robot that nobody holds does not stand still.
//
// Per tick (k):
//   attitude  predict with ω_I − b_g; update with the IMU attitude (heading re-referenced)
//   predict   a_W = R_WB (f_I − b_a) + g;  p += v dt + ½ a_W dt²;  v += a_W dt;  b_a, feet constant
//             (random walks: small for feet in contact, large for feet in the air)
//   update    for each foot i: p_WF_i − p_WB = R_WB p_BF_i(q)                        (kinematics)
//                              v_WB = −R_WB (ω_B × p_BC_i + J_C,i(q) q̇_i)  foot in contact
//             p_WF is the foot sphere's centre; C is the point of the lower leg at the contact,
//             p_BC = p_BF − r n_i (radius r, terrain normal n_i), which a rolling foot does not
//             move: the centre does (by r × the lower leg's rotation, 2–3 % of the distance
//             walked on HyQ), so a stance foot's state moves with the centre's velocity relative
//             to C in the prediction.
//             A foot out of contact (or slipping) gives no velocity measurement (σ scaled by
//             no_contact_noise_scale) and its position state follows its kinematics.
// Contact: a foot is in contact when the planner schedules it AND the force its joint torques
// imply, f_i ≈ −J_i⁻ᵀ (τ_i − g_i(q)), exceeds contact_force_N; with no schedule yet, the force alone
// decides. The probability reported is 1 for both, 0.5 for one, 0 for neither.
// Slip: a foot in contact whose kinematic velocity disagrees with the predicted base velocity is
// slipping: at once when the disagreement is outside its covariance (χ² gate, a kick or a fast
// slide), or when it exceeds slip_velocity_m_s low-passed over slip_filter_time_s (a slower
// slide, past the encoder noise; it stops slipping below half of that). It is treated as a foot
// in the air, so its velocity is not trusted and its anchor moves with it; the status is
// kDegraded while any foot slips. Because the prediction comes from the accelerometer, this also
// catches all stance feet sliding together (the feet sliding down the groove's walls as the robot
// takes its weight): the estimate then rides on the IMU until they stop. When every stance foot
// disagrees with the prediction but all agree with each other, the prediction is what is wrong:
// they are trusted again and the velocity covariance is widened by the disagreement.
// Position origin: p_WB starts at initial_base_position_W (the robot's start pose; on hardware the
// world frame is where the robot started).
//
// No allocation, no exception in step(). A reading with a non-finite value is not used (the last
// estimate is published again, kDegraded); a non-finite filter state puts the estimator back to
// kNotConverged (the outputs never carry NaN). Ticks that never arrived (a lost hal/state) are
// bridged: the prediction spans the time since the last reading used.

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
  Eigen::Vector3d initial_base_position_W{0.0, 0.0, 0.0};  // m
  double initial_base_yaw_rad = 0.0;             // heading of the world frame's x axis at start-up
  // IMU. σ per sample at rate_hz (a datasheet's noise density × √rate_hz); walks per √s.
  double gyro_noise_rad_s = 2e-4;
  double gyro_bias_prior_rad_s = 5e-3;           // σ of the turn-on bias
  double gyro_bias_walk_rad_s_sqrt_s = 1e-5;     // bias instability as a random walk
  double orientation_noise_rad = 1e-3;           // σ of the IMU's attitude output, per axis
  double accel_noise_m_s2 = 0.05;                // σ per sample, model error included
  double accel_bias_prior_m_s2 = 0.1;
  double accel_bias_walk_m_s2_sqrt_s = 1e-4;
  // Legs
  double position_process_noise_m_sqrt_s = 1e-4; // base position beyond v dt
  double stance_foot_noise_m_sqrt_s = 2e-3;       // a foot in contact: rolling of the foot sphere, sinking
  double swing_foot_noise_m_sqrt_s = 10.0;        // a foot in the air or slipping: free
  double initial_velocity_noise_m_s = 0.01;       // σ of v_WB = 0 at start-up
  double kinematic_position_noise_m = 0.002;      // σ of p_WF − p_WB from the encoders
  double kinematic_velocity_noise_m_s = 0.02;     // σ of a stance foot's velocity measurement
  double no_contact_noise_scale = 1e4;            // velocity σ multiplier for feet not in contact
  double contact_force_N = 40.0;                  // force a stance foot must carry to count
  double slip_velocity_m_s = 0.03;                // kinematic vs predicted velocity that means slip
  double slip_filter_time_s = 0.02;               // low-pass of that disagreement (encoder noise)
};

// What the estimator takes from the planner (planner/reference of tick k−1).
struct ContactSchedule {
  FootFlags stance{};
  FootPositions n_W{zero_per_foot()};  // unit terrain normal per foot, world; zero: unknown (vertical)
};

class BaseEstimator {
 public:
  // Throws std::invalid_argument on a config out of range or a model/map mismatch.
  BaseEstimator(const model::Model& model, const model::JointMapSpec& joint_map, const EstimatorConfig& config);

  // One HAL tick. `schedule` is the planner's of tick k−1, or nullptr when none arrived yet. No
  // allocation, no exception.
  const BaseState& step(const HalState& hal, const ContactSchedule* schedule);

  void reset();

  const BaseState& state() const { return out_; }
  Eigen::Vector3d gyro_bias() const { return gyro_bias_; }
  Eigen::Vector3d accel_bias() const { return x_.segment<3>(kBiasA); }
  // The force each foot's joint torques imply (world axes), last step.
  const FootForces& foot_force_estimate() const { return f_W_; }
  const FootFlags& in_contact() const { return contact_; }
  const FootFlags& slipping() const { return slipping_; }

 private:
  static constexpr int kPos = 0, kVel = 3, kBiasA = 6, kFeet = 9;
  static constexpr int kStates = kFeet + 3 * kNumLegs;     // 21
  static constexpr int kMeasurements = 6 * kNumLegs;       // 24
  using StateVector = Eigen::Matrix<double, kStates, 1>;
  using StateMatrix = Eigen::Matrix<double, kStates, kStates>;
  using MeasurementVector = Eigen::Matrix<double, kMeasurements, 1>;
  using AttitudeMatrix = Eigen::Matrix<double, 6, 6>;

  bool reading_valid(const HalState& hal) const;
  void leg_kinematics(const HalState& hal, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_B,
                      const ContactSchedule* schedule);
  void detect_contacts(const ContactSchedule* schedule);
  void initialise(const HalState& hal);
  void attitude_step(const HalState& hal, double dt);
  void predict(const Eigen::Vector3d& f_I, double dt);
  void detect_slip(double dt);
  void update();
  void publish(const HalState& hal);

  const model::Model& model_;
  model::Data data_;
  model::JointMap map_;
  EstimatorConfig config_;
  double dt_ = 1e-3;
  std::array<double, kNumLegs> foot_radius_m_{};
  bool converged_ = false;
  std::uint64_t last_tick_ = 0;

  // Attitude filter.
  Eigen::Quaterniond q_WI_to_W_{Eigen::Quaterniond::Identity()};  // heading re-reference of the IMU
  Eigen::Matrix3d R_WB_{Eigen::Matrix3d::Identity()};
  Eigen::Vector3d gyro_bias_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d w_B_{Eigen::Vector3d::Zero()};
  AttitudeMatrix P_attitude_{AttitudeMatrix::Identity()};

  // Translation filter.
  StateVector x_{StateVector::Zero()};
  StateMatrix P_{StateMatrix::Identity()};

  // Per-tick workspace.
  Eigen::VectorXd q_;
  Eigen::VectorXd gravity_;
  FootPositions p_BF_W_{};     // R_WB p_BF: foot relative to the base origin, world axes
  FootPositions v_BF_W_{};     // R_WB (ω × p_BF + J_F q̇): foot centre velocity relative to the base, world axes
  FootPositions v_BC_W_{};     // R_WB (ω × p_BC + J_C q̇): contact point of the lower leg, the same
  FootForces f_W_{};
  FootFlags contact_{};
  FootFlags slipping_{};
  FootPositions slip_residual_W_{zero_per_foot()};  // low-passed kinematic − predicted base velocity
  model::Matrix3Xd J_foot_;
  BaseState out_;
};

}  // namespace groove::estimation
