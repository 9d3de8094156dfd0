#include "groove/planning/crawl_planner.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "groove/planning/min_jerk.hpp"
#include "groove/planning/support_triangle.hpp"

namespace groove::planning {
namespace {

std::size_t at(Leg leg) { return static_cast<std::size_t>(index(leg)); }

double yaw_of(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

// Rotation vector r (world axes) with q1 = Exp(r) q0, the short way round.
Eigen::Vector3d rotation_between(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1) {
  Eigen::Quaterniond dq = q1 * q0.conjugate();
  if (dq.w() < 0.0) dq.coeffs() = -dq.coeffs();
  const Eigen::AngleAxisd angle_axis(dq.normalized());
  return angle_axis.angle() * angle_axis.axis();
}

Eigen::Quaterniond exp_times(const Eigen::Vector3d& r, const Eigen::Quaterniond& q0) {
  const double angle = r.norm();
  if (angle < 1e-12) return q0;
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, r / angle)) * q0;
}

}  // namespace

CrawlPlanner::CrawlPlanner(const model::Model& model, const model::JointMapSpec& joint_map)
    : kinematics_(model, joint_map) {
  configure(CrawlConfig{});
}

void CrawlPlanner::configure(const CrawlConfig& c, const terrain::Terrain* terrain) {
  validate(c);
  config_ = c;
  std::optional<TerrainMap> terrain_map;
  if (terrain != nullptr) terrain_map.emplace(*terrain, kinematics_.foot_radius());
  footholds_.configure(c, std::move(terrain_map));
  gait_.configure(c);
  stance_watch_.configure(c.max_orientation_error_rad, c.max_slip_duration_s);
  reset();
}

void CrawlPlanner::reset() {
  reset_plan();
  footholds_.reset();
}

void CrawlPlanner::abandon_plan() {
  reset_plan();
  // The terrain under the robot has not changed: the side planes stay.
  footholds_.reset_keeping_planes();
}

void CrawlPlanner::reset_plan() {
  modes_.reset();
  stance_watch_.reset();
  distance_.reset();
  gait_.reset();
  segment_ = PoseSegment{};
  measured_height_m_ = 0.0;
  stand_up_t0_ = 0.0;
  halt_t_ = 0.0;
  halt_load_fraction_.fill(1.0);
}

CommandStatus CrawlPlanner::submit(const OperatorCommand& command) { return modes_.submit(command); }

PlannerStatus CrawlPlanner::step(const BaseState& base, const HalState& hal, std::uint64_t tick,
                                 PlannerReference& out) {
  const double t = static_cast<double>(tick) / config_.rate_hz;
  kinematics_.update(base, hal, footholds_.n_W());
  const bool usable = base.status != EstimatorStatus::kNotConverged;
  if (!usable && modes_.controlled()) halt(HaltReason::kStateLost, t);
  if (!footholds_.has_terrain() && modes_.controlled()) {
    // While the feet take the robot's weight their spheres sink into the terrain along its normal
    // (millimetres): positions from then are no samples of the surface, so the planes start over
    // from the loaded feet until the load has settled.
    if (modes_.state() == ModeState::kRising && t - stand_up_t0_ < config_.plane_sample_settle_s) {
      footholds_.place_all(kinematics_.p_WF());
      footholds_.init_normals(gait_.stance(), kinematics_);
    } else {
      footholds_.sample_sliding_feet(gait_.stance(), kinematics_.p_WF());
    }
  }

  switch (modes_.state()) {
    case ModeState::kIdle:
      if (usable && modes_.wants_to_stand_up()) start_stand_up(t, base);
      break;
    case ModeState::kPuttingFootDown:
      advance_putting_foot_down(t, base);
      break;
    case ModeState::kRising:
      if (t >= segment_.end()) modes_.stand();
      break;
    case ModeState::kSitDown:
      if (t >= segment_.end()) modes_.sat_down();
      break;
    case ModeState::kCrawl:
      watch_stance(t, base);
      if (modes_.mode() == PlannerMode::kHalted) break;
      modes_.keep_crawling(distance_.stop_due(config_.stop_after_distance_m));
      advance_gait(t, base);
      break;
    case ModeState::kStopping:
      watch_stance(t, base);
      if (modes_.mode() != PlannerMode::kHalted) advance_gait(t, base);
      break;
    case ModeState::kLanding:
      advance_landing(t, base);
      break;
    case ModeState::kStand:
    case ModeState::kHalted:
    case ModeState::kFootHeld:
      break;
  }
  if (modes_.state() == ModeState::kStand) {
    if (modes_.goal() == Goal::kCrawl) {
      start_crawl(t);
    } else if (modes_.goal() == Goal::kSitDown) {
      start_sit_down(t);
    }
  }
  fill(t, tick, out);
  distance_.update(out.p_WC.head<2>());
  if (modes_.mode() == PlannerMode::kIdle) return PlannerStatus::kWaiting;
  if (modes_.mode() == PlannerMode::kHalted) return PlannerStatus::kHalted;
  return PlannerStatus::kOk;
}

// ---- mode entries ------------------------------------------------------------------------------

void CrawlPlanner::start_stand_up(double t, const BaseState& base) {
  // One foot carrying nothing while the other three carry the robot: the robot was lowered with
  // that foot in the air (the controller was lost mid-swing). It is put down before the robot
  // rises, since standing up on it would load a foot that touches nothing. At the start of a
  // run no foot carries anything yet (no torque was applied), so that start rises at once.
  int unloaded = 0;
  Leg unloaded_leg = Leg::LF;
  for (const Leg leg : kLegs) {
    if (!gait_.carries_load(leg, base, kinematics_)) {
      ++unloaded;
      unloaded_leg = leg;
    }
  }
  if (unloaded == 1 && modes_.state() != ModeState::kPuttingFootDown) {
    start_putting_foot_down(t, unloaded_leg);
    return;
  }
  stand_up_t0_ = t;
  footholds_.place_all(kinematics_.p_WF());
  gait_.stand_on_all_feet();
  footholds_.init_normals(gait_.stance(), kinematics_);
  measured_height_m_ = kinematics_.p_WC().z() - footholds_.mean_height_m();
  segment_.p1 = kinematics_.p_WC();
  segment_.q1 = kinematics_.q_WB();
  const Eigen::Vector2d xy = footholds_.centroid_xy();
  begin_segment(t, config_.stand_up_duration_s,
                Eigen::Vector3d(xy.x(), xy.y(), footholds_.mean_height_m() + stand_height()),
                trunk_target(yaw_of(kinematics_.q_WB())));
  modes_.rise();
}

void CrawlPlanner::start_putting_foot_down(double t, Leg leg) {
  footholds_.place_all(kinematics_.p_WF());
  gait_.lift(leg);
  footholds_.init_normals(gait_.stance(), kinematics_);
  // The foot goes down along its side's normal (from the other foot's contact force while the
  // side has one foothold: on a wall, perpendicular to it, since going straight down it would
  // slide) at the search speed, to the plane of the other foot on its side and up to
  // search_depth_m beyond; contact ends it anywhere.
  const Eigen::Vector3d& p_WF = footholds_.foothold_W()[at(leg)];
  const Eigen::Vector3d& n_W = footholds_.n_W()[at(leg)];
  double height_m = 0.0;
  for (const Leg other : kLegs) {
    if (other != leg && is_left(other) == is_left(leg)) height_m = (p_WF - footholds_.foothold_W()[at(other)]).dot(n_W);
  }
  SwingPlan down;
  down.p_start_W = down.p_target_W = p_WF;
  down.n_start_W = down.n_target_W = n_W;
  down.height_m = 0.0;
  down.duration_s = 1.0 / config_.rate_hz;
  down.search_depth_m = std::max(0.0, height_m) + config_.search_depth_m;
  down.search_duration_s = kMinJerkPeakRate * down.search_depth_m / config_.search_speed_m_s;
  gait_.start_swing(leg, down, t);
  // The robot holds still on the other three feet meanwhile.
  segment_.p1 = kinematics_.p_WC();
  segment_.q1 = kinematics_.q_WB();
  begin_segment(t, gait_.swing().search_end(), segment_.p1, segment_.q1);
  modes_.put_foot_down();
}

void CrawlPlanner::advance_putting_foot_down(double t, const BaseState& base) {
  const Leg leg = gait_.swing_leg();
  if (gait_.contact(leg, base, kinematics_)) {
    gait_.load_from(leg, t);  // its load ramps in during the stand-up
    start_stand_up(t, base);
  } else if (gait_.search_over(t)) {
    gait_.hold(gait_.swing().sample(gait_.swing().search_end()).p_W);
    halt(HaltReason::kTouchDownNotFound, t);
  }
}

void CrawlPlanner::start_sit_down(double t) {
  // Down to sit_com_height_m, or as low as the legs reach their footholds (a stance left by a
  // stop mid-cycle is longer than the nominal one), searched in 1 cm steps with the base moving
  // like the CoM; 2 cm are kept above that, since the CoM rises in the base as the legs fold.
  constexpr double kHeightStep_m = 0.01;
  constexpr double kHeightMargin_m = 0.02;
  const Eigen::Vector3d& p = segment_.p1;
  const double floor_z = footholds_.mean_height_m();
  double z = floor_z + config_.sit_com_height_m;
  for (; z < p.z(); z += kHeightStep_m) {
    const Eigen::Vector3d p_WB = kinematics_.p_WB() + (Eigen::Vector3d(p.x(), p.y(), z) - kinematics_.p_WC());
    bool reachable = true;
    for (const Leg leg : kLegs) {
      reachable = reachable && kinematics_.reachable(leg, footholds_.foothold_W()[at(leg)], p_WB, segment_.q1);
    }
    if (reachable) break;
  }
  if (z > floor_z + config_.sit_com_height_m) z += kHeightMargin_m;
  begin_segment(t, config_.sit_down_duration_s, Eigen::Vector3d(p.x(), p.y(), std::min(z, p.z())), segment_.q1);
  modes_.sit_down();
}

void CrawlPlanner::start_crawl(double t) {
  if (!gait_.started()) gait_.begin(footholds_.centroid_xy(), yaw_of(segment_.q1));
  distance_.start(segment_.p1.head<2>());
  modes_.crawl();
  start_step(t);
}

// ---- gait --------------------------------------------------------------------------------------

void CrawlPlanner::start_step(double t) {
  const Leg leg = gait_.begin_step(modes_.crawl_command());
  // CoM: the point of the other three feet's triangle nearest to the progression point that keeps
  // the margin.
  Triangle2 triangle;
  std::size_t k = 0;
  for (const Leg other : kLegs) {
    if (other != leg) triangle[k++] = footholds_.foothold_W()[at(other)].head<2>();
  }
  Eigen::Vector2d com_xy;
  if (!nearest_point_with_margin(gait_.progression_xy(), triangle, config_.stability_margin_m, com_xy)) {
    halt(HaltReason::kSupportTooSmall, t);
    return;
  }
  const Eigen::Vector3d com_target(com_xy.x(), com_xy.y(), footholds_.mean_height_m() + stand_height());
  const Eigen::Quaterniond trunk = trunk_target(gait_.step_yaw());
  // The base pose expected during the swing (the base moves with the CoM), for the reach check.
  const GaitFrame& next = gait_.next_frame();
  gait_.plan_swing(leg, footholds_.nominal_target_xy(leg, next.xy, next.yaw), footholds_, kinematics_,
                   kinematics_.p_WB() + (com_target - kinematics_.p_WC()), trunk);
  begin_segment(t, config_.shift_duration_s, com_target, trunk);
  gait_.shift();
}

void CrawlPlanner::start_recentre(double t) {
  const Eigen::Vector2d xy = footholds_.centroid_xy();
  begin_segment(t, config_.shift_duration_s,
                Eigen::Vector3d(xy.x(), xy.y(), footholds_.mean_height_m() + stand_height()), segment_.q1);
  gait_.recentre();
}

void CrawlPlanner::advance_gait(double t, const BaseState& base) {
  const Leg leg = gait_.swing_leg();
  switch (gait_.phase()) {
    case GaitPhase::kShift:
      if (t >= segment_.end()) gait_.lift_off(t, kinematics_.p_WF()[at(leg)]);
      break;
    case GaitPhase::kSwing:
      if (gait_.contact_counts(t) && gait_.contact(leg, base, kinematics_)) {
        touch_down(t, kinematics_.p_WF()[at(leg)]);
      } else if (gait_.search_over(t)) {
        halt(HaltReason::kTouchDownNotFound, t);
      }
      break;
    case GaitPhase::kRecentre:
      if (t >= segment_.end()) modes_.stand();
      break;
    case GaitPhase::kNotStarted:
      break;
  }
}

void CrawlPlanner::touch_down(double t, const Eigen::Vector3d& p_WF) {
  footholds_.touch_down(gait_.swing_leg(), p_WF, gait_.swing_target_n_W());
  gait_.touch_down(t);
  if (modes_.state() == ModeState::kStopping) {
    start_recentre(t);
  } else {
    start_step(t);
  }
}

// ---- halts -------------------------------------------------------------------------------------

void CrawlPlanner::halt(HaltReason reason, double t) {
  // The load each foot has now, from which the halted reference ramps it back to full.
  PlannerReference now;
  fill(t, 0, now);
  for (std::size_t i = 0; i < kNumLegs; ++i) halt_load_fraction_[i] = gait_.stance()[i] ? now.load_fraction[i] : 0.0;
  halt_t_ = t;
  // Freeze the reference where it is now, at rest.
  const ProfileSample s = min_jerk(t, segment_.t0, segment_.duration);
  const Eigen::Vector3d p = segment_.p0 + s.s * (segment_.p1 - segment_.p0);
  const Eigen::Quaterniond q = exp_times(s.s * segment_.rotation_W, segment_.q0);
  segment_.p0 = segment_.p1 = p;
  segment_.q0 = segment_.q1 = q;
  segment_.rotation_W.setZero();
  const Leg leg = gait_.swing_leg();
  const bool in_swing = modes_.mode() == PlannerMode::kCrawl || modes_.mode() == PlannerMode::kStopping;
  const ModeState next = modes_.halt(reason, !gait_.stance()[at(leg)]);
  // A foot put down before a stand-up that found nothing already holds the end of its search.
  if (!in_swing || next == ModeState::kHalted) return;
  const Eigen::Vector3d p_now_W = gait_.swing().sample(t - gait_.swing_t0()).p_W;
  if (next == ModeState::kFootHeld) {
    gait_.hold(p_now_W);
    return;
  }
  // Three feet no longer hold the robot: the swing foot goes the shortest way down, to the nearest
  // point of the terrain plane under it (perpendicular to a wall, not sliding down it).
  SwingPlan landing;
  landing.p_start_W = p_now_W;
  landing.n_start_W = gait_.swing_target_n_W();
  const Eigen::Vector3d p_under_W = footholds_.on_surface(leg, p_now_W.head<2>(), landing.n_target_W);
  landing.p_target_W = p_now_W - (p_now_W - p_under_W).dot(landing.n_target_W) * landing.n_target_W;
  landing.height_m = 1e-3;  // no clearance: the shortest way down
  landing.duration_s = config_.landing_duration_s;
  landing.search_depth_m = config_.search_depth_m;
  landing.search_duration_s = gait_.search_duration_s();
  gait_.start_swing(leg, landing, t);
}

void CrawlPlanner::watch_stance(double t, const BaseState& base) {
  const ProfileSample s = min_jerk(t, segment_.t0, segment_.duration);
  const Eigen::Quaterniond q_ref = exp_times(s.s * segment_.rotation_W, segment_.q0);
  const HaltReason reason = stance_watch_.check(t, rotation_between(q_ref, base.q_WB).norm(), base.status);
  if (reason != HaltReason::kNone) halt(reason, t);
}

void CrawlPlanner::advance_landing(double t, const BaseState& base) {
  const Leg leg = gait_.swing_leg();
  if (gait_.contact(leg, base, kinematics_)) {
    footholds_.land(leg, kinematics_.p_WF()[at(leg)], gait_.swing_target_n_W());
    gait_.land(leg, t);
    modes_.landed();
  } else if (gait_.search_over(t)) {
    gait_.hold(gait_.swing().sample(gait_.swing().search_end()).p_W);
    modes_.landing_failed();
  }
}

// ---- motion ------------------------------------------------------------------------------------

Eigen::Quaterniond CrawlPlanner::trunk_target(double yaw) const {
  const Eigen::Quaterniond heading(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  Eigen::Vector3d n_W;
  if (!config_.follow_slope || !footholds_.footholds_plane(n_W)) return heading;
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n_W) * heading;
}

double CrawlPlanner::stand_height() const {
  return config_.com_height_m > 0.0 ? config_.com_height_m : measured_height_m_;
}

void CrawlPlanner::begin_segment(double t, double duration, const Eigen::Vector3d& p1, const Eigen::Quaterniond& q1) {
  segment_.p0 = segment_.p1;
  segment_.q0 = segment_.q1;
  segment_.p1 = p1;
  segment_.q1 = q1;
  segment_.rotation_W = rotation_between(segment_.q0, q1);
  segment_.t0 = t;
  segment_.duration = duration;
}

// ---- output ------------------------------------------------------------------------------------

void CrawlPlanner::fill(double t, std::uint64_t tick, PlannerReference& out) const {
  const PlannerMode mode = modes_.mode();
  out.tick = tick;
  out.mode = mode;
  out.gait_phase = 0.0;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    out.mu[i] = config_.mu;
    out.load_fraction[i] = 1.0;
    out.n_W[i] = footholds_.n_W()[i];
    out.v_WF[i].setZero();
    out.a_WF[i].setZero();
  }
  if (mode == PlannerMode::kIdle) {
    // Nothing planned: the measured robot, all feet down (the controller does not use it).
    out.p_WC = kinematics_.p_WC();
    out.v_WC.setZero();
    out.a_WC.setZero();
    out.q_WB = kinematics_.q_WB();
    out.w_WB.setZero();
    out.wd_WB.setZero();
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      out.stance[i] = true;
      out.p_WF[i] = kinematics_.p_WF()[i];
    }
    return;
  }
  const ProfileSample s = min_jerk(t, segment_.t0, segment_.duration);
  const Eigen::Vector3d dp = segment_.p1 - segment_.p0;
  out.p_WC = segment_.p0 + s.s * dp;
  out.v_WC = s.ds * dp;
  out.a_WC = s.dds * dp;
  out.q_WB = exp_times(s.s * segment_.rotation_W, segment_.q0);
  out.w_WB = s.ds * segment_.rotation_W;
  out.wd_WB = s.dds * segment_.rotation_W;
  const FootFlags& stance = gait_.stance();
  const auto& touch_down_t = gait_.touch_down_t();
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    out.stance[i] = stance[i];
    out.p_WF[i] = footholds_.foothold_W()[i];
  }
  const std::size_t swing = at(gait_.swing_leg());
  const auto ramp = [](double elapsed, double duration) {
    return duration > 0.0 ? std::max(kMinLoadFraction, min_jerk(elapsed, 0.0, duration).s) : 1.0;
  };
  if (mode == PlannerMode::kHalted) {
    // Back to full load from where each foot was at the halt (or from its landing), never down.
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      if (stance[i]) {
        out.load_fraction[i] = std::max(halt_load_fraction_[i],
                                        ramp(t - std::max(touch_down_t[i], halt_t_), config_.load_duration_s));
      }
    }
  } else {
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      if (stance[i]) out.load_fraction[i] = ramp(t - touch_down_t[i], config_.load_duration_s);
    }
  }
  const bool gait = mode == PlannerMode::kCrawl || mode == PlannerMode::kStopping ||
                    (mode == PlannerMode::kHalted && gait_.started());
  if (gait) {
    out.gait_phase = gait_.gait_phase(t, segment_.t0);
    if (mode != PlannerMode::kHalted && gait_.phase() == GaitPhase::kShift && stance[swing]) {
      out.load_fraction[swing] =
          std::min(out.load_fraction[swing], ramp(segment_.end() - t, config_.unload_duration_s));
    }
  }
  if (!stance[swing]) {
    out.n_W[swing] = gait_.swing_target_n_W();
    if (modes_.state() == ModeState::kFootHeld) {
      out.p_WF[swing] = gait_.held_p_W();
    } else {
      const SwingSample sample = gait_.swing().sample(t - gait_.swing_t0());
      out.p_WF[swing] = sample.p_W;
      out.v_WF[swing] = sample.v_W;
      out.a_WF[swing] = sample.a_W;
    }
  }
}

}  // namespace groove::planning
