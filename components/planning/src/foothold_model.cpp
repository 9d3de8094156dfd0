#include "groove/planning/foothold_model.hpp"

#include <cmath>
#include <utility>

namespace groove::planning {
namespace {

std::size_t at(Leg leg) { return static_cast<std::size_t>(index(leg)); }
std::size_t side_of(Leg leg) { return is_left(leg) ? 0 : 1; }

Eigen::Vector2d rotated(double yaw, const Eigen::Vector2d& v) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// The point of the plane (p, n) above or below xy; keeps p's height on a (near) vertical plane.
Eigen::Vector3d vertical_projection(const Eigen::Vector2d& xy, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  if (n.z() < TerrainMap::kMinNormalZ) return {xy.x(), xy.y(), p.z()};
  const double z = p.z() - (n.x() * (xy.x() - p.x()) + n.y() * (xy.y() - p.y())) / n.z();
  return {xy.x(), xy.y(), z};
}

}  // namespace

void FootholdModel::configure(const CrawlConfig& config, std::optional<TerrainMap> terrain) {
  config_ = config;
  terrain_ = std::move(terrain);
  reset();
}

void FootholdModel::reset() {
  reset_keeping_planes();
  for (auto& plane : planes_) plane.reset(config_.plane_window, config_.plane_min_spread_m);
}

void FootholdModel::reset_keeping_planes() {
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    foothold_W_[i].setZero();
    last_sample_W_[i].setZero();
    n_W_[i] = Eigen::Vector3d::UnitZ();
    steps_per_leg_[i] = 0;
  }
}

void FootholdModel::init_normals(const FootFlags& stance, const RobotKinematics& kinematics) {
  for (const Leg leg : kLegs) n_W_[at(leg)] = Eigen::Vector3d::UnitZ();
  if (terrain_) {
    for (const Leg leg : kLegs) {
      const int surface = terrain_->surface_under(foothold_W_[at(leg)]);
      if (surface >= 0) n_W_[at(leg)] = terrain_->terrain().surface(surface).n_W;
    }
    return;
  }
  for (std::size_t side = 0; side < 2; ++side) {
    SidePlaneEstimator& plane = planes_[side];
    // The side's plane is kept (abandon_plan(), or a stand-up after a sit-down) if the side's
    // stance feet are on it: the base state may come from an estimator restarted since, whose
    // world frame is another one.
    bool feet_on_plane = plane.estimate().kind == PlaneFitKind::kPlane;
    for (const Leg leg : kLegs) {
      if (feet_on_plane && side_of(leg) == side && stance[at(leg)]) {
        const PlaneFit& fit = plane.estimate();
        feet_on_plane = std::abs((foothold_W_[at(leg)] - fit.p_W).dot(fit.n_W)) <= kKeptPlaneTolerance_m;
      }
    }
    if (feet_on_plane) {
      // A foot that is not where it last sampled the plane is a new sample of it.
      for (const Leg leg : kLegs) {
        const auto i = at(leg);
        if (side_of(leg) != side || !stance[i]) continue;
        if ((foothold_W_[i] - last_sample_W_[i]).norm() < config_.plane_sample_spacing_m) continue;
        plane.add(foothold_W_[i]);
        last_sample_W_[i] = foothold_W_[i];
      }
      for (const Leg leg : kLegs) {
        if (side_of(leg) == side) n_W_[at(leg)] = plane.estimate().n_W;
      }
      continue;
    }
    plane.reset(config_.plane_window, config_.plane_min_spread_m);
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    for (const Leg leg : kLegs) {
      if (side_of(leg) == side && stance[at(leg)] && kinematics.force_valid()[at(leg)]) {
        force += 0.5 * kinematics.f_W()[at(leg)];
      }
    }
    if (force.norm() >= config_.prior_force_threshold_N) plane.set_prior(force.normalized());
    for (const Leg leg : kLegs) {
      if (side_of(leg) != side || !stance[at(leg)]) continue;
      plane.add(foothold_W_[at(leg)]);
      last_sample_W_[at(leg)] = foothold_W_[at(leg)];
    }
    for (const Leg leg : kLegs) {
      if (side_of(leg) == side) n_W_[at(leg)] = plane.estimate().n_W;
    }
  }
}

void FootholdModel::sample_sliding_feet(const FootFlags& stance, const FootPositions& p_WF) {
  // A stance foot stays on the terrain however it moves (slides, or rolls as the leg turns over
  // it), so where it has moved to is a point of its surface: on a wall whose slope the vertical
  // prior gets wrong, the first centimetre a foot slides down it fixes the wall's plane.
  for (const Leg leg : kLegs) {
    const auto i = at(leg);
    if (!stance[i]) continue;
    const Eigen::Vector3d& p = p_WF[i];
    if ((p - last_sample_W_[i]).norm() < config_.plane_sample_spacing_m) continue;
    last_sample_W_[i] = p;
    foothold_W_[i] = p;
    planes_[side_of(leg)].add(p);
    set_side_normals(leg);
  }
}

void FootholdModel::touch_down(Leg leg, const Eigen::Vector3d& p_WF, const Eigen::Vector3d& n_target_W) {
  foothold_W_[at(leg)] = p_WF;
  ++steps_per_leg_[at(leg)];
  if (terrain_) {
    n_W_[at(leg)] = terrain_normal(p_WF, n_target_W);
  } else {
    planes_[side_of(leg)].add(p_WF);
    last_sample_W_[at(leg)] = p_WF;
    set_side_normals(leg);
  }
}

void FootholdModel::land(Leg leg, const Eigen::Vector3d& p_WF, const Eigen::Vector3d& n_target_W) {
  foothold_W_[at(leg)] = p_WF;
  if (terrain_) {
    n_W_[at(leg)] = terrain_normal(p_WF, n_target_W);
  } else {
    n_W_[at(leg)] = n_target_W;
    last_sample_W_[at(leg)] = p_WF;
  }
}

Eigen::Vector3d FootholdModel::terrain_normal(const Eigen::Vector3d& p_WF, const Eigen::Vector3d& fallback_n_W) const {
  const int surface = terrain_->surface_under(p_WF);
  return surface >= 0 ? terrain_->terrain().surface(surface).n_W : fallback_n_W;
}

Eigen::Vector3d FootholdModel::on_surface(Leg leg, const Eigen::Vector2d& xy, Eigen::Vector3d& n_W) const {
  if (terrain_) {
    Eigen::Vector3d c;
    if (terrain_->foot_centre_at(xy, c, n_W)) return c;
    // Nothing known there: the foothold's own plane, extended; touch-down decides.
    n_W = n_W_[at(leg)];
    return vertical_projection(xy, foothold_W_[at(leg)], n_W);
  }
  const PlaneFit& plane = planes_[side_of(leg)].estimate();
  n_W = plane.n_W;
  return vertical_projection(xy, plane.p_W, plane.n_W);
}

Eigen::Vector2d FootholdModel::nominal_target_xy(Leg leg, const Eigen::Vector2d& gait_xy, double gait_yaw) const {
  const double outward = is_left(leg) ? 1.0 : -1.0;
  Eigen::Vector2d offset((is_front(leg) ? 1.0 : -1.0) * config_.foot_offset_x_m, outward * config_.foot_offset_y_m);
  if (!terrain_) {
    // Up the side's plane on a foot's even steps, down on its odd ones (plane_estimate.hpp).
    offset.y() += (steps_per_leg_[at(leg)] % 2 == 0 ? 1.0 : -1.0) * outward * config_.lateral_probe_m;
  }
  return gait_xy + rotated(gait_yaw, offset);
}

double FootholdModel::mean_height_m() const {
  double z = 0.0;
  for (const auto& p : foothold_W_) z += p.z();
  return z / static_cast<double>(kNumLegs);
}

Eigen::Vector2d FootholdModel::centroid_xy() const {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& x : foothold_W_) c += x.head<2>();
  return c / static_cast<double>(kNumLegs);
}

bool FootholdModel::footholds_plane(Eigen::Vector3d& n_W) const {
  const PlaneFit fit = fit_plane(foothold_W_, Eigen::Vector3d::UnitZ(), config_.plane_min_spread_m);
  if (fit.kind != PlaneFitKind::kPlane) return false;
  n_W = fit.n_W;
  return true;
}

void FootholdModel::set_side_normals(Leg leg) {
  for (const Leg other : kLegs) {
    if (is_left(other) == is_left(leg)) n_W_[at(other)] = planes_[side_of(leg)].estimate().n_W;
  }
}

}  // namespace groove::planning
