#pragma once
// Plain data of the estimation, planning, control, operator, system and simulation message
// families. Frames in names (monogram notation: p_WB = position of base B in world W, expressed in
// W unless a trailing _B says otherwise). components/runtime converts these to and from IDL.

#include <array>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "groove/types/robot.hpp"

namespace groove {

// `estimator/state`
enum class EstimatorStatus : std::uint8_t { kNotConverged = 0, kOk = 1, kDegraded = 2 };

struct BaseState {
  std::uint64_t tick = 0;
  EstimatorStatus status = EstimatorStatus::kNotConverged;
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};           // m
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d v_WB{Eigen::Vector3d::Zero()};           // m/s, base origin, world frame
  Eigen::Vector3d w_WB_B{Eigen::Vector3d::Zero()};         // rad/s, base frame
  Eigen::Matrix<double, 9, 9> covariance{Eigen::Matrix<double, 9, 9>::Zero()};  // (p, v, θ), world
  std::array<double, kNumLegs> contact_probability{};
};

// `planner/reference`
enum class PlannerMode : std::uint8_t {
  kIdle = 0, kStandUp = 1, kStand = 2, kCrawl = 3, kStopping = 4, kSitDown = 5, kHalted = 6
};

struct PlannerReference {
  std::uint64_t tick = 0;
  PlannerMode mode = PlannerMode::kIdle;
  double gait_phase = 0.0;
  Eigen::Vector3d p_WC{Eigen::Vector3d::Zero()};          // CoM position, m
  Eigen::Vector3d v_WC{Eigen::Vector3d::Zero()};          // m/s
  Eigen::Vector3d a_WC{Eigen::Vector3d::Zero()};          // m/s²
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};  // desired base orientation R_d
  Eigen::Vector3d w_WB{Eigen::Vector3d::Zero()};          // rad/s, world frame
  Eigen::Vector3d wd_WB{Eigen::Vector3d::Zero()};         // rad/s², world frame
  FootFlags stance{};
  FootPositions n_W{zero_per_foot()};                                    // unit terrain normal per foot
  std::array<double, kNumLegs> mu{};
  // Stance feet, (0, 1]: 1 = fully loaded; the planner ramps it down before a lift-off and up after
  // a touch-down, and the controller moves the foot's force off or onto it accordingly.
  std::array<double, kNumLegs> load_fraction{1.0, 1.0, 1.0, 1.0};
  FootPositions p_WF{zero_per_foot()};                                   // foothold or swing target, m
  FootPositions v_WF{zero_per_foot()};                                   // m/s
  FootPositions a_WF{zero_per_foot()};                                   // m/s²
};

// `wbc/grf`
enum class QpStatus : std::uint8_t {
  kOptimal = 0, kInfeasible = 1, kIterationLimit = 2, kIllPosed = 3, kNotSolved = 4
};

struct GrfReport {
  std::uint64_t tick = 0;
  FootFlags stance{};
  FootForces f_W{zero_per_foot()};                                        // N, ground on robot
  QpStatus qp_status = QpStatus::kNotSolved;
  std::uint32_t qp_iterations = 0;
  double qp_solve_time_us = 0.0;
  Eigen::Matrix<double, 6, 1> desired_wrench{Eigen::Matrix<double, 6, 1>::Zero()};   // (F, M about CoM), world
  Eigen::Matrix<double, 6, 1> achieved_wrench{Eigen::Matrix<double, 6, 1>::Zero()};
  std::array<double, kNumLegs> friction_margin_N{};
  std::array<bool, kNumJoints> joint_saturated{};
  bool holding_last_forces = false;
  // Of the command's feed-forward torque, what is feedback on the leg's state: the swing legs'
  // Cartesian impedance Jᵀ f_swing (the feedback ratio counts it as such); zero on stance legs.
  JointVector feedback_torque_Nm{JointVector::Zero()};
};

// `operator/command`
enum class OperatorAction : std::uint8_t { kStand = 0, kCrawl = 1, kStop = 2, kSitDown = 3 };

struct OperatorCommand {
  OperatorAction action = OperatorAction::kStand;
  double forward_speed_m_s = 0.0;
  double lateral_speed_m_s = 0.0;
  double step_length_m = 0.0;
  double yaw_rate_rad_s = 0.0;
};

// `system/heartbeat`
enum class ProcessState : std::uint8_t {
  kStarting = 0, kReady = 1, kRunning = 2, kDegraded = 3, kStopping = 4, kFault = 5
};

// `sim/ground_truth`
struct GroundTruth {
  std::uint64_t tick = 0;
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d v_WB{Eigen::Vector3d::Zero()};           // world frame
  Eigen::Vector3d w_WB_B{Eigen::Vector3d::Zero()};         // base frame
  Eigen::Vector3d p_WC{Eigen::Vector3d::Zero()};
  Eigen::Vector3d v_WC{Eigen::Vector3d::Zero()};
  FootFlags foot_contact{};
  FootPositions p_WF{zero_per_foot()};
  FootForces f_W{zero_per_foot()};                                        // terrain on foot
  FootPositions v_slip_W{zero_per_foot()};
  // The surface a foot presses on most: its true unit normal and friction coefficient (the
  // simulator's terrain; zero for a foot in the air).
  FootPositions n_contact_W{zero_per_foot()};
  std::array<double, kNumLegs> mu_contact{};
};

// Where a component takes the base state from: estimator/state, or sim/ground_truth (simulation
// only, `--state-source ground-truth`).
enum class StateSource : std::uint8_t { kEstimator = 0, kGroundTruth = 1 };

// The base state a component uses when started with `--state-source ground-truth` (simulation
// only): what the simulator knows, marked converged.
inline BaseState base_state_from_ground_truth(const GroundTruth& truth) {
  BaseState state;
  state.tick = truth.tick;
  state.status = EstimatorStatus::kOk;
  state.p_WB = truth.p_WB;
  state.q_WB = truth.q_WB;
  state.v_WB = truth.v_WB;
  state.w_WB_B = truth.w_WB_B;
  for (std::size_t i = 0; i < kNumLegs; ++i) state.contact_probability[i] = truth.foot_contact[i] ? 1.0 : 0.0;
  return state;
}

// `sim/disturbance`
struct Disturbance {
  std::array<char, 64> body{};                             // NUL-terminated link name
  Eigen::Vector3d force_W{Eigen::Vector3d::Zero()};        // N, at the body frame origin
  Eigen::Vector3d torque_W{Eigen::Vector3d::Zero()};       // N m
  double duration_s = 0.0;
};

}  // namespace groove
