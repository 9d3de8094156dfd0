#pragma once
// The workspace of the model algorithms, sized once from a Model so that no algorithm allocates.
// Each algorithm documents which members it fills; read results from them or from the reference
// the algorithm returns. One Data per thread.

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "groove/model/model.hpp"
#include "groove/model/spatial.hpp"

namespace groove::model {

struct Data {
  explicit Data(const Model& model);

  // Kinematics (forward_kinematics and every algorithm below), one entry per body:
  std::vector<Transform> X_PB;  // body pose in its parent body frame
  std::vector<Transform> X_WB;  // body pose in the world
  std::vector<Motion> v_B;      // body twist in body axes (velocity-level algorithms)

  // Recursive Newton-Euler (rnea, generalized_gravity, nonlinear_effects):
  std::vector<Motion> a_B;  // body spatial acceleration minus gravity, body axes
  std::vector<Force> f_B;   // force transmitted by the body's joint, body axes

  // Composite rigid-body algorithm (crba):
  std::vector<SpatialInertia> Y_B;  // subtree (composite) inertia in body axes

  // World-frame quantities (compute_joint_jacobians, aba, centroidal algorithms):
  Matrix6Xd J;                        // 6×nv joint Jacobian columns, world axes, about the world origin
  std::vector<SpatialInertia> Y_W;    // subtree (composite) inertia, world axes, about the world origin
  Matrix6Xd F;                        // 6×nv: subtree momentum per unit joint velocity, Y_W J

  // Articulated-body algorithm (world axes about the world origin):
  std::vector<Motion> v_W;       // body twist
  std::vector<Motion> c_W;       // velocity-product acceleration of the body's joint
  std::vector<Motion> a_W;       // body spatial acceleration minus gravity
  std::vector<Matrix6d> IA_W;    // articulated inertia
  std::vector<Force> pA_W;       // articulated bias force
  std::vector<Vector6d> U;       // IA S per 1-DoF body (S: the body's column of J)
  std::vector<double> D_inv;     // 1 / (Sᵀ IA S) per 1-DoF body
  std::vector<double> u;         // τ - Sᵀ pA per 1-DoF body
  Eigen::LLT<Matrix6d> D_base;   // Cholesky of the free-flyer's articulated inertia
  Vector6d u_base;               // the free-flyer's tau (as a world force) minus its bias force

  Eigen::MatrixXd M;    // nv×nv joint-space inertia matrix (crba), both triangles
  Eigen::VectorXd tau;  // nv generalized forces (rnea)
  Eigen::VectorXd g;    // nv generalized gravity (generalized_gravity)
  Eigen::VectorXd nle;  // nv Coriolis, centrifugal and gravity terms (nonlinear_effects)
  Eigen::VectorXd ddq;  // nv generalized accelerations (aba)

  // Centre of mass and centroidal quantities (com.hpp):
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();  // whole-robot CoM in the world [m]
  std::vector<double> subtree_mass;                   // [kg] per body subtree
  std::vector<Eigen::Vector3d> subtree_first_moment_W;  // Σ m c_W per body subtree [kg m]
  Matrix3Xd J_com;                                   // 3×nv CoM Jacobian, world axes
  Matrix6Xd A_G;  // 6×nv centroidal momentum matrix: [linear; angular about the CoM], world axes
};

}  // namespace groove::model
