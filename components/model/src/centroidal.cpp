#include "groove/model/centroidal.hpp"

#include "groove/types/check.hpp"
#include "joint_motion.hpp"

namespace groove::model {

using detail::joint_column_world;
using detail::update_placement;

namespace {

// Forward kinematics and subtree masses and first moments (world axes), leaves to root.
void subtree_mass_moments(const Model& model, Data& data, const double* q) {
  const auto& bodies = model.bodies();
  const int n = model.num_bodies();
  data.subtree_mass[0] = bodies[0].inertia.mass();
  data.subtree_first_moment_W[0] = bodies[0].inertia.first_moment();
  for (int i = 1; i < n; ++i) {
    update_placement(model, i, q, data.X_PB, data.X_WB);
    const Transform& X_WB = data.X_WB[i];
    const double m = bodies[i].inertia.mass();
    data.subtree_mass[i] = m;
    data.subtree_first_moment_W[i] = X_WB.R * bodies[i].inertia.first_moment() + m * X_WB.p;
  }
  for (int i = n - 1; i >= 1; --i) {
    const int parent = bodies[i].parent;
    data.subtree_mass[parent] += data.subtree_mass[i];
    data.subtree_first_moment_W[parent] += data.subtree_first_moment_W[i];
  }
  data.p_WCom = data.subtree_first_moment_W[0] / data.subtree_mass[0];
}

}  // namespace

const Eigen::Vector3d& center_of_mass(const Model& model, Data& data,
                                      const Eigen::Ref<const Eigen::VectorXd>& q) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  subtree_mass_moments(model, data, q.data());
  return data.p_WCom;
}

const Matrix3Xd& com_jacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  subtree_mass_moments(model, data, q.data());
  const double inv_mass = 1.0 / data.subtree_mass[0];
  const auto& bodies = model.bodies();
  for (int i = 1; i < model.num_bodies(); ++i) {
    const Body& body = bodies[i];
    const Transform& X_WB = data.X_WB[i];
    const double m = data.subtree_mass[i] * inv_mass;
    // Subtree CoM relative to the joint, scaled by the subtree's share of the mass.
    const Eigen::Vector3d r = (data.subtree_first_moment_W[i] - data.subtree_mass[i] * X_WB.p) * inv_mass;
    switch (body.joint) {
      case BodyJoint::kRevolute:
        data.J_com.col(body.idx_v) = (X_WB.R * body.axis).cross(r);
        break;
      case BodyJoint::kPrismatic:
        data.J_com.col(body.idx_v) = m * (X_WB.R * body.axis);
        break;
      case BodyJoint::kFreeFlyer:
        data.J_com.middleCols<3>(body.idx_v) = m * X_WB.R;
        data.J_com.middleCols<3>(body.idx_v + 3) = -skew(r) * X_WB.R;
        break;
      case BodyJoint::kNone:
        break;
    }
  }
  return data.J_com;
}

CompositeInertia composite_inertia(const Model& model, Data& data,
                                   const Eigen::Ref<const Eigen::VectorXd>& q) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  const auto& bodies = model.bodies();
  SpatialInertia total = bodies[0].inertia;
  for (int i = 1; i < model.num_bodies(); ++i) {
    update_placement(model, i, q.data(), data.X_PB, data.X_WB);
    data.Y_W[i] = bodies[i].inertia.transformed(data.X_WB[i]);
    total += data.Y_W[i];
  }
  return {total.mass(), total.com(), total.inertia_about_com()};
}

const Matrix6Xd& centroidal_momentum_matrix(const Model& model, Data& data,
                                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  const auto& bodies = model.bodies();
  const int n = model.num_bodies();
  data.Y_W[0] = bodies[0].inertia;
  for (int i = 1; i < n; ++i) {
    const Body& body = bodies[i];
    update_placement(model, i, q.data(), data.X_PB, data.X_WB);
    data.Y_W[i] = body.inertia.transformed(data.X_WB[i]);
    if (body.joint == BodyJoint::kFreeFlyer) {
      data.J.middleCols<6>(body.idx_v) = data.X_WB[i].motion_matrix();
    } else {
      const Motion S = joint_column_world(body, data.X_WB[i]);
      data.J.col(body.idx_v) << S.linear, S.angular;
    }
  }
  // Subtree inertias, leaves to root; a joint's column of momentum is its subtree's inertia times
  // its motion, about the world origin, shifted to the CoM at the end.
  for (int i = n - 1; i >= 1; --i) {
    const Body& body = bodies[i];
    for (int k = body.idx_v; k < body.idx_v + body.nv; ++k) {
      const Force h = data.Y_W[i] * Motion{data.J.col(k).head<3>(), data.J.col(k).tail<3>()};
      data.F.col(k) << h.linear, h.angular;
    }
    data.Y_W[body.parent] += data.Y_W[i];
  }
  data.p_WCom = data.Y_W[0].com();
  for (int k = 0; k < model.nv(); ++k) {
    const Eigen::Vector3d linear = data.F.col(k).head<3>();
    data.A_G.col(k) << linear, data.F.col(k).tail<3>() - data.p_WCom.cross(linear);
  }
  return data.A_G;
}

}  // namespace groove::model
