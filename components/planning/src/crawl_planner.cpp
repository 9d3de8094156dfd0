#include "groove/planning/crawl_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "groove/planning/min_jerk.hpp"
#include "groove/planning/support_triangle.hpp"

namespace groove::planning {
namespace {

void require(bool ok, const char* field, double value, const char* what) {
  if (ok) return;
  std::ostringstream message;
  message << "CrawlConfig: " << field << " = " << value << " " << what;
  throw std::invalid_argument(message.str());
}

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }
bool finite_non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

std::size_t at(Leg leg) { return static_cast<std::size_t>(index(leg)); }
std::size_t side_of(Leg leg) { return is_left(leg) ? 0 : 1; }

double yaw_of(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

Eigen::Vector2d rotated(double yaw, const Eigen::Vector2d& v) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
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

Eigen::Vector2d centroid_xy(const FootPositions& p) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& x : p) c += x.head<2>();
  return c / static_cast<double>(kNumLegs);
}

// The point of the plane (p, n) above or below xy; keeps p's height on a (near) vertical plane.
Eigen::Vector3d vertical_projection(const Eigen::Vector2d& xy, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  if (n.z() < TerrainMap::kMinNormalZ) return {xy.x(), xy.y(), p.z()};
  const double z = p.z() - (n.x() * (xy.x() - p.x()) + n.y() * (xy.y() - p.y())) / n.z();
  return {xy.x(), xy.y(), z};
}

// A kept terrain plane is used for a stand-up while every stance foot of its side is this close
// to it (along its normal); the lowering of the HAL moves a foot by millimetres.
constexpr double kKeptPlaneTolerance_m = 0.02;

}  // namespace

const char* to_string(CommandStatus status) {
  switch (status) {
    case CommandStatus::kAccepted: return "accepted";
    case CommandStatus::kIgnored: return "ignored";
    case CommandStatus::kRejected: return "rejected";
  }
  return "unknown";
}

const char* to_string(HaltReason reason) {
  switch (reason) {
    case HaltReason::kNone: return "none";
    case HaltReason::kStateLost: return "base state lost";
    case HaltReason::kTouchDownNotFound: return "no touch-down within the search depth";
    case HaltReason::kSupportTooSmall: return "support triangle too small for the stability margin";
    case HaltReason::kTrunkNotHeld:
      return "the stance does not hold the trunk (base orientation error above the limit): walls too steep or "
             "friction too low for a three-foot stance";
    case HaltReason::kStanceFootSliding: return "a stance foot keeps sliding (estimator): friction too low";
  }
  return "unknown";
}

CrawlPlanner::CrawlPlanner(const model::Model& model, const model::JointMapSpec& joint_map)
    : kinematics_(model, joint_map) {
  configure(CrawlConfig{});
}

void CrawlPlanner::configure(const CrawlConfig& c, const sim::Terrain* terrain) {
  require(finite_positive(c.rate_hz), "rate_hz", c.rate_hz, "must be > 0");
  require(finite_positive(c.max_step_length_m), "max_step_length_m", c.max_step_length_m, "must be > 0");
  require(finite_non_negative(c.max_yaw_rate_rad_s), "max_yaw_rate_rad_s", c.max_yaw_rate_rad_s, "must be >= 0");
  require(finite_positive(c.step_height_m), "step_height_m", c.step_height_m, "must be > 0");
  require(finite_positive(c.swing_duration_s), "swing_duration_s", c.swing_duration_s, "must be > 0");
  require(finite_positive(c.shift_duration_s), "shift_duration_s", c.shift_duration_s, "must be > 0");
  require(finite_non_negative(c.stability_margin_m), "stability_margin_m", c.stability_margin_m, "must be >= 0");
  require(finite_positive(c.foot_offset_x_m), "foot_offset_x_m", c.foot_offset_x_m, "must be > 0");
  require(finite_positive(c.foot_offset_y_m), "foot_offset_y_m", c.foot_offset_y_m, "must be > 0");
  require(finite_non_negative(c.com_height_m), "com_height_m", c.com_height_m, "must be >= 0 (0: keep the height)");
  require(finite_positive(c.sit_com_height_m), "sit_com_height_m", c.sit_com_height_m, "must be > 0");
  require(c.com_height_m == 0.0 || c.sit_com_height_m < c.com_height_m, "sit_com_height_m", c.sit_com_height_m,
          "must be below com_height_m");
  require(finite_positive(c.stand_up_duration_s), "stand_up_duration_s", c.stand_up_duration_s, "must be > 0");
  require(finite_positive(c.sit_down_duration_s), "sit_down_duration_s", c.sit_down_duration_s, "must be > 0");
  require(c.contact_source == ContactSource::kProbability || c.contact_source == ContactSource::kJointTorque,
          "contact_source", static_cast<double>(c.contact_source), "is not a ContactSource");
  require(c.contact_probability_threshold > 0.0 && c.contact_probability_threshold <= 1.0,
          "contact_probability_threshold", c.contact_probability_threshold, "must be in (0, 1]");
  require(finite_positive(c.contact_force_threshold_N), "contact_force_threshold_N", c.contact_force_threshold_N,
          "must be > 0");
  require(c.early_contact_fraction >= 0.0 && c.early_contact_fraction < 1.0, "early_contact_fraction",
          c.early_contact_fraction, "must be in [0, 1)");
  require(finite_non_negative(c.search_depth_m), "search_depth_m", c.search_depth_m, "must be >= 0");
  require(finite_positive(c.search_speed_m_s), "search_speed_m_s", c.search_speed_m_s, "must be > 0");
  require(finite_non_negative(c.unload_duration_s) && c.unload_duration_s <= c.shift_duration_s, "unload_duration_s",
          c.unload_duration_s, "must be >= 0 and at most shift_duration_s");
  require(finite_non_negative(c.load_duration_s), "load_duration_s", c.load_duration_s, "must be >= 0");
  require(finite_positive(c.max_orientation_error_rad), "max_orientation_error_rad", c.max_orientation_error_rad,
          "must be > 0");
  require(finite_positive(c.max_slip_duration_s), "max_slip_duration_s", c.max_slip_duration_s, "must be > 0");
  require(finite_positive(c.landing_duration_s), "landing_duration_s", c.landing_duration_s, "must be > 0");
  require(c.mu > 0.0 && c.mu <= 2.0, "mu", c.mu, "must be in (0, 2]");
  require(c.plane_window >= 3 && c.plane_window <= SidePlaneEstimator::kMaxWindow, "plane_window", c.plane_window,
          "must be in [3, 16]");
  require(finite_positive(c.plane_min_spread_m), "plane_min_spread_m", c.plane_min_spread_m, "must be > 0");
  require(finite_non_negative(c.lateral_probe_m), "lateral_probe_m", c.lateral_probe_m, "must be >= 0");
  require(finite_non_negative(c.plane_sample_settle_s) && c.plane_sample_settle_s < c.stand_up_duration_s,
          "plane_sample_settle_s", c.plane_sample_settle_s, "must be >= 0 and shorter than stand_up_duration_s");
  require(finite_positive(c.plane_sample_spacing_m), "plane_sample_spacing_m", c.plane_sample_spacing_m,
          "must be > 0");
  require(finite_positive(c.prior_force_threshold_N), "prior_force_threshold_N", c.prior_force_threshold_N,
          "must be > 0");
  require(finite_non_negative(c.stop_after_distance_m), "stop_after_distance_m", c.stop_after_distance_m,
          "must be >= 0");
  config_ = c;
  terrain_.reset();
  if (terrain != nullptr) terrain_.emplace(*terrain, kinematics_.foot_radius());
  reset();
}

void CrawlPlanner::reset() {
  mode_ = PlannerMode::kIdle;
  halt_reason_ = HaltReason::kNone;
  goal_ = Goal::kNone;
  crawl_command_ = OperatorCommand{};
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    foothold_W_[i].setZero();
    last_sample_W_[i].setZero();
    n_W_[i] = Eigen::Vector3d::UnitZ();
    stance_[i] = true;
    steps_per_leg_[i] = 0;
    touch_down_t_[i] = -std::numeric_limits<double>::infinity();
  }
  for (auto& plane : planes_) plane.reset(config_.plane_window, config_.plane_min_spread_m);

  segment_ = PoseSegment{};
  measured_height_m_ = 0.0;
  gait_ = GaitFrame{};
  gait_next_ = GaitFrame{};
  gait_initialised_ = false;
  cycle_leg_ = 0;
  backward_cycle_ = false;
  phase_ = Phase::kShift;
  swing_leg_ = kCrawlOrder[0];
  swing_t0_ = 0.0;
  swing_held_ = false;
  landing_ = false;
  standup_landing_ = false;
  halt_t_ = 0.0;
  halt_load_fraction_.fill(1.0);
  sliding_since_s_.reset();
  held_swing_p_W_.setZero();
  swing_target_n_W_ = Eigen::Vector3d::UnitZ();
  scenario_done_ = false;
  crawl_started_ = false;
  distance_m_ = 0.0;
  crawl_origin_xy_.setZero();
  steps_completed_ = 0;
}

void CrawlPlanner::abandon_plan() {
  const std::array<SidePlaneEstimator, 2> planes = planes_;
  reset();
  planes_ = planes;
}

CommandStatus CrawlPlanner::submit(const OperatorCommand& command) {
  if (mode_ == PlannerMode::kHalted) return CommandStatus::kRejected;
  const bool crawl_pending = goal_ == Goal::kCrawl && mode_ != PlannerMode::kCrawl;
  switch (command.action) {
    case OperatorAction::kStand:
      if (mode_ == PlannerMode::kSitDown) return CommandStatus::kRejected;
      if (mode_ == PlannerMode::kIdle || mode_ == PlannerMode::kCrawl || crawl_pending) {
        const bool changes = goal_ != Goal::kStand;
        goal_ = Goal::kStand;
        return changes ? CommandStatus::kAccepted : CommandStatus::kIgnored;
      }
      return CommandStatus::kIgnored;
    case OperatorAction::kCrawl:
      if (mode_ == PlannerMode::kSitDown) return CommandStatus::kRejected;
      goal_ = Goal::kCrawl;
      crawl_command_ = command;
      return CommandStatus::kAccepted;
    case OperatorAction::kStop:
      if (mode_ == PlannerMode::kCrawl || crawl_pending) {
        goal_ = mode_ == PlannerMode::kIdle ? Goal::kNone : Goal::kStand;
        return CommandStatus::kAccepted;
      }
      if (mode_ == PlannerMode::kIdle) goal_ = Goal::kNone;
      return CommandStatus::kIgnored;
    case OperatorAction::kSitDown:
      if (mode_ == PlannerMode::kIdle || mode_ == PlannerMode::kSitDown) return CommandStatus::kIgnored;
      if (mode_ != PlannerMode::kStand) return CommandStatus::kRejected;
      goal_ = Goal::kSitDown;
      return CommandStatus::kAccepted;
  }
  return CommandStatus::kRejected;
}

PlannerStatus CrawlPlanner::step(const BaseState& base, const HalState& hal, std::uint64_t tick,
                                 PlannerReference& out) {
  const double t = static_cast<double>(tick) / config_.rate_hz;
  kinematics_.update(base, hal, n_W_);
  const bool usable = base.status != EstimatorStatus::kNotConverged;
  if (!usable && mode_ != PlannerMode::kIdle && mode_ != PlannerMode::kHalted) halt(HaltReason::kStateLost, t);
  if (!terrain_ && mode_ != PlannerMode::kIdle && mode_ != PlannerMode::kHalted) {
    // While the feet take the robot's weight their spheres sink into the terrain along its normal
    // (millimetres): positions from then are no samples of the surface, so the planes start over
    // from the loaded feet until the load has settled.
    if (mode_ == PlannerMode::kStandUp && !standup_landing_ && t - stand_up_t0_ < config_.plane_sample_settle_s) {
      foothold_W_ = kinematics_.p_WF();
      init_normals();
    } else {
      sample_sliding_feet();
    }
  }

  switch (mode_) {
    case PlannerMode::kIdle:
      if (usable && (goal_ == Goal::kStand || goal_ == Goal::kCrawl)) start_stand_up(t, base);
      break;
    case PlannerMode::kStandUp:
      if (standup_landing_) {
        advance_standup_landing(t, base);
      } else if (t >= segment_.end()) {
        mode_ = PlannerMode::kStand;
      }
      break;
    case PlannerMode::kSitDown:
      if (t >= segment_.end()) {
        mode_ = PlannerMode::kIdle;
        goal_ = Goal::kNone;
      }
      break;
    case PlannerMode::kCrawl: {
      watch_stance(t, base);
      if (mode_ == PlannerMode::kHalted) break;
      const bool scenario_end = config_.stop_after_distance_m > 0.0 && !scenario_done_ &&
                                distance_m_ >= config_.stop_after_distance_m;
      if (scenario_end) {
        scenario_done_ = true;
        goal_ = Goal::kStand;
      }
      if (goal_ != Goal::kCrawl) mode_ = PlannerMode::kStopping;
      advance_gait(t, base);
      break;
    }
    case PlannerMode::kStopping:
      watch_stance(t, base);
      if (mode_ != PlannerMode::kHalted) advance_gait(t, base);
      break;
    case PlannerMode::kHalted:
      if (landing_) advance_landing(t, base);
      break;
    case PlannerMode::kStand:
      break;
  }
  if (mode_ == PlannerMode::kStand) {
    if (goal_ == Goal::kCrawl) {
      start_crawl(t);
    } else if (goal_ == Goal::kSitDown) {
      start_sit_down(t);
    }
  }
  fill(t, tick, out);
  if (crawl_started_) distance_m_ = std::max(distance_m_, (out.p_WC.head<2>() - crawl_origin_xy_).norm());
  if (mode_ == PlannerMode::kIdle) return PlannerStatus::kWaiting;
  if (mode_ == PlannerMode::kHalted) return PlannerStatus::kHalted;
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
    if (!carries_load(leg, base)) {
      ++unloaded;
      unloaded_leg = leg;
    }
  }
  if (unloaded == 1 && !standup_landing_) {
    start_standup_landing(t, unloaded_leg);
    return;
  }
  standup_landing_ = false;
  stand_up_t0_ = t;
  foothold_W_ = kinematics_.p_WF();
  for (auto& s : stance_) s = true;
  init_normals();
  measured_height_m_ = kinematics_.p_WC().z() - mean_foothold_z();
  segment_.p1 = kinematics_.p_WC();
  segment_.q1 = kinematics_.q_WB();
  const Eigen::Vector2d xy = centroid_xy(foothold_W_);
  begin_segment(t, config_.stand_up_duration_s, Eigen::Vector3d(xy.x(), xy.y(), mean_foothold_z() + stand_height()),
                trunk_target(yaw_of(kinematics_.q_WB())));
  mode_ = PlannerMode::kStandUp;
}

void CrawlPlanner::start_standup_landing(double t, Leg leg) {
  foothold_W_ = kinematics_.p_WF();
  for (auto& s : stance_) s = true;
  stance_[at(leg)] = false;
  init_normals();
  // The foot goes down along its side's normal (from the other foot's contact force while the
  // side has one foothold: on a wall, perpendicular to it, since going straight down it would
  // slide) at the search speed, to the plane of the other foot on its side and up to
  // search_depth_m beyond; contact ends it anywhere.
  const Eigen::Vector3d& p_WF = foothold_W_[at(leg)];
  const Eigen::Vector3d& n_W = n_W_[at(leg)];
  double height_m = 0.0;
  for (const Leg other : kLegs) {
    if (other != leg && is_left(other) == is_left(leg)) height_m = (p_WF - foothold_W_[at(other)]).dot(n_W);
  }
  SwingPlan down;
  down.p_start_W = down.p_target_W = p_WF;
  down.n_start_W = down.n_target_W = n_W;
  down.height_m = 0.0;
  down.duration_s = 1.0 / config_.rate_hz;
  down.search_depth_m = std::max(0.0, height_m) + config_.search_depth_m;
  down.search_duration_s = kMinJerkPeakRate * down.search_depth_m / config_.search_speed_m_s;
  swing_.plan(down);
  swing_target_n_W_ = n_W;
  swing_leg_ = leg;
  swing_t0_ = t;
  swing_held_ = false;
  // The robot holds still on the other three feet meanwhile.
  segment_.p1 = kinematics_.p_WC();
  segment_.q1 = kinematics_.q_WB();
  begin_segment(t, swing_.search_end(), segment_.p1, segment_.q1);
  standup_landing_ = true;
  mode_ = PlannerMode::kStandUp;
}

void CrawlPlanner::advance_standup_landing(double t, const BaseState& base) {
  if (contact(swing_leg_, base)) {
    touch_down_t_[at(swing_leg_)] = t;  // its load ramps in during the stand-up
    start_stand_up(t, base);
  } else if (t - swing_t0_ >= swing_.search_end()) {
    held_swing_p_W_ = swing_.sample(swing_.search_end()).p_W;
    swing_held_ = true;
    standup_landing_ = false;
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
  const double floor_z = mean_foothold_z();
  double z = floor_z + config_.sit_com_height_m;
  for (; z < p.z(); z += kHeightStep_m) {
    const Eigen::Vector3d p_WB = kinematics_.p_WB() + (Eigen::Vector3d(p.x(), p.y(), z) - kinematics_.p_WC());
    bool reachable = true;
    for (const Leg leg : kLegs) reachable = reachable && kinematics_.reachable(leg, foothold_W_[at(leg)], p_WB, segment_.q1);
    if (reachable) break;
  }
  if (z > floor_z + config_.sit_com_height_m) z += kHeightMargin_m;
  begin_segment(t, config_.sit_down_duration_s, Eigen::Vector3d(p.x(), p.y(), std::min(z, p.z())), segment_.q1);
  mode_ = PlannerMode::kSitDown;
}

void CrawlPlanner::start_crawl(double t) {
  if (!gait_initialised_) {
    gait_.xy = centroid_xy(foothold_W_);
    gait_.yaw = yaw_of(segment_.q1);
    cycle_leg_ = 0;
    gait_initialised_ = true;
  }
  if (!crawl_started_) {
    crawl_started_ = true;
    crawl_origin_xy_ = segment_.p1.head<2>();
  }
  mode_ = PlannerMode::kCrawl;
  start_step(t);
}

// ---- gait --------------------------------------------------------------------------------------

void CrawlPlanner::start_step(double t) {
  if (cycle_leg_ == 0) {
    // A new cycle: the gait frame's next pose from the latest crawl command.
    const double cycle_s = kNumLegs * (config_.shift_duration_s + config_.swing_duration_s);
    const OperatorCommand& c = crawl_command_;
    Eigen::Vector2d step(c.step_length_m > 0.0 ? c.step_length_m : c.forward_speed_m_s * cycle_s,
                         c.lateral_speed_m_s * cycle_s);
    if (step.norm() > config_.max_step_length_m) step *= config_.max_step_length_m / step.norm();
    const double yaw_step =
        std::clamp(c.yaw_rate_rad_s, -config_.max_yaw_rate_rad_s, config_.max_yaw_rate_rad_s) * cycle_s;
    gait_next_.yaw = gait_.yaw + yaw_step;
    gait_next_.xy = gait_.xy + rotated(gait_.yaw + 0.5 * yaw_step, step);
    // Each step goes to the leg that trails: backwards the front legs do.
    backward_cycle_ = step.x() < 0.0;
  }
  const Leg leg = (backward_cycle_ ? kBackwardCrawlOrder : kCrawlOrder)[static_cast<std::size_t>(cycle_leg_)];
  swing_leg_ = leg;

  // CoM: the point of the other three feet's triangle nearest to the progression point that keeps
  // the margin. The progression point advances a quarter of the cycle's displacement per step and
  // sits half-way through this step's quarter.
  Triangle2 triangle;
  std::size_t k = 0;
  for (const Leg other : kLegs) {
    if (other != leg) triangle[k++] = foothold_W_[at(other)].head<2>();
  }
  const double progress = (cycle_leg_ + 0.5) / kNumLegs;
  const Eigen::Vector2d progression = gait_.xy + progress * (gait_next_.xy - gait_.xy);
  Eigen::Vector2d com_xy;
  if (!nearest_point_with_margin(progression, triangle, config_.stability_margin_m, com_xy)) {
    halt(HaltReason::kSupportTooSmall, t);
    return;
  }
  const double yaw = gait_.yaw + (cycle_leg_ + 1.0) / kNumLegs * (gait_next_.yaw - gait_.yaw);
  const Eigen::Vector3d com_target(com_xy.x(), com_xy.y(), mean_foothold_z() + stand_height());
  const Eigen::Quaterniond trunk = trunk_target(yaw);
  // The base pose expected during the swing (the base moves with the CoM), for the reach check.
  plan_swing(leg, kinematics_.p_WB() + (com_target - kinematics_.p_WC()), trunk);
  begin_segment(t, config_.shift_duration_s, com_target, trunk);
  phase_ = Phase::kShift;
}

void CrawlPlanner::start_recentre(double t) {
  const Eigen::Vector2d xy = centroid_xy(foothold_W_);
  begin_segment(t, config_.shift_duration_s, Eigen::Vector3d(xy.x(), xy.y(), mean_foothold_z() + stand_height()),
                segment_.q1);
  phase_ = Phase::kRecentre;
}

void CrawlPlanner::advance_gait(double t, const BaseState& base) {
  switch (phase_) {
    case Phase::kShift:
      if (t >= segment_.end()) {
        // The swing starts where the foot is, not at the foothold of its touch-down: a stance foot
        // creeps by millimetres, and an impedance pulled towards the old foothold would drag the
        // foot along the terrain while it still touches it.
        SwingPlan plan = swing_.plan();
        plan.p_start_W = kinematics_.p_WF()[at(swing_leg_)];
        swing_.plan(plan);
        stance_[at(swing_leg_)] = false;
        swing_t0_ = t;
        phase_ = Phase::kSwing;
      }
      break;
    case Phase::kSwing: {
      const double since_lift_off = t - swing_t0_;
      if (since_lift_off >= config_.early_contact_fraction * swing_.swing_end() && contact(swing_leg_, base)) {
        touch_down(t, kinematics_.p_WF()[at(swing_leg_)]);
      } else if (since_lift_off >= swing_.search_end()) {
        halt(HaltReason::kTouchDownNotFound, t);
      }
      break;
    }
    case Phase::kRecentre:
      if (t >= segment_.end()) mode_ = PlannerMode::kStand;
      break;
  }
}

void CrawlPlanner::touch_down(double t, const Eigen::Vector3d& p_WF) {
  const Leg leg = swing_leg_;
  foothold_W_[at(leg)] = p_WF;
  stance_[at(leg)] = true;
  touch_down_t_[at(leg)] = t;
  ++steps_per_leg_[at(leg)];
  ++steps_completed_;
  if (terrain_) {
    const int surface = terrain_->surface_under(p_WF);
    n_W_[at(leg)] = surface >= 0 ? terrain_->terrain().surface(surface).n_W : swing_target_n_W_;
  } else {
    planes_[side_of(leg)].add(p_WF);
    last_sample_W_[at(leg)] = p_WF;
    set_side_normals(leg);
  }
  cycle_leg_ = (cycle_leg_ + 1) % kNumLegs;
  if (cycle_leg_ == 0) gait_ = gait_next_;
  if (mode_ == PlannerMode::kStopping) {
    start_recentre(t);
  } else {
    start_step(t);
  }
}

void CrawlPlanner::halt(HaltReason reason, double t) {
  // The load each foot has now, from which the halted reference ramps it back to full.
  PlannerReference now;
  fill(t, 0, now);
  for (std::size_t i = 0; i < kNumLegs; ++i) halt_load_fraction_[i] = stance_[i] ? now.load_fraction[i] : 0.0;
  halt_t_ = t;
  // Freeze the reference where it is now, at rest.
  const ProfileSample s = min_jerk(t, segment_.t0, segment_.duration);
  const Eigen::Vector3d p = segment_.p0 + s.s * (segment_.p1 - segment_.p0);
  const Eigen::Quaterniond q = exp_times(s.s * segment_.rotation_W, segment_.q0);
  segment_.p0 = segment_.p1 = p;
  segment_.q0 = segment_.q1 = q;
  segment_.rotation_W.setZero();
  const bool in_swing = (mode_ == PlannerMode::kCrawl || mode_ == PlannerMode::kStopping) && !stance_[at(swing_leg_)];
  mode_ = PlannerMode::kHalted;
  halt_reason_ = reason;
  if (!in_swing) return;
  const Eigen::Vector3d p_now_W = swing_.sample(t - swing_t0_).p_W;
  if (reason != HaltReason::kTrunkNotHeld && reason != HaltReason::kStanceFootSliding) {
    held_swing_p_W_ = p_now_W;
    swing_held_ = true;
    return;
  }
  // Three feet no longer hold the robot: the swing foot goes the shortest way down, to the nearest
  // point of the terrain plane under it (perpendicular to a wall, not sliding down it).
  SwingPlan landing;
  landing.p_start_W = p_now_W;
  landing.n_start_W = swing_target_n_W_;
  const Eigen::Vector3d p_under_W = on_surface(swing_leg_, p_now_W.head<2>(), landing.n_target_W);
  landing.p_target_W = p_now_W - (p_now_W - p_under_W).dot(landing.n_target_W) * landing.n_target_W;
  swing_target_n_W_ = landing.n_target_W;
  landing.height_m = 1e-3;  // no clearance: the shortest way down
  landing.duration_s = config_.landing_duration_s;
  landing.search_depth_m = config_.search_depth_m;
  landing.search_duration_s = search_duration_s();
  swing_.plan(landing);
  swing_t0_ = t;
  landing_ = true;
}

void CrawlPlanner::watch_stance(double t, const BaseState& base) {
  const ProfileSample s = min_jerk(t, segment_.t0, segment_.duration);
  const Eigen::Quaterniond q_ref = exp_times(s.s * segment_.rotation_W, segment_.q0);
  if (rotation_between(q_ref, base.q_WB).norm() > config_.max_orientation_error_rad) {
    halt(HaltReason::kTrunkNotHeld, t);
    return;
  }
  if (base.status != EstimatorStatus::kDegraded) {
    sliding_since_s_.reset();
    return;
  }
  if (!sliding_since_s_) sliding_since_s_ = t;
  if (t - *sliding_since_s_ >= config_.max_slip_duration_s) halt(HaltReason::kStanceFootSliding, t);
}

void CrawlPlanner::advance_landing(double t, const BaseState& base) {
  const Leg leg = swing_leg_;
  if (contact(leg, base)) {
    const Eigen::Vector3d& p_WF = kinematics_.p_WF()[at(leg)];
    foothold_W_[at(leg)] = p_WF;
    stance_[at(leg)] = true;
    touch_down_t_[at(leg)] = t;
    if (terrain_) {
      const int surface = terrain_->surface_under(p_WF);
      n_W_[at(leg)] = surface >= 0 ? terrain_->terrain().surface(surface).n_W : swing_target_n_W_;
    } else {
      n_W_[at(leg)] = swing_target_n_W_;
      last_sample_W_[at(leg)] = p_WF;
    }
    landing_ = false;
  } else if (t - swing_t0_ >= swing_.search_end()) {
    held_swing_p_W_ = swing_.sample(swing_.search_end()).p_W;
    swing_held_ = true;
    landing_ = false;
  }
}

double CrawlPlanner::search_duration_s() const {
  return config_.search_depth_m > 0.0 ? kMinJerkPeakRate * config_.search_depth_m / config_.search_speed_m_s
                                      : 1.0 / config_.rate_hz;
}

bool CrawlPlanner::carries_load(Leg leg, const BaseState& base) const {
  if (config_.contact_source == ContactSource::kProbability) {
    return base.contact_probability[at(leg)] >= config_.contact_probability_threshold;
  }
  return kinematics_.force_valid()[at(leg)] && kinematics_.f_W()[at(leg)].norm() >= config_.contact_force_threshold_N;
}

bool CrawlPlanner::contact(Leg leg, const BaseState& base) const {
  if (config_.contact_source == ContactSource::kProbability) {
    return base.contact_probability[at(leg)] >= config_.contact_probability_threshold;
  }
  return kinematics_.force_valid()[at(leg)] &&
         kinematics_.f_W()[at(leg)].dot(swing_target_n_W_) >= config_.contact_force_threshold_N;
}

// ---- footholds and terrain ---------------------------------------------------------------------

void CrawlPlanner::plan_swing(Leg leg, const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB) {
  const double outward = is_left(leg) ? 1.0 : -1.0;
  Eigen::Vector2d offset((is_front(leg) ? 1.0 : -1.0) * config_.foot_offset_x_m, outward * config_.foot_offset_y_m);
  if (!terrain_) {
    // Up the side's plane on a foot's even steps, down on its odd ones (plane_estimate.hpp).
    offset.y() += (steps_per_leg_[at(leg)] % 2 == 0 ? 1.0 : -1.0) * outward * config_.lateral_probe_m;
  }
  const Eigen::Vector2d nominal = gait_next_.xy + rotated(gait_next_.yaw, offset);
  SwingPlan plan;
  plan.p_start_W = foothold_W_[at(leg)];
  plan.n_start_W = n_W_[at(leg)];
  plan.height_m = config_.step_height_m;
  plan.duration_s = config_.swing_duration_s;
  plan.search_depth_m = config_.search_depth_m;
  plan.search_duration_s = search_duration_s();
  // The target is pulled back towards the old foothold until the leg can follow the whole swing
  // (sampled every tenth of it) from the base pose expected during the swing; stepping in place
  // is the last resort.
  for (const double fraction : {1.0, 0.75, 0.5, 0.25, 0.0}) {
    const Eigen::Vector2d xy = plan.p_start_W.head<2>() + fraction * (nominal - plan.p_start_W.head<2>());
    plan.p_target_W = fraction > 0.0 ? on_surface(leg, xy, plan.n_target_W) : plan.p_start_W;
    if (fraction == 0.0) plan.n_target_W = plan.n_start_W;
    swing_.plan(plan);
    bool reachable = true;
    for (int k = 1; k <= 10 && reachable; ++k) {
      reachable = kinematics_.reachable(leg, swing_.sample(0.1 * k * plan.duration_s).p_W, p_WB, q_WB);
    }
    if (reachable) break;
  }
  swing_target_n_W_ = plan.n_target_W;
}

Eigen::Vector3d CrawlPlanner::on_surface(Leg leg, const Eigen::Vector2d& xy, Eigen::Vector3d& n_W) const {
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

void CrawlPlanner::init_normals() {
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
      if (feet_on_plane && side_of(leg) == side && stance_[at(leg)]) {
        const PlaneFit& fit = plane.estimate();
        feet_on_plane = std::abs((foothold_W_[at(leg)] - fit.p_W).dot(fit.n_W)) <= kKeptPlaneTolerance_m;
      }
    }
    if (feet_on_plane) {
      // A foot that is not where it last sampled the plane is a new sample of it.
      for (const Leg leg : kLegs) {
        const auto i = at(leg);
        if (side_of(leg) != side || !stance_[i]) continue;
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
      if (side_of(leg) == side && stance_[at(leg)] && kinematics_.force_valid()[at(leg)]) {
        force += 0.5 * kinematics_.f_W()[at(leg)];
      }
    }
    if (force.norm() >= config_.prior_force_threshold_N) plane.set_prior(force.normalized());
    for (const Leg leg : kLegs) {
      if (side_of(leg) != side || !stance_[at(leg)]) continue;
      plane.add(foothold_W_[at(leg)]);
      last_sample_W_[at(leg)] = foothold_W_[at(leg)];
    }
    for (const Leg leg : kLegs) {
      if (side_of(leg) == side) n_W_[at(leg)] = plane.estimate().n_W;
    }
  }
}

void CrawlPlanner::sample_sliding_feet() {
  // A stance foot stays on the terrain however it moves (slides, or rolls as the leg turns over
  // it), so where it has moved to is a point of its surface: on a wall whose slope the vertical
  // prior gets wrong, the first centimetre a foot slides down it fixes the wall's plane.
  for (const Leg leg : kLegs) {
    const auto i = at(leg);
    if (!stance_[i]) continue;
    const Eigen::Vector3d& p = kinematics_.p_WF()[i];
    if ((p - last_sample_W_[i]).norm() < config_.plane_sample_spacing_m) continue;
    last_sample_W_[i] = p;
    foothold_W_[i] = p;
    planes_[side_of(leg)].add(p);
    set_side_normals(leg);
  }
}

void CrawlPlanner::set_side_normals(Leg leg) {
  for (const Leg other : kLegs) {
    if (is_left(other) == is_left(leg)) n_W_[at(other)] = planes_[side_of(leg)].estimate().n_W;
  }
}

Eigen::Quaterniond CrawlPlanner::trunk_target(double yaw) const {
  const Eigen::Quaterniond heading(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  if (!config_.follow_slope) return heading;
  const PlaneFit fit = fit_plane(foothold_W_, Eigen::Vector3d::UnitZ(), config_.plane_min_spread_m);
  if (fit.kind != PlaneFitKind::kPlane) return heading;
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), fit.n_W) * heading;
}

double CrawlPlanner::stand_height() const {
  return config_.com_height_m > 0.0 ? config_.com_height_m : measured_height_m_;
}

double CrawlPlanner::mean_foothold_z() const {
  double z = 0.0;
  for (const auto& p : foothold_W_) z += p.z();
  return z / static_cast<double>(kNumLegs);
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
  out.tick = tick;
  out.mode = mode_;
  out.gait_phase = 0.0;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    out.mu[i] = config_.mu;
    out.load_fraction[i] = 1.0;
    out.n_W[i] = n_W_[i];
    out.v_WF[i].setZero();
    out.a_WF[i].setZero();
  }
  if (mode_ == PlannerMode::kIdle) {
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
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    out.stance[i] = stance_[i];
    out.p_WF[i] = foothold_W_[i];
  }
  const std::size_t swing = at(swing_leg_);
  const auto ramp = [](double elapsed, double duration) {
    return duration > 0.0 ? std::max(kMinLoadFraction, min_jerk(elapsed, 0.0, duration).s) : 1.0;
  };
  if (mode_ == PlannerMode::kHalted) {
    // Back to full load from where each foot was at the halt (or from its landing), never down.
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      if (stance_[i]) {
        out.load_fraction[i] = std::max(halt_load_fraction_[i],
                                        ramp(t - std::max(touch_down_t_[i], halt_t_), config_.load_duration_s));
      }
    }
  } else {
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      if (stance_[i]) out.load_fraction[i] = ramp(t - touch_down_t_[i], config_.load_duration_s);
    }
  }
  const bool gait = mode_ == PlannerMode::kCrawl || mode_ == PlannerMode::kStopping ||
                    (mode_ == PlannerMode::kHalted && gait_initialised_);
  if (gait) {
    const double step_s = config_.shift_duration_s + config_.swing_duration_s;
    double within = 0.0;
    if (phase_ == Phase::kShift) within = (t - segment_.t0) / step_s;
    if (phase_ == Phase::kSwing) within = (config_.shift_duration_s + t - swing_t0_) / step_s;
    out.gait_phase = (cycle_leg_ + std::clamp(within, 0.0, 1.0 - 1e-9)) / kNumLegs;
    if (mode_ != PlannerMode::kHalted && phase_ == Phase::kShift && stance_[swing]) {
      out.load_fraction[swing] =
          std::min(out.load_fraction[swing], ramp(segment_.end() - t, config_.unload_duration_s));
    }
  }
  if (!stance_[swing]) {
    out.n_W[swing] = swing_target_n_W_;
    if (swing_held_) {
      out.p_WF[swing] = held_swing_p_W_;
    } else {
      const SwingSample sample = swing_.sample(t - swing_t0_);
      out.p_WF[swing] = sample.p_W;
      out.v_WF[swing] = sample.v_W;
      out.a_WF[swing] = sample.a_W;
    }
  }
}

}  // namespace groove::planning
