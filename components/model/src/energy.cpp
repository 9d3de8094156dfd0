#include "groove/model/energy.hpp"

#include "groove/model/kinematics.hpp"

namespace groove::model {

double kinetic_energy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v) {
  forward_kinematics(model, data, q, v);
  double energy = 0.0;
  for (int i = 1; i < model.num_bodies(); ++i) {
    const Motion& v_i = data.v_B[i];
    energy += dot(v_i, model.bodies()[i].inertia * v_i);
  }
  return 0.5 * energy;
}

double potential_energy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  forward_kinematics(model, data, q);
  const auto& bodies = model.bodies();
  Eigen::Vector3d first_moment_W = bodies[0].inertia.first_moment();
  for (int i = 1; i < model.num_bodies(); ++i) {
    const SpatialInertia& I = bodies[i].inertia;
    first_moment_W += data.X_WB[i].R * I.first_moment() + I.mass() * data.X_WB[i].p;
  }
  return -model.gravity().dot(first_moment_W);
}

}  // namespace groove::model
