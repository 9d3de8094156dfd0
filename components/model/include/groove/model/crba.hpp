#pragma once
// The joint-space inertia matrix M(q) by the composite rigid-body algorithm (body frames).
// Kinetic energy is (1/2) v^T M v with v as in model.hpp.

#include <Eigen/Core>

#include "groove/model/data.hpp"
#include "groove/model/model.hpp"

namespace groove::model {

// Returns data.M (nv×nv, symmetric, both triangles filled). q: nq. Only the entries of joints
// on one branch are written: the others are structurally zero and stay as Data set them. Also
// fills data.X_PB (except the free-flyer's) and data.Y_B. Does not allocate.
const Eigen::MatrixXd& crba(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace groove::model
