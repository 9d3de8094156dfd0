#include "groove/model/mass_edit.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "model_builder.hpp"

namespace groove::model {

Model scale_masses(Model model, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    std::ostringstream msg;
    msg << "scale_masses: scale = " << scale << ": must be finite and > 0";
    throw std::invalid_argument(msg.str());
  }
  for (int b = 0; b < model.num_bodies(); ++b) {
    const SpatialInertia& I = model.bodies()[static_cast<std::size_t>(b)].inertia;
    // About the CoM, so that the CoM stays where it is and I_C scales with the mass.
    const SpatialInertia scaled = SpatialInertia::FromCom(scale * I.mass(), I.com(), scale * I.inertia_about_com());
    detail::ModelBuilder::set_body_inertia(model, b, scaled);
  }
  return model;
}

Model add_point_mass(Model model, int body, double mass_kg, const Eigen::Vector3d& p_BP_m) {
  if (body < 1 || body >= model.num_bodies()) {
    throw std::invalid_argument("add_point_mass: body " + std::to_string(body) + " is not a moving body of model '" +
                                model.name() + "' (1 .. " + std::to_string(model.num_bodies() - 1) + ")");
  }
  if (!(mass_kg >= 0.0) || !std::isfinite(mass_kg)) {
    std::ostringstream msg;
    msg << "add_point_mass: mass_kg = " << mass_kg << ": must be finite and >= 0";
    throw std::invalid_argument(msg.str());
  }
  if (!p_BP_m.allFinite()) throw std::invalid_argument("add_point_mass: p_BP_m is not finite");
  const SpatialInertia& I = model.bodies()[static_cast<std::size_t>(body)].inertia;
  detail::ModelBuilder::set_body_inertia(model, body,
                                         I + SpatialInertia::FromCom(mass_kg, p_BP_m, Eigen::Matrix3d::Zero()));
  return model;
}

}  // namespace groove::model
