#include "groove/planning/terrain_map.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace groove::planning {

TerrainMap::TerrainMap(terrain::Terrain terrain, double foot_radius_m)
    : terrain_(std::move(terrain)), foot_radius_m_(foot_radius_m) {
  if (!(foot_radius_m >= 0.0) || !std::isfinite(foot_radius_m)) {
    throw std::invalid_argument("TerrainMap: foot radius " + std::to_string(foot_radius_m) + " m must be >= 0");
  }
  if (terrain_.size() == 0) throw std::invalid_argument("TerrainMap: the terrain has no surface");
}

bool TerrainMap::in_bounds(int surface, const Eigen::Vector3d& p_W) const {
  const Eigen::AlignedBox3d& box = terrain_.surface(surface).bounds_W;
  return (p_W.array() >= box.min().array() - kBoundsTolerance_m).all() &&
         (p_W.array() <= box.max().array() + kBoundsTolerance_m).all();
}

int TerrainMap::surface_under(const Eigen::Vector3d& c_W) const {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < terrain_.size(); ++i) {
    const terrain::Surface& s = terrain_.surface(i);
    const double distance = s.signed_distance(c_W);
    if (distance < best_distance && in_bounds(i, c_W - distance * s.n_W)) {
      best = i;
      best_distance = distance;
    }
  }
  return best;
}

bool TerrainMap::foot_centre_at(const Eigen::Vector2d& xy_W, Eigen::Vector3d& c_W, Eigen::Vector3d& n_W) const {
  bool found = false;
  double best_z = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < terrain_.size(); ++i) {
    const terrain::Surface& s = terrain_.surface(i);
    if (s.n_W.z() < kMinNormalZ) continue;
    // Centre plane: n·(c − p_WS) = r; solve for c_z at (x, y).
    const double z = s.p_WS.z() +
                     (foot_radius_m_ - s.n_W.x() * (xy_W.x() - s.p_WS.x()) - s.n_W.y() * (xy_W.y() - s.p_WS.y())) /
                         s.n_W.z();
    const Eigen::Vector3d centre(xy_W.x(), xy_W.y(), z);
    if (z > best_z && in_bounds(i, centre - foot_radius_m_ * s.n_W)) {
      best_z = z;
      c_W = centre;
      n_W = s.n_W;
      found = true;
    }
  }
  return found;
}

}  // namespace groove::planning
