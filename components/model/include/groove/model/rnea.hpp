#pragma once
// Inverse dynamics by the recursive Newton-Euler algorithm (body frames), and the terms it gives
// on its own: generalized gravity and nonlinear effects.
//
//   tau = M(q) a + C(q, v) v + g(q) - sum_i J_i(q)^T f_ext_i
//
// q: nq, v and a: nv (conventions in model.hpp). External forces are one spatial force per body
// (index 0, the universe, is ignored), in body axes about the body origin: the force the
// environment applies to the body (point_force_in_body builds one from a world force at a point).
// These functions also fill data.X_PB, data.a_B and data.f_B (and data.v_B when they take v).
// None allocates.

#include <span>

#include <Eigen/Core>

#include "groove/model/data.hpp"
#include "groove/model/model.hpp"
#include "groove/model/spatial.hpp"

namespace groove::model {

// Returns data.tau.
const Eigen::VectorXd& rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v,
                            const Eigen::Ref<const Eigen::VectorXd>& a);
// Returns data.tau. f_ext_B: num_bodies forces.
const Eigen::VectorXd& rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v,
                            const Eigen::Ref<const Eigen::VectorXd>& a, std::span<const Force> f_ext_B);

// g(q): the generalized force that holds configuration q still. Returns data.g.
const Eigen::VectorXd& generalized_gravity(const Model& model, Data& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q);

// C(q, v) v + g(q). Returns data.nle.
const Eigen::VectorXd& nonlinear_effects(const Model& model, Data& data,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& v);

}  // namespace groove::model
