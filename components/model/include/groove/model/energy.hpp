#pragma once
// Mechanical energy [J]. Potential energy is -m g·p_Com (zero when the CoM is at the world
// origin), links welded to a fixed base included.

#include <Eigen/Core>

#include "groove/model/data.hpp"
#include "groove/model/model.hpp"

namespace groove::model {

// (1/2) v^T M(q) v. Fills what forward_kinematics(q, v) fills.
double kinetic_energy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v);

// Fills data.X_WB.
double potential_energy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace groove::model
