#pragma once
// Forward dynamics by the articulated-body algorithm (world frame): the accelerations a that
// satisfy tau = M(q) a + C(q, v) v + g(q) - sum_i J_i^T f_ext_i, the inverse of rnea.

#include <span>

#include <Eigen/Core>

#include "groove/model/data.hpp"
#include "groove/model/model.hpp"
#include "groove/model/spatial.hpp"

namespace groove::model {

// Returns data.ddq (nv). q: nq, v and tau: nv. Also fills data.X_PB, data.X_WB, data.J and the
// ABA members of data. Does not allocate.
const Eigen::VectorXd& aba(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v,
                           const Eigen::Ref<const Eigen::VectorXd>& tau);
// With external forces: one per body, body axes about the body origin (as rnea).
const Eigen::VectorXd& aba(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v,
                           const Eigen::Ref<const Eigen::VectorXd>& tau, std::span<const Force> f_ext_B);

}  // namespace groove::model
