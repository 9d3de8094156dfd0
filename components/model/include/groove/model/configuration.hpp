#pragma once
// Operations on generalized coordinates (layout in model.hpp).
//
// integrate: q ⊕ v dt. The joints move by v dt; a floating base moves along the constant body
// twist (v_B, ω_B) for dt, exactly:
//   X_WB' = X_WB · exp(dt [v_B; ω_B]^),  exp the SE(3) exponential:
//   R' = R · Exp(dt ω_B),  p' = p + R · V(dt ω_B) · dt v_B,
//   V(φ) = 1 + (1 - cos|φ|)/|φ|² [φ]× + (|φ| - sin|φ|)/|φ|³ [φ]×²,
//   quat' = quat ⊗ (cos(|φ|/2), sin(|φ|/2) φ/|φ|), renormalized.
// difference(q0, q1) is the v with integrate(q0, v, 1) = q1 (the SE(3) logarithm of X0⁻¹ X1 for
// the base, the shortest rotation). configuration_rate gives dq/dt for an ODE solver that
// integrates q directly: dp/dt = R v_B, dquat/dt = ½ quat ⊗ (0, ω_B), joints v.
// None allocates except neutral(); q_out / v_out may alias the inputs.

#include <Eigen/Core>

#include "groove/model/model.hpp"

namespace groove::model {

// Base at the world origin with identity orientation, every joint at 0. nq.
Eigen::VectorXd neutral(const Model& model);

void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt, Eigen::Ref<Eigen::VectorXd> q_out);

void difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out);

// dq/dt (nq) for velocity v at configuration q.
void configuration_rate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> q_dot);

}  // namespace groove::model
