#pragma once
// Copies of a model whose mass distribution differs from the file's: a simulated plant that is not
// the controllers' model (an unknown payload, a mis-estimated mass). Configure time only
// (each returns a new Model); the geometry, joints, frames and collision spheres are unchanged.

#include <Eigen/Core>

#include "groove/model/model.hpp"

namespace groove::model {

// Every body's spatial inertia times `scale` (> 0, finite): each mass and each rotational inertia
// about its body's CoM multiplied in the same ratio, every CoM where it was, so total_mass() is
// scale × the original and the robot's CoM does not move. Throws std::invalid_argument naming the value.
Model scale_masses(Model model, double scale);

// A point mass `mass_kg` (≥ 0, finite) rigidly attached to `body` (1 .. num_bodies() − 1) at
// p_BP_m (body frame, m): the body's mass, first moment and rotational inertia about its origin
// gain m, m p and m [p]×ᵀ[p]× (a point has no rotational inertia about itself). Throws
// std::invalid_argument naming the bad argument.
Model add_point_mass(Model model, int body, double mass_kg, const Eigen::Vector3d& p_BP_m);

}  // namespace groove::model
