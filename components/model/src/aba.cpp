#include "groove/model/aba.hpp"

#include "groove/types/check.hpp"
#include "joint_motion.hpp"

namespace groove::model {
namespace {

using detail::joint_column_world;
using detail::update_placement;

template <bool kExternal>
void aba_passes(const Model& model, Data& data, const double* q, const double* v, const double* tau,
                const Force* f_ext_B) {
  const auto& bodies = model.bodies();
  const int n = model.num_bodies();

  // Pass 1: kinematics, velocity-product terms and rigid-body inertias, all in world axes.
  data.v_W[0] = Motion::Zero();
  for (int i = 1; i < n; ++i) {
    const Body& body = bodies[i];
    update_placement(model, i, q, data.X_PB, data.X_WB);
    const Transform& X_WB = data.X_WB[i];
    const SpatialInertia Y = body.inertia.transformed(X_WB);
    Motion& v_i = data.v_W[i];
    if (body.joint == BodyJoint::kFreeFlyer) {
      const int k = body.idx_v;
      v_i = X_WB.act(Motion{Eigen::Vector3d(v[k], v[k + 1], v[k + 2]), Eigen::Vector3d(v[k + 3], v[k + 4], v[k + 5])});
      data.J.middleCols<6>(k) = X_WB.motion_matrix();
      data.c_W[i] = Motion::Zero();
    } else {
      const Motion S = joint_column_world(body, X_WB);
      data.J.col(body.idx_v) << S.linear, S.angular;
      const Motion v_joint = S * v[body.idx_v];
      v_i = data.v_W[body.parent] + v_joint;
      data.c_W[i] = v_i.cross(v_joint);
    }
    data.IA_W[i] = Y.matrix();
    data.pA_W[i] = v_i.cross(Y * v_i);
    if constexpr (kExternal) data.pA_W[i] -= X_WB.act(f_ext_B[i]);
  }

  // Pass 2: articulated inertias and bias forces, leaves to root.
  for (int i = n - 1; i >= 1; --i) {
    const Body& body = bodies[i];
    const Matrix6d& IA = data.IA_W[i];
    const Vector6d pA = data.pA_W[i].vector();
    if (body.joint == BodyJoint::kFreeFlyer) {
      // Six DoF with an invertible S: solve IA a_B = S^-T tau_B - pA for the base's whole
      // acceleration instead of forming Sᵀ IA S.
      const int k = body.idx_v;
      const Force tau_base{Eigen::Vector3d(tau[k], tau[k + 1], tau[k + 2]),
                           Eigen::Vector3d(tau[k + 3], tau[k + 4], tau[k + 5])};
      data.D_base.compute(IA);
      data.u_base = data.X_WB[i].act(tau_base).vector() - pA;
      continue;  // the universe needs no articulated inertia
    }
    const Vector6d S = data.J.col(body.idx_v);
    const Vector6d U = IA * S;
    const double D_inv = 1.0 / S.dot(U);
    const double u = tau[body.idx_v] - S.dot(pA);
    data.U[i] = U;
    data.D_inv[i] = D_inv;
    data.u[i] = u;
    if (body.parent == 0) continue;
    const Matrix6d Ia = IA - (D_inv * U) * U.transpose();
    const Vector6d pa = pA + Ia * data.c_W[i].vector() + (D_inv * u) * U;
    data.IA_W[body.parent] += Ia;
    data.pA_W[body.parent] += Force::FromVector(pa);
  }

  // Pass 3: accelerations, root to leaves; gravity as an upward acceleration of the universe.
  data.a_W[0] = {-model.gravity(), Eigen::Vector3d::Zero()};
  for (int i = 1; i < n; ++i) {
    const Body& body = bodies[i];
    const Vector6d a_parent = (data.a_W[body.parent] + data.c_W[i]).vector();
    if (body.joint == BodyJoint::kFreeFlyer) {
      const Motion a_base = Motion::FromVector(data.D_base.solve(data.u_base));
      const Motion ddq_base = data.X_WB[i].act_inv(a_base - Motion::FromVector(a_parent));
      data.ddq.segment<3>(body.idx_v) = ddq_base.linear;
      data.ddq.segment<3>(body.idx_v + 3) = ddq_base.angular;
      data.a_W[i] = a_base;
    } else {
      const Vector6d& U = data.U[i];
      const double ddq = data.D_inv[i] * (data.u[i] - U.dot(a_parent));
      data.ddq[body.idx_v] = ddq;
      data.a_W[i] = Motion::FromVector(a_parent + data.J.col(body.idx_v) * ddq);
    }
  }
}

}  // namespace

const Eigen::VectorXd& aba(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v,
                           const Eigen::Ref<const Eigen::VectorXd>& tau) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  GROOVE_CHECK_ARGUMENT_SIZE(v.size(), model.nv());
  GROOVE_CHECK_ARGUMENT_SIZE(tau.size(), model.nv());
  aba_passes<false>(model, data, q.data(), v.data(), tau.data(), nullptr);
  return data.ddq;
}

const Eigen::VectorXd& aba(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v,
                           const Eigen::Ref<const Eigen::VectorXd>& tau, std::span<const Force> f_ext_B) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  GROOVE_CHECK_ARGUMENT_SIZE(v.size(), model.nv());
  GROOVE_CHECK_ARGUMENT_SIZE(tau.size(), model.nv());
  GROOVE_CHECK_ARGUMENT_SIZE(f_ext_B.size(), model.num_bodies());
  aba_passes<true>(model, data, q.data(), v.data(), tau.data(), f_ext_B.data());
  return data.ddq;
}

}  // namespace groove::model
