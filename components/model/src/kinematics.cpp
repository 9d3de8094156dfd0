#include "groove/model/kinematics.hpp"

#include "groove/types/check.hpp"
#include "joint_motion.hpp"

namespace groove::model {

using detail::joint_column_world;
using detail::joint_motion;
using detail::update_placement;

void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  for (int i = 1; i < model.num_bodies(); ++i) update_placement(model, i, q.data(), data.X_PB, data.X_WB);
}

void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  GROOVE_CHECK_ARGUMENT_SIZE(v.size(), model.nv());
  const auto& bodies = model.bodies();
  for (int i = 1; i < model.num_bodies(); ++i) {
    const Body& body = bodies[i];
    update_placement(model, i, q.data(), data.X_PB, data.X_WB);
    if (body.joint == BodyJoint::kFreeFlyer) {
      data.v_B[i] = {v.segment<3>(body.idx_v), v.segment<3>(body.idx_v + 3)};
    } else {
      data.v_B[i] = data.X_PB[i].act_inv(data.v_B[body.parent]) + joint_motion(body, v[body.idx_v]);
    }
  }
}

Transform frame_pose(const Model& model, const Data& data, int frame) {
  GROOVE_CHECK_ARGUMENT(frame >= 0 && frame < static_cast<int>(model.frames().size()), "frame id");
  const Frame& f = model.frames()[frame];
  return data.X_WB[f.body] * f.X_BF;
}

Motion frame_velocity(const Model& model, const Data& data, int frame, ReferenceFrame reference) {
  GROOVE_CHECK_ARGUMENT(frame >= 0 && frame < static_cast<int>(model.frames().size()), "frame id");
  const Frame& f = model.frames()[frame];
  const Motion& v_B = data.v_B[f.body];
  // Twist at the frame origin, in body axes.
  const Motion v_at_frame{v_B.linear + v_B.angular.cross(f.X_BF.p), v_B.angular};
  const Eigen::Matrix3d R = reference == ReferenceFrame::kLocal ? Eigen::Matrix3d(f.X_BF.R.transpose())
                                                                : data.X_WB[f.body].R;
  return {R * v_at_frame.linear, R * v_at_frame.angular};
}

const Matrix6Xd& compute_joint_jacobians(const Model& model, Data& data,
                                         const Eigen::Ref<const Eigen::VectorXd>& q) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  const auto& bodies = model.bodies();
  for (int i = 1; i < model.num_bodies(); ++i) {
    const Body& body = bodies[i];
    update_placement(model, i, q.data(), data.X_PB, data.X_WB);
    if (body.joint == BodyJoint::kFreeFlyer) {
      data.J.middleCols<6>(body.idx_v) = data.X_WB[i].motion_matrix();
    } else {
      const Motion S = joint_column_world(body, data.X_WB[i]);
      data.J.col(body.idx_v) << S.linear, S.angular;
    }
  }
  return data.J;
}

namespace {

// Calls column(j, linear, angular) for each DoF j moving `body`, with the world-axes velocity of
// the point p_W and the angular velocity produced by a unit rate of that DoF.
template <typename Column>
void for_each_supporting_column(const Model& model, const Data& data, int body,
                                const Eigen::Vector3d& p_W, Column&& column) {
  const auto& bodies = model.bodies();
  for (int j = body; j > 0; j = bodies[j].parent) {
    const Body& b = bodies[j];
    const Transform& X_WJ = data.X_WB[j];
    const Eigen::Vector3d r_W = p_W - X_WJ.p;
    switch (b.joint) {
      case BodyJoint::kRevolute: {
        const Eigen::Vector3d axis_W = X_WJ.R * b.axis;
        column(b.idx_v, axis_W.cross(r_W), axis_W);
        break;
      }
      case BodyJoint::kPrismatic:
        column(b.idx_v, X_WJ.R * b.axis, Eigen::Vector3d::Zero());
        break;
      case BodyJoint::kFreeFlyer:
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d e_W = X_WJ.R.col(k);
          column(b.idx_v + k, e_W, Eigen::Vector3d::Zero());
          column(b.idx_v + 3 + k, e_W.cross(r_W), e_W);
        }
        break;
      case BodyJoint::kNone:
        break;
    }
  }
}

}  // namespace

void frame_jacobian(const Model& model, const Data& data, int frame, ReferenceFrame reference,
                    Eigen::Ref<Matrix6Xd> J) {
  GROOVE_CHECK_ARGUMENT(frame >= 0 && frame < static_cast<int>(model.frames().size()), "frame id");
  GROOVE_CHECK_ARGUMENT_SIZE(J.cols(), model.nv());
  const Frame& f = model.frames()[frame];
  const Transform X_WF = data.X_WB[f.body] * f.X_BF;
  J.setZero();
  if (reference == ReferenceFrame::kLocalWorldAligned) {
    for_each_supporting_column(model, data, f.body, X_WF.p,
                               [&](int k, const Eigen::Vector3d& lin, const Eigen::Vector3d& ang) {
                                 J.col(k) << lin, ang;
                               });
  } else {
    const Eigen::Matrix3d R_FW = X_WF.R.transpose();
    for_each_supporting_column(model, data, f.body, X_WF.p,
                               [&](int k, const Eigen::Vector3d& lin, const Eigen::Vector3d& ang) {
                                 J.col(k) << R_FW * lin, R_FW * ang;
                               });
  }
}

void point_jacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p_W,
                    Eigen::Ref<Matrix3Xd> J_W) {
  GROOVE_CHECK_ARGUMENT(body >= 0 && body < model.num_bodies(), "body id");
  GROOVE_CHECK_ARGUMENT_SIZE(J_W.cols(), model.nv());
  J_W.setZero();
  for_each_supporting_column(model, data, body, p_W,
                             [&](int k, const Eigen::Vector3d& lin, const Eigen::Vector3d&) {
                               J_W.col(k) = lin;
                             });
}

void add_point_force(const Model& model, const Data& data, int body, const Eigen::Vector3d& p_W,
                     const Eigen::Vector3d& f_W, Eigen::Ref<Eigen::VectorXd> tau) {
  GROOVE_CHECK_ARGUMENT(body >= 0 && body < model.num_bodies(), "body id");
  GROOVE_CHECK_ARGUMENT_SIZE(tau.size(), model.nv());
  for_each_supporting_column(model, data, body, p_W,
                             [&](int k, const Eigen::Vector3d& lin, const Eigen::Vector3d&) {
                               tau[k] += lin.dot(f_W);
                             });
}

Force point_force_in_body(const Data& data, int body, const Eigen::Vector3d& p_W,
                          const Eigen::Vector3d& f_W) {
  const Transform& X_WB = data.X_WB[body];
  const Eigen::Vector3d f_B = X_WB.R.transpose() * f_W;
  const Eigen::Vector3d p_B = X_WB.R.transpose() * (p_W - X_WB.p);
  return {f_B, p_B.cross(f_B)};
}

}  // namespace groove::model
