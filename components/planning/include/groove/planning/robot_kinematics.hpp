#pragma once
// What the planner needs from the robot model each tick, from the base state and the joint
// readings: foot centres and whole-body CoM in the world, each leg's contact force estimated from
// its measured joint torques, and the leg IK to check that a foothold is reachable.
//
// Force estimate per leg i (3×3, quasi-static, the inverse of the controller's torque map):
//   τ_i = g_i(q) − J_iᵀ f_i   ⇒   f_i ≈ −J_i⁻ᵀ (τ_i − g_i)
// with τ_i the leg's measured joint torques, g_i its part of the generalized gravity, J_i the 3×3
// block of its joints in the world-axes foot Jacobian and f_i the force the ground exerts on the
// foot (world axes). It neglects the leg's inertial and velocity-product torques: it is a
// quasi-static estimate. For a swing leg under the controller's Cartesian impedance it returns
// minus the impedance force, i.e. it grows when the ground holds the foot back from its target.
// Near a singular leg Jacobian (|det J_i| < kMinJacobianDeterminant) the estimate is zero and
// marked invalid.

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "groove/model/data.hpp"
#include "groove/model/joint_map.hpp"
#include "groove/model/leg_ik.hpp"
#include "groove/model/model.hpp"
#include "groove/types/hal.hpp"
#include "groove/types/state.hpp"

namespace groove::planning {

class RobotKinematics {
 public:
  static constexpr double kMinJacobianDeterminant = 1e-6;  // [m³]

  // Throws std::invalid_argument if the model has no floating base or the joint map does not fit.
  RobotKinematics(const model::Model& model, const model::JointMapSpec& joint_map);

  // Recomputes everything below from the base pose and the joint positions and torques.
  // Allocation-free.
  // n_W: the terrain normal under each foot (unit), for the contact point of the force estimate.
  void update(const BaseState& base, const HalState& hal, const FootPositions& n_W);

  const FootPositions& p_WF() const { return p_WF_; }      // foot centres [m]
  const Eigen::Vector3d& p_WC() const { return p_WC_; }     // whole-robot CoM [m]
  const FootForces& f_W() const { return f_W_; }            // estimated ground-on-foot forces [N]
  const FootFlags& force_valid() const { return force_valid_; }
  const Eigen::Vector3d& p_WB() const { return p_WB_; }
  const Eigen::Quaterniond& q_WB() const { return q_WB_; }

  // Foot-sphere radius [m] (the URDF collision sphere on the foot frame's link; 0 if none).
  double foot_radius() const { return foot_radius_m_; }

  // True if the leg reaches foot centre p_WF with the base at (p_WB, q_WB), inside its joint
  // limits, with HyQ's inward knees. Allocation-free.
  bool reachable(Leg leg, const Eigen::Vector3d& p_WF, const Eigen::Vector3d& p_WB,
                 const Eigen::Quaterniond& q_WB) const;

 private:
  const model::Model& model_;
  model::JointMap map_;
  model::LegIk ik_;
  model::Data data_;
  Eigen::VectorXd q_;
  model::Matrix3Xd J_;
  double foot_radius_m_ = 0.0;

  FootPositions p_WF_{};
  Eigen::Vector3d p_WC_{Eigen::Vector3d::Zero()};
  FootForces f_W_{};
  FootFlags force_valid_{};
  Eigen::Vector3d p_WB_{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond q_WB_{Eigen::Quaterniond::Identity()};
};

}  // namespace groove::planning
