#pragma once
// Internal: per-joint kinematics shared by the algorithms (placement X_PB(q), motion subspace).

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "groove/model/model.hpp"
#include "groove/model/sincos.hpp"
#include "groove/model/spatial.hpp"

namespace groove::model::detail {

// Rotation matrix of a (w, x, y, z) quaternion read from q, normalized first.
inline Eigen::Matrix3d base_rotation(const double* quat_wxyz) {
  return Eigen::Quaterniond(quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3])
      .normalized()
      .toRotationMatrix();
}

// X_PB of body `body` at configuration q (the full nq vector).
inline void joint_placement(const Body& body, const double* q, Transform& X_PB) {
  switch (body.joint) {
    case BodyJoint::kRevolute: {
      const double angle = q[body.idx_q];
      const SinCos sc = sincos(angle);
      const double s0 = sc.sin;
      const double c = sc.cos;
      const Eigen::Matrix3d& T = body.X_PJ.R;
      X_PB.p = body.X_PJ.p;
      const int code = body.axis_code;
      const double s = code >= 3 ? -s0 : s0;
      switch (code) {
        case 0:
        case 3:
          X_PB.R.col(0) = T.col(0);
          X_PB.R.col(1) = c * T.col(1) + s * T.col(2);
          X_PB.R.col(2) = c * T.col(2) - s * T.col(1);
          break;
        case 1:
        case 4:
          X_PB.R.col(0) = c * T.col(0) - s * T.col(2);
          X_PB.R.col(1) = T.col(1);
          X_PB.R.col(2) = c * T.col(2) + s * T.col(0);
          break;
        case 2:
        case 5:
          X_PB.R.col(0) = c * T.col(0) + s * T.col(1);
          X_PB.R.col(1) = c * T.col(1) - s * T.col(0);
          X_PB.R.col(2) = T.col(2);
          break;
        default:
          X_PB.R.noalias() = T * Eigen::AngleAxisd(angle, body.axis).toRotationMatrix();
          break;
      }
      break;
    }
    case BodyJoint::kPrismatic:
      X_PB.R = body.X_PJ.R;
      X_PB.p = body.X_PJ.p + body.X_PJ.R * (body.axis * q[body.idx_q]);
      break;
    case BodyJoint::kFreeFlyer: {
      const Eigen::Matrix3d R = base_rotation(q + body.idx_q + 3);
      const Eigen::Vector3d p(q[body.idx_q], q[body.idx_q + 1], q[body.idx_q + 2]);
      X_PB.R.noalias() = body.X_PJ.R * R;
      X_PB.p = body.X_PJ.R * p + body.X_PJ.p;
      break;
    }
    case BodyJoint::kNone:
      X_PB = Transform::Identity();
      break;
  }
}

// Motion subspace of a 1-DoF body in its own frame, times the joint rate.
inline Motion joint_motion(const Body& body, double rate) {
  if (body.joint == BodyJoint::kPrismatic) return {body.axis * rate, Eigen::Vector3d::Zero()};
  return {Eigen::Vector3d::Zero(), body.axis * rate};
}

// World-frame (about the world origin) motion subspace column of a 1-DoF body at pose X_WB.
inline Motion joint_column_world(const Body& body, const Transform& X_WB) {
  const Eigen::Vector3d axis_W = X_WB.R * body.axis;
  if (body.joint == BodyJoint::kPrismatic) return {axis_W, Eigen::Vector3d::Zero()};
  return {X_WB.p.cross(axis_W), axis_W};
}

// Forward pass shared by the world-frame algorithms: X_PB and X_WB of body i.
inline void update_placement(const Model& model, int i, const double* q, std::vector<Transform>& X_PB,
                             std::vector<Transform>& X_WB) {
  const Body& body = model.bodies()[i];
  joint_placement(body, q, X_PB[i]);
  if (body.parent == 0) {
    X_WB[i] = X_PB[i];
  } else {
    const Transform& X_WP = X_WB[body.parent];
    X_WB[i].R.noalias() = X_WP.R * X_PB[i].R;
    X_WB[i].p.noalias() = X_WP.R * X_PB[i].p;
    X_WB[i].p += X_WP.p;
  }
}

}  // namespace groove::model::detail
