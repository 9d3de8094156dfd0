#include "groove/model/data.hpp"

namespace groove::model {

Data::Data(const Model& model) {
  const auto n_bodies = static_cast<std::size_t>(model.num_bodies());
  const int nv = model.nv();
  X_PB.assign(n_bodies, Transform::Identity());
  X_WB.assign(n_bodies, Transform::Identity());
  v_B.assign(n_bodies, Motion::Zero());
  a_B.assign(n_bodies, Motion::Zero());
  f_B.assign(n_bodies, Force::Zero());
  Y_B.assign(n_bodies, SpatialInertia::Zero());
  J = Matrix6Xd::Zero(6, nv);
  Y_W.assign(n_bodies, SpatialInertia::Zero());
  F = Matrix6Xd::Zero(6, nv);
  v_W.assign(n_bodies, Motion::Zero());
  c_W.assign(n_bodies, Motion::Zero());
  a_W.assign(n_bodies, Motion::Zero());
  IA_W.assign(n_bodies, Matrix6d::Zero());
  pA_W.assign(n_bodies, Force::Zero());
  U.assign(n_bodies, Vector6d::Zero());
  D_inv.assign(n_bodies, 0.0);
  u.assign(n_bodies, 0.0);
  u_base.setZero();
  // Eigen leaves an LLT's status unset until compute(), and copying a Data (the planner's state is
  // copied) reads it: undefined behaviour (UBSan: invalid ComputationInfo). Start from a valid one.
  D_base.compute(Matrix6d::Identity());
  M = Eigen::MatrixXd::Zero(nv, nv);
  tau = Eigen::VectorXd::Zero(nv);
  g = Eigen::VectorXd::Zero(nv);
  nle = Eigen::VectorXd::Zero(nv);
  ddq = Eigen::VectorXd::Zero(nv);
  subtree_mass.assign(n_bodies, 0.0);
  subtree_first_moment_W.assign(n_bodies, Eigen::Vector3d::Zero());
  J_com = Matrix3Xd::Zero(3, nv);
  A_G = Matrix6Xd::Zero(6, nv);
}

}  // namespace groove::model
