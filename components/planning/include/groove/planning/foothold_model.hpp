#pragma once
// Where the feet stand and what they stand on: each foot's foothold (foot centre), the terrain
// normal under it, the swing targets the gait asks for, and the terrain itself, either a known
// terrain description (TerrainMap) or, without one, one plane estimate per side of the robot
// (SidePlaneEstimator: left LF, LH; right RF, RH) from the footholds.
//
// @system FootholdModel (CrawlPlanner owns one; allocation-free after configure())
//   inputs   the stance feet's measured foot centres (RobotKinematics::p_WF) at a stand-up, a
//            touch-down, a landing, and every tick while a stance foot moves on the terrain;
//            the stance feet's measured contact forces (prior of a new plane)
//   output   foothold_W() [m], n_W() (unit), on_surface() (a target put on the terrain),
//            nominal_target_xy() (the gait's foothold for a leg, probe included), side_plane()
//   state    footholds, normals, per side the plane estimate and each foot's latest sample, each
//            foot's step count (the probe alternates with it)
//   params   CrawlConfig: foot_offset_x_m, foot_offset_y_m, lateral_probe_m, plane_window,
//            plane_min_spread_m, plane_sample_spacing_m, prior_force_threshold_N
// Everything in world coordinates; foot positions are foot-sphere centres.
//
// With a terrain description each foothold gets the normal of the surface it rests on and targets
// lie on the terrain's highest surface at their x, y; where the description has no surface the
// old foothold's plane is extended (touch-down decides). Without one a side's feet all get the
// side's plane normal, targets lie on that plane, and each target is moved alternately up and down
// the plane by lateral_probe_m so that the footholds span it (plane_estimate.hpp says why).

#include <array>
#include <optional>

#include <Eigen/Core>

#include "groove/planning/crawl_config.hpp"
#include "groove/planning/plane_estimate.hpp"
#include "groove/planning/robot_kinematics.hpp"
#include "groove/planning/terrain_map.hpp"
#include "groove/types/robot.hpp"
#include "groove/types/state.hpp"

namespace groove::planning {

class FootholdModel {
 public:
  // A kept terrain plane is used for a stand-up while every stance foot of its side is this close
  // to it (along its normal); the lowering of the HAL moves a foot by millimetres.
  static constexpr double kKeptPlaneTolerance_m = 0.02;

  // config must be valid (validate()); terrain: the known terrain, or none (planes estimated).
  // Then reset().
  void configure(const CrawlConfig& config, std::optional<TerrainMap> terrain);
  // Footholds at the origin, normals vertical, planes and step counts forgotten.
  void reset();
  // Like reset(), but the side planes stay: the terrain under the robot has not changed.
  void reset_keeping_planes();

  // Every foothold at the measured foot centres p_WF (a stand-up, or the put-down before one).
  void place_all(const FootPositions& p_WF) { foothold_W_ = p_WF; }
  // Normals for the current footholds of the stance feet. With the terrain: the surface under
  // each. Without: a side whose stance feet are on its kept plane keeps it (and adds the feet that
  // moved as samples); any other side starts a new plane from its stance feet, with their mean
  // contact force f_W as the prior if it carries prior_force_threshold_N.
  void init_normals(const FootFlags& stance, const RobotKinematics& kinematics);
  // Without the terrain, every tick: a stance foot that has moved plane_sample_spacing_m from its
  // latest sample is a new sample of its side's plane and becomes its foothold.
  void sample_sliding_feet(const FootFlags& stance, const FootPositions& p_WF);
  // A swing foot touched down at p_WF: its foothold, its normal (the surface's, or the target's
  // n_target_W where the description has none; without the terrain, its side's plane after adding
  // p_WF), one more step for the probe.
  void touch_down(Leg leg, const Eigen::Vector3d& p_WF, const Eigen::Vector3d& n_target_W);
  // A foot landed on a halt: like touch_down(), but no sample of the plane (a landing goes the
  // shortest way down, not to a planned foothold) and no step; its normal is n_target_W without
  // the terrain.
  void land(Leg leg, const Eigen::Vector3d& p_WF, const Eigen::Vector3d& n_target_W);

  // The foot centre on the terrain (description or side plane) at horizontal position xy [m],
  // and the normal there (n_W).
  Eigen::Vector3d on_surface(Leg leg, const Eigen::Vector2d& xy, Eigen::Vector3d& n_W) const;
  // Horizontal position of leg's next foothold for a gait frame (xy [m], yaw [rad]): HyQ's
  // standing pose (±foot_offset_x_m, ±foot_offset_y_m) in that frame; without the terrain, moved
  // lateral_probe_m up the side's plane on the foot's even steps, down on its odd ones.
  Eigen::Vector2d nominal_target_xy(Leg leg, const Eigen::Vector2d& gait_xy, double gait_yaw) const;

  double mean_height_m() const;           // mean foothold z [m]
  Eigen::Vector2d centroid_xy() const;    // mean foothold x, y [m]
  // The least-squares plane of the four footholds, if they span one: its normal in n_W.
  bool footholds_plane(Eigen::Vector3d& n_W) const;

  const FootPositions& foothold_W() const { return foothold_W_; }
  const FootPositions& n_W() const { return n_W_; }
  bool has_terrain() const { return terrain_.has_value(); }
  const PlaneFit& side_plane(bool left) const { return planes_[left ? 0 : 1].estimate(); }
  int steps(Leg leg) const { return steps_per_leg_[static_cast<std::size_t>(index(leg))]; }

 private:
  // The normal of the surface under p_WF, or fallback where the description has none.
  Eigen::Vector3d terrain_normal(const Eigen::Vector3d& p_WF, const Eigen::Vector3d& fallback_n_W) const;
  void set_side_normals(Leg leg);

  CrawlConfig config_;
  std::optional<TerrainMap> terrain_;
  FootPositions foothold_W_{};                  // foot centres of the stance feet [m]
  FootPositions n_W_{};                         // terrain normal under each foothold
  std::array<SidePlaneEstimator, 2> planes_{};  // left (LF, LH), right (RF, RH)
  FootPositions last_sample_W_{};               // each foot's latest plane sample
  std::array<int, kNumLegs> steps_per_leg_{};
};

}  // namespace groove::planning
