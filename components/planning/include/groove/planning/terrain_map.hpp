#pragma once
// The planner's view of a terrain description (components/terrain's Terrain: planar surfaces, each one side of
// a solid, optionally bounded): where a foot centre rests and the terrain normal there. Foot
// centres, not contact points: a foot sphere of radius r resting on surface S has its centre on
// the plane of S shifted by r along its normal.
// Allocation-free after construction.

#include <Eigen/Core>

#include "groove/terrain/terrain.hpp"

namespace groove::planning {

class TerrainMap {
 public:
  // A contact point this close to a surface's bounds still counts as on it [m].
  static constexpr double kBoundsTolerance_m = 0.01;
  // Surfaces steeper than this (|n_z| below it) carry no foothold found from above.
  static constexpr double kMinNormalZ = 0.1;

  // Copies the terrain. foot_radius_m ≥ 0.
  TerrainMap(terrain::Terrain terrain, double foot_radius_m);

  // The surface a foot centre c_W rests on: among the surfaces whose bounds hold c_W's projection,
  // the one with the smallest signed distance (the union of solids' free-space distance). −1 if
  // none holds it.
  int surface_under(const Eigen::Vector3d& c_W) const;

  // The foot centre resting on the terrain at horizontal position xy_W, and the normal there:
  // the highest of the surfaces whose bounds hold the contact point (the terrain is the union of
  // the solids below its surfaces). False when no surface is there.
  bool foot_centre_at(const Eigen::Vector2d& xy_W, Eigen::Vector3d& c_W, Eigen::Vector3d& n_W) const;

  const terrain::Terrain& terrain() const { return terrain_; }
  double foot_radius() const { return foot_radius_m_; }

 private:
  bool in_bounds(int surface, const Eigen::Vector3d& p_W) const;

  terrain::Terrain terrain_;
  double foot_radius_m_;
};

}  // namespace groove::planning
