#include "groove/planning/robot_kinematics.hpp"

#include <cmath>
#include <stdexcept>

#include "groove/model/centroidal.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/rnea.hpp"

namespace groove::planning {

RobotKinematics::RobotKinematics(const model::Model& model, const model::JointMapSpec& joint_map)
    : model_(model),
      map_(model, joint_map),
      ik_(model, map_),
      data_(model),
      q_(Eigen::VectorXd::Zero(model.nq())),
      J_(model::Matrix3Xd::Zero(3, model.nv())) {
  if (!model.floating_base()) throw std::invalid_argument("planner: the robot model needs a floating base");
  const auto& frames = model.frames();
  for (const auto& sphere : model.collision_spheres()) {
    if (sphere.link == frames[static_cast<std::size_t>(map_.foot_frame(Leg::LF))].name) foot_radius_m_ = sphere.radius;
  }
  for (auto& f : f_W_) f.setZero();
  for (auto& p : p_WF_) p.setZero();
}

void RobotKinematics::update(const BaseState& base, const HalState& hal, const FootPositions& n_W) {
  p_WB_ = base.p_WB;
  q_WB_ = base.q_WB.normalized();
  q_.head<3>() = p_WB_;
  q_[3] = q_WB_.w();
  q_[4] = q_WB_.x();
  q_[5] = q_WB_.y();
  q_[6] = q_WB_.z();
  map_.set_positions(hal.q_rad, q_);
  p_WC_ = model::center_of_mass(model_, data_, q_);  // also fills the body poses X_WB
  const JointVector g_joints = map_.velocities(model::generalized_gravity(model_, data_, q_));
  for (const Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    const int frame = map_.foot_frame(leg);
    p_WF_[i] = model::frame_pose(model_, data_, frame).p;
    // The ground pushes on the sphere at its contact point, a radius below the centre along the
    // terrain normal: that point's Jacobian maps the force into the torques.
    const Eigen::Vector3d p_WP = p_WF_[i] - foot_radius_m_ * n_W[i];
    model::point_jacobian(model_, data_, model_.frames()[static_cast<std::size_t>(frame)].body, p_WP, J_);
    Eigen::Matrix3d J_leg;
    for (int j = 0; j < kJointsPerLeg; ++j) J_leg.col(j) = J_.col(map_.idx_v(joint_index(leg, static_cast<LegJoint>(j))));
    const Eigen::Vector3d tau = hal.tau_measured_Nm.segment<3>(joint_index(leg, LegJoint::HAA));
    const Eigen::Vector3d g = g_joints.segment<3>(joint_index(leg, LegJoint::HAA));
    force_valid_[i] = std::abs(J_leg.determinant()) >= kMinJacobianDeterminant;
    f_W_[i] = force_valid_[i] ? Eigen::Vector3d(-J_leg.transpose().partialPivLu().solve(tau - g)) : Eigen::Vector3d::Zero();
  }
}

bool RobotKinematics::reachable(Leg leg, const Eigen::Vector3d& p_WF, const Eigen::Vector3d& p_WB,
                                const Eigen::Quaterniond& q_WB) const {
  const Eigen::Vector3d p_BF = q_WB.conjugate() * (p_WF - p_WB);
  return ik_.solve(leg, p_BF, model::kInwardKnees[static_cast<std::size_t>(index(leg))]).status == model::IkStatus::kOk;
}

}  // namespace groove::planning
