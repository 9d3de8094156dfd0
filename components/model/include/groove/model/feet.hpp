#pragma once
// The feet of a legged robot through its joint map, in the project's leg order (LF, RF, LH, RH).
// A foot is its foot frame's origin, the centre of its contact sphere. All read data.X_WB, so call
// forward_kinematics (or any algorithm that fills X_WB) first; none allocates.

#include <Eigen/Core>

#include "groove/model/data.hpp"
#include "groove/model/joint_map.hpp"
#include "groove/model/model.hpp"
#include "groove/model/spatial.hpp"
#include "groove/types/robot.hpp"

namespace groove::model {

// Foot positions in the world [m].
FootPositions foot_positions(const Model& model, const Data& data, const JointMap& map);

// 3×nv world-axes linear Jacobian of one foot. J_W must be 3×nv (a block of a taller matrix is fine).
void foot_jacobian(const Model& model, const Data& data, const JointMap& map, Leg leg,
                   Eigen::Ref<Matrix3Xd> J_W);

// tau += sum over legs of J_foot^T f_W[leg]: the generalized force of the forces f_W [N, world
// axes] applied to the robot at its feet (the ground reaction forces). tau: nv.
void add_foot_forces(const Model& model, const Data& data, const JointMap& map, const FootForces& f_W,
                     Eigen::Ref<Eigen::VectorXd> tau);

}  // namespace groove::model
