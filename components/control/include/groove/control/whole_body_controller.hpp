#pragma once
// The whole-body controller of Focchi et al. (section II): CoM and base-orientation PD (eqs. 5, 6),
// the GRF QP (eq. 7) over the stance feet, and the map from forces to joint torques.
//
// @system WholeBodyController (one step per HAL tick, 1 kHz by default)
//   inputs   HalState          joint positions/velocities, project order (LF RF LH RH × HAA HFE KFE)
//            BaseState         base pose p_WB, q_WB; velocities v_WB (world), w_WB_B (base axes)
//            PlannerReference  CoM p/v/a, base R_d/ω_d/ω̇_d (world), stance flags, per-foot n_W and μ,
//                              swing foot targets p/v/a (world)
//   outputs  JointCommand      feed-forward joint torques, and with joint_kp/joint_kd > 0 joint
//                              impedance targets for the HAL's low-level loop (else kp = kd = 0)
//            GrfReport         desired forces, QP status/iterations/time, wrenches, friction margins,
//                              saturated joints, fallback flag
//   state    the previous QP active set (warm start), the last feasible forces (fallback)
//   params   WbcConfig (deploy/config/wbc.yaml)
//
// Per tick:
//   ẍ_d = a_ref + Kp_com (x_ref − x) + Kd_com (v_ref − v)                               (5)
//   ω̇_d = ω̇_ref + Kp_base e(R_d Rᵀ) + Kd_base (ω_ref − ω),  e = log map (rotation vector) (6)
//   b   = [ m (ẍ_d + g) ; I_G ω̇_d ],  g = (0, 0, 9.81), I_G the composite inertia about the CoM
//   f   = argmin (A f − b)ᵀ S (A f − b) + α fᵀ W f  s.t. friction pyramids, f_min ≤ n·f ≤ f_max  (7)
//         a stance foot with load fraction λ < 1 (the planner's handover ramp) gets W / λ² and λ f_min
//   stance leg i:  τ_i = g_i(q) − J_iᵀ f_i    (quasi-static map plus the leg links' own weight)
//   swing leg i:   τ_i = g_i(q) + J_iᵀ [Kp_sw (p_d − p) + Kd_sw (v_d − v)]  (Cartesian impedance)
// with g_i the joint part of the generalized gravity vector (for a tree, the torque that holds
// each leg's own links) and J_i the 3×3 block of leg i's joints in the world-axes Jacobian of the
// point the force acts at: for a stance foot its contact point, the foot sphere's centre moved by
// the sphere radius against the terrain normal (the ground pushes there, not at the centre: on a
// 30° slope taking the centre loses 17 N of the desired force), for a swing foot the centre.
//
// Joint impedance (joint_kp_Nm_rad, joint_kd_Nm_s_rad > 0; HyQ's low-level loop, whose share of
// the torque is the paper's feedback ratio): q_des is the leg IK of where each foot should be in
// the base frame if the base were where the planner wants it — base position shifted by the CoM
// error, orientation R_d — with a stance foot where it is and a swing foot at its target;
// q̇_des maps the feet's desired velocity relative to the base (CoM velocity reference) through
// the leg Jacobian. A leg whose IK fails gets no impedance that tick. The HAL adds
// kp (q_des − q) + kd (q̇_des − q̇) to the feed-forward torque.
// Torques are clamped to the URDF effort limits; the saturated joints are reported. With
// torque_limits_in_qp, τ_i (affine in f_i) enters the QP as three rows per stance leg so the
// forces are chosen within the limits in the first place.
//
// Failure handling: if the QP is not optimal, the last optimal forces are used, scaled down
// linearly to zero over fallback_blend_s, and GrfReport::holding_last_forces is set. Inputs with
// NaN never reach here (runtime's conversions reject them); the outputs are finite by construction.

#include <array>
#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "groove/model/data.hpp"
#include "groove/model/joint_map.hpp"
#include "groove/model/leg_ik.hpp"
#include "groove/model/model.hpp"
#include "groove/qp/grf_qp.hpp"
#include "groove/types/hal.hpp"
#include "groove/types/state.hpp"

namespace groove::control {

struct WbcConfig {
  double rate_hz = 1000.0;                                     // how often step() is called
  Eigen::Vector3d kp_com{Eigen::Vector3d::Constant(100.0)};   // 1/s², per world axis
  Eigen::Vector3d kd_com{Eigen::Vector3d::Constant(20.0)};    // 1/s
  Eigen::Vector3d kp_base{Eigen::Vector3d::Constant(100.0)};  // 1/s², per world axis
  Eigen::Vector3d kd_base{Eigen::Vector3d::Constant(20.0)};   // 1/s
  qp::Vector6d s_diag{(qp::Vector6d() << 1, 1, 1, 10, 10, 10).finished()};  // wrench weights
  double alpha = 1e-3;                                         // force regulariser weight
  Eigen::Vector3d w_diag{Eigen::Vector3d::Ones()};             // per-foot W (x, y, z in world)
  double f_min_N = 10.0;                                       // normal force bounds, stance feet
  double f_max_N = 1500.0;
  Eigen::Vector3d kp_swing{Eigen::Vector3d::Constant(1500.0)};  // N/m, world axes
  Eigen::Vector3d kd_swing{Eigen::Vector3d::Constant(80.0)};    // N s/m
  bool base_com_approximation = false;   // the paper's x_com ≈ CoM of the base body
  bool torque_limits_in_qp = false;
  double torque_limit_margin = 1.0;      // fraction of the URDF effort limit used
  double fallback_blend_s = 0.2;         // last feasible forces fade out over this time
  Eigen::Vector3d joint_kp_Nm_rad{Eigen::Vector3d::Constant(150.0)};  // HAA, HFE, KFE of every leg; 0: none
  Eigen::Vector3d joint_kd_Nm_s_rad{Eigen::Vector3d::Constant(6.0)};
  // false: swing legs get no joint impedance and kp_swing/kd_swing alone track them. Joint-space
  // stiffness is anisotropic at the foot: a swing foot that meets the terrain before its target is
  // pushed sideways as well as into it and slides under the light load until the touch-down is
  // detected; an isotropic Cartesian impedance pushes it along the error only.
  bool joint_impedance_in_swing = false;
};

enum class WbcStatus : std::uint8_t {
  kOk = 0,
  kQpFallback = 1,     // QP not optimal: last feasible forces, fading out
  kNoStance = 2,       // no stance foot: swing impedance and gravity compensation only
  kBadInput = 3,       // reference not usable (e.g. a stance foot without a unit normal)
};

class WholeBodyController {
 public:
  // Throws std::invalid_argument on a config out of range or a model/map mismatch.
  WholeBodyController(const model::Model& model, const model::JointMapSpec& joint_map, const WbcConfig& config);

  // One control tick. No allocation, no exception.
  WbcStatus step(const HalState& hal, const BaseState& base, const PlannerReference& reference,
                 JointCommand& command, GrfReport& report);

  // Forgets the warm start and the fallback forces (after a mode change or a gap in the inputs).
  void reset();

  const WbcConfig& config() const { return config_; }
  // Whole-robot mass used in b [kg].
  double mass() const { return mass_; }
  // The last step's CoM and its velocity (world) and base orientation error (rotation vector):
  // what the PD acted on, for reports and tests.
  const Eigen::Vector3d& com_position() const { return p_WC_; }
  const Eigen::Vector3d& com_velocity() const { return v_WC_; }
  const Eigen::Vector3d& base_orientation_error() const { return orientation_error_; }

 private:
  void set_configuration(const HalState& hal, const BaseState& base);
  void compute_com();
  bool build_task(const PlannerReference& reference, const Eigen::Matrix<double, 6, 1>& wrench,
                  const FootPositions& p_WF);
  void add_torque_rows(Leg leg, qp::FootContact& contact) const;
  void joint_targets(const PlannerReference& reference, const BaseState& base, const FootPositions& p_WF,
                     JointCommand& command) const;

  const model::Model& model_;
  model::Data data_;
  model::JointMap map_;
  WbcConfig config_;
  double mass_ = 0.0;
  int base_body_ = 0;
  JointVector effort_limit_Nm_;
  double foot_radius_m_ = 0.0;
  model::LegIk leg_ik_;

  // Per-tick workspace, sized at construction.
  Eigen::VectorXd q_;
  Eigen::VectorXd v_;
  Eigen::VectorXd gravity_;
  std::array<model::Matrix3Xd, kNumLegs> J_foot_;  // 3×nv world-axes foot Jacobians
  std::array<Eigen::Matrix3d, kNumLegs> J_leg_;    // 3×3 leg-joint blocks
  std::array<Eigen::Vector3d, kNumLegs> g_leg_;    // joint gravity torques per leg
  Eigen::Vector3d p_WC_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d v_WC_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d orientation_error_{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d I_G_W_{Eigen::Matrix3d::Identity()};

  qp::GrfTask task_;
  qp::GrfProblem problem_;
  qp::GrfQp solver_;
  qp::GrfSolution solution_;
  bool warm_ = false;

  FootForces last_feasible_f_W_{};
  FootFlags last_feasible_stance_{};
  bool have_feasible_ = false;
  int fallback_ticks_ = 0;
};

// Rotation vector of R (the log map SO(3) -> R³), the e(·) of eq. (6). |result| <= π.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R);

}  // namespace groove::control
