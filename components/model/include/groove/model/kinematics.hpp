#pragma once
// Forward kinematics, frame placements and velocities, Jacobians, and the J^T f mapping.
//
// Jacobian conventions (rows [linear; angular]; columns follow v, see model.hpp):
// - data.J (compute_joint_jacobians): each joint's motion in world axes about the world origin
//   (Pinocchio's WORLD), the building block of the world-frame algorithms.
// - frame_jacobian, kLocalWorldAligned: linear rows give the velocity of the frame origin in world
//   axes, angular rows the angular velocity in world axes. kLocal: both in the frame's own axes.
// - point_jacobian: 3×nv, the world-axes velocity of a point fixed on a body.
// Columns of joints that do not move the frame/point are zero. All functions here except
// forward_kinematics and compute_joint_jacobians read data.X_WB, so call one of those (or any
// algorithm that fills X_WB) first. None allocates; inputs passed as Eigen::Ref bind to vectors and
// blocks without copies.

#include <Eigen/Core>

#include "groove/model/data.hpp"
#include "groove/model/model.hpp"
#include "groove/model/spatial.hpp"

namespace groove::model {

enum class ReferenceFrame { kLocal, kLocalWorldAligned };

// Fills data.X_PB and data.X_WB. q: nq.
void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);
// Also fills data.v_B (body twists in body axes). v: nv.
void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v);

// Pose X_WF of a frame.
Transform frame_pose(const Model& model, const Data& data, int frame);
// Twist of a frame after forward_kinematics(q, v): [velocity of the frame origin; angular
// velocity], in the frame's axes (kLocal) or world axes (kLocalWorldAligned).
Motion frame_velocity(const Model& model, const Data& data, int frame, ReferenceFrame reference);

// Forward kinematics and data.J (6×nv, world axes about the world origin).
const Matrix6Xd& compute_joint_jacobians(const Model& model, Data& data,
                                         const Eigen::Ref<const Eigen::VectorXd>& q);

// 6×nv Jacobian of a frame. J must be 6×nv.
void frame_jacobian(const Model& model, const Data& data, int frame, ReferenceFrame reference,
                    Eigen::Ref<Matrix6Xd> J);

// 3×nv world-axes linear Jacobian of the point of `body` currently at p_W. J_W must be 3×nv.
void point_jacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p_W,
                    Eigen::Ref<Matrix3Xd> J_W);

// tau += J(body, p_W)^T f_W: the generalized force of a force f_W [N] (world axes) applied at the
// point of `body` currently at p_W. tau: nv.
void add_point_force(const Model& model, const Data& data, int body, const Eigen::Vector3d& p_W,
                     const Eigen::Vector3d& f_W, Eigen::Ref<Eigen::VectorXd> tau);

// The spatial force in body axes (about the body origin) of a force f_W applied at p_W, the form
// rnea and aba take for external forces.
Force point_force_in_body(const Data& data, int body, const Eigen::Vector3d& p_W,
                          const Eigen::Vector3d& f_W);

}  // namespace groove::model
