#include "groove/sim/sphere_on_terrain.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace groove::sim {

SphereOnTerrain::SphereOnTerrain(TerrainContactModel contact, double mass_kg,
                                 const Eigen::Vector3d& g_W)
    : contact_(std::move(contact)), mass_kg_(mass_kg), g_W_(g_W) {
  if (contact_.num_spheres() != 1) {
    throw std::invalid_argument("SphereOnTerrain: the contact model has " +
                                std::to_string(contact_.num_spheres()) + " spheres, needs 1");
  }
  if (!(mass_kg > 0.0) || !std::isfinite(mass_kg)) {
    throw std::invalid_argument("SphereOnTerrain: mass_kg = " + std::to_string(mass_kg) +
                                " must be > 0");
  }
  if (!g_W.allFinite()) throw std::invalid_argument("SphereOnTerrain: gravity is not finite");
  results_ = contact_.make_results();
}

bool SphereOnTerrain::derivatives(double /*t*/, std::span<const double> x,
                                  std::span<const double> u, std::span<double> xdot) {
  const std::array<SphereMotion, 1> motion{SphereMotion{
      .p_WC = Eigen::Vector3d(x[kPosition], x[kPosition + 1], x[kPosition + 2]),
      .v_WC = Eigen::Vector3d(x[kVelocity], x[kVelocity + 1], x[kVelocity + 2]),
      .w_W = Eigen::Vector3d::Zero()}};
  if (!motion[0].p_WC.allFinite() || !motion[0].v_WC.allFinite()) return false;
  contact_.evaluate(motion, x.subspan(kAnchors), xdot.subspan(kAnchors), results_);
  const Eigen::Vector3d f_W = results_.spheres[0].f_W + Eigen::Vector3d(u[0], u[1], u[2]);
  const Eigen::Vector3d a_W = g_W_ + f_W / mass_kg_;
  for (int i = 0; i < 3; ++i) {
    xdot[static_cast<std::size_t>(kPosition + i)] = motion[0].v_WC[i];
    xdot[static_cast<std::size_t>(kVelocity + i)] = a_W[i];
  }
  return true;
}

std::vector<double> SphereOnTerrain::make_state(const Eigen::Vector3d& p_WC,
                                                const Eigen::Vector3d& v_WC) const {
  std::vector<double> x(static_cast<std::size_t>(state_size()), 0.0);
  for (int i = 0; i < 3; ++i) {
    x[static_cast<std::size_t>(kPosition + i)] = p_WC[i];
    x[static_cast<std::size_t>(kVelocity + i)] = v_WC[i];
  }
  return x;
}

}  // namespace groove::sim
