#pragma once
// Centre of mass, its Jacobian, the composite inertia about the CoM and the centroidal momentum
// matrix (the I_G of the paper's eq. (2) and its generalization to a moving robot).
// All results are in world axes; the CoM includes links welded to a fixed base.

#include <Eigen/Core>

#include "groove/model/data.hpp"
#include "groove/model/model.hpp"

namespace groove::model {

// Whole-robot CoM p_WCom [m]. Returns data.p_WCom; fills data.X_WB, data.subtree_mass and
// data.subtree_first_moment_W.
const Eigen::Vector3d& center_of_mass(const Model& model, Data& data,
                                      const Eigen::Ref<const Eigen::VectorXd>& q);

// The CoM and its 3×nv Jacobian (d p_WCom / dt = J_com v). Returns data.J_com.
const Matrix3Xd& com_jacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

struct CompositeInertia {
  double mass = 0.0;                                      // [kg]
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();       // [m]
  Eigen::Matrix3d I_Com_W = Eigen::Matrix3d::Zero();      // about the CoM, world axes [kg m²]
};

// The whole robot locked in configuration q as one rigid body. Fills data.X_WB and data.Y_W.
CompositeInertia composite_inertia(const Model& model, Data& data,
                                   const Eigen::Ref<const Eigen::VectorXd>& q);

// Centroidal momentum matrix A_G (6×nv): [linear momentum; angular momentum about the CoM] in
// world axes is A_G v. Returns data.A_G; also fills data.X_WB, data.J, data.Y_W (subtree
// inertias), data.F and data.p_WCom.
const Matrix6Xd& centroidal_momentum_matrix(const Model& model, Data& data,
                                            const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace groove::model
