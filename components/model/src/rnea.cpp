#include "groove/model/rnea.hpp"

#include "groove/types/check.hpp"
#include "joint_motion.hpp"

namespace groove::model {
namespace {

using detail::joint_motion;
using detail::joint_placement;

// One pass pair for every variant; the flags drop the terms a variant does not have.
template <bool kVelocity, bool kAcceleration, bool kExternal>
void rnea_passes(const Model& model, Data& data, const double* q, const double* v, const double* a,
                 const Force* f_ext_B, Eigen::VectorXd& tau) {
  const auto& bodies = model.bodies();
  const int n = model.num_bodies();
  // Gravity enters as an upward acceleration of the universe.
  data.a_B[0] = {-model.gravity(), Eigen::Vector3d::Zero()};
  data.v_B[0] = Motion::Zero();

  for (int i = 1; i < n; ++i) {
    const Body& body = bodies[i];
    Transform& X = data.X_PB[i];
    joint_placement(body, q, X);
    Motion& v_i = data.v_B[i];
    Motion& a_i = data.a_B[i];
    if (body.joint == BodyJoint::kFreeFlyer) {
      const int k = body.idx_v;
      a_i = X.act_inv(data.a_B[body.parent]);
      if constexpr (kVelocity) v_i = {Eigen::Vector3d(v[k], v[k + 1], v[k + 2]), Eigen::Vector3d(v[k + 3], v[k + 4], v[k + 5])};
      if constexpr (kAcceleration) {
        a_i.linear += Eigen::Vector3d(a[k], a[k + 1], a[k + 2]);
        a_i.angular += Eigen::Vector3d(a[k + 3], a[k + 4], a[k + 5]);
      }
    } else {
      a_i = X.act_inv(data.a_B[body.parent]);
      if constexpr (kVelocity) {
        const Motion v_joint = joint_motion(body, v[body.idx_v]);
        v_i = X.act_inv(data.v_B[body.parent]) + v_joint;
        a_i += v_i.cross(v_joint);
      }
      if constexpr (kAcceleration) a_i += joint_motion(body, a[body.idx_v]);
    }
    const SpatialInertia& I = body.inertia;
    Force& f_i = data.f_B[i];
    f_i = I * a_i;
    if constexpr (kVelocity) f_i += v_i.cross(I * v_i);
    if constexpr (kExternal) f_i -= f_ext_B[i];
  }

  for (int i = n - 1; i >= 1; --i) {
    const Body& body = bodies[i];
    const Force& f_i = data.f_B[i];
    switch (body.joint) {
      case BodyJoint::kFreeFlyer:
        tau.segment<3>(body.idx_v) = f_i.linear;
        tau.segment<3>(body.idx_v + 3) = f_i.angular;
        break;
      case BodyJoint::kRevolute:
        tau[body.idx_v] = body.axis.dot(f_i.angular);
        break;
      case BodyJoint::kPrismatic:
        tau[body.idx_v] = body.axis.dot(f_i.linear);
        break;
      case BodyJoint::kNone:
        break;
    }
    if (body.parent > 0) data.f_B[body.parent] += data.X_PB[i].act(f_i);
  }
}

}  // namespace

const Eigen::VectorXd& rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v,
                            const Eigen::Ref<const Eigen::VectorXd>& a) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  GROOVE_CHECK_ARGUMENT_SIZE(v.size(), model.nv());
  GROOVE_CHECK_ARGUMENT_SIZE(a.size(), model.nv());
  rnea_passes<true, true, false>(model, data, q.data(), v.data(), a.data(), nullptr, data.tau);
  return data.tau;
}

const Eigen::VectorXd& rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v,
                            const Eigen::Ref<const Eigen::VectorXd>& a, std::span<const Force> f_ext_B) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  GROOVE_CHECK_ARGUMENT_SIZE(v.size(), model.nv());
  GROOVE_CHECK_ARGUMENT_SIZE(a.size(), model.nv());
  GROOVE_CHECK_ARGUMENT_SIZE(f_ext_B.size(), model.num_bodies());
  rnea_passes<true, true, true>(model, data, q.data(), v.data(), a.data(), f_ext_B.data(), data.tau);
  return data.tau;
}

const Eigen::VectorXd& generalized_gravity(const Model& model, Data& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  rnea_passes<false, false, false>(model, data, q.data(), nullptr, nullptr, nullptr, data.g);
  return data.g;
}

const Eigen::VectorXd& nonlinear_effects(const Model& model, Data& data,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& v) {
  GROOVE_CHECK_ARGUMENT_SIZE(q.size(), model.nq());
  GROOVE_CHECK_ARGUMENT_SIZE(v.size(), model.nv());
  rnea_passes<true, false, false>(model, data, q.data(), v.data(), nullptr, nullptr, data.nle);
  return data.nle;
}

}  // namespace groove::model
