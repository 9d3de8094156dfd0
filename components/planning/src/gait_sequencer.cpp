#include "groove/planning/gait_sequencer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "groove/planning/min_jerk.hpp"

namespace groove::planning {
namespace {

Eigen::Vector2d rotated(double yaw, const Eigen::Vector2d& v) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace

void GaitSequencer::configure(const CrawlConfig& config) {
  config_ = config;
  reset();
}

void GaitSequencer::reset() {
  phase_ = GaitPhase::kNotStarted;
  gait_ = GaitFrame{};
  gait_next_ = GaitFrame{};
  cycle_leg_ = 0;
  order_ = kCrawlOrder;
  stance_.fill(true);
  swing_leg_ = kCrawlOrder[0];
  swing_t0_ = 0.0;
  swing_ = SwingTrajectory{};
  swing_target_n_W_ = Eigen::Vector3d::UnitZ();
  held_p_W_.setZero();
  touch_down_t_.fill(-std::numeric_limits<double>::infinity());
  steps_completed_ = 0;
}

void GaitSequencer::begin(const Eigen::Vector2d& xy, double yaw) {
  if (started()) return;
  gait_.xy = xy;
  gait_.yaw = yaw;
  cycle_leg_ = 0;
  phase_ = GaitPhase::kShift;
}

Leg GaitSequencer::begin_step(const OperatorCommand& c) {
  if (cycle_leg_ == 0) {
    // A new cycle: the gait frame's next pose from the latest crawl command.
    const double cycle_s = kNumLegs * (config_.shift_duration_s + config_.swing_duration_s);
    Eigen::Vector2d step(c.step_length_m > 0.0 ? c.step_length_m : c.forward_speed_m_s * cycle_s,
                         c.lateral_speed_m_s * cycle_s);
    if (step.norm() > config_.max_step_length_m) step *= config_.max_step_length_m / step.norm();
    const double yaw_step =
        std::clamp(c.yaw_rate_rad_s, -config_.max_yaw_rate_rad_s, config_.max_yaw_rate_rad_s) * cycle_s;
    gait_next_.yaw = gait_.yaw + yaw_step;
    gait_next_.xy = gait_.xy + rotated(gait_.yaw + 0.5 * yaw_step, step);
    // Each step goes to the leg that trails: backwards the front legs do.
    order_ = step.x() < 0.0 ? kBackwardCrawlOrder : kCrawlOrder;
  }
  swing_leg_ = order_[static_cast<std::size_t>(cycle_leg_)];
  return swing_leg_;
}

Eigen::Vector2d GaitSequencer::progression_xy() const {
  // The progression point advances a quarter of the cycle's displacement per step and sits
  // half-way through this step's quarter.
  const double progress = (cycle_leg_ + 0.5) / kNumLegs;
  return gait_.xy + progress * (gait_next_.xy - gait_.xy);
}

double GaitSequencer::step_yaw() const {
  return gait_.yaw + (cycle_leg_ + 1.0) / kNumLegs * (gait_next_.yaw - gait_.yaw);
}

void GaitSequencer::plan_swing(Leg leg, const Eigen::Vector2d& nominal, const FootholdModel& footholds,
                               const RobotKinematics& kinematics, const Eigen::Vector3d& p_WB,
                               const Eigen::Quaterniond& q_WB) {
  SwingPlan plan;
  plan.p_start_W = footholds.foothold_W()[at(leg)];
  plan.n_start_W = footholds.n_W()[at(leg)];
  plan.height_m = config_.step_height_m;
  plan.duration_s = config_.swing_duration_s;
  plan.search_depth_m = config_.search_depth_m;
  plan.search_duration_s = search_duration_s();
  // The target is pulled back towards the old foothold until the leg can follow the whole swing
  // (sampled every tenth of it) from the base pose expected during the swing; stepping in place
  // is the last resort.
  for (const double fraction : {1.0, 0.75, 0.5, 0.25, 0.0}) {
    const Eigen::Vector2d xy = plan.p_start_W.head<2>() + fraction * (nominal - plan.p_start_W.head<2>());
    plan.p_target_W = fraction > 0.0 ? footholds.on_surface(leg, xy, plan.n_target_W) : plan.p_start_W;
    if (fraction == 0.0) plan.n_target_W = plan.n_start_W;
    swing_.plan(plan);
    bool reachable = true;
    for (int k = 1; k <= 10 && reachable; ++k) {
      reachable = kinematics.reachable(leg, swing_.sample(0.1 * k * plan.duration_s).p_W, p_WB, q_WB);
    }
    if (reachable) break;
  }
  swing_target_n_W_ = plan.n_target_W;
}

void GaitSequencer::lift_off(double t, const Eigen::Vector3d& p_WF) {
  SwingPlan plan = swing_.plan();
  plan.p_start_W = p_WF;
  swing_.plan(plan);
  stance_[at(swing_leg_)] = false;
  swing_t0_ = t;
  phase_ = GaitPhase::kSwing;
}

bool GaitSequencer::contact_counts(double t) const {
  return t - swing_t0_ >= config_.early_contact_fraction * swing_.swing_end();
}

bool GaitSequencer::search_over(double t) const { return t - swing_t0_ >= swing_.search_end(); }

void GaitSequencer::touch_down(double t) {
  stance_[at(swing_leg_)] = true;
  touch_down_t_[at(swing_leg_)] = t;
  ++steps_completed_;
  cycle_leg_ = (cycle_leg_ + 1) % kNumLegs;
  if (cycle_leg_ == 0) gait_ = gait_next_;
}

void GaitSequencer::stand_on_all_feet() { stance_.fill(true); }

void GaitSequencer::lift(Leg leg) {
  stance_.fill(true);
  stance_[at(leg)] = false;
}

void GaitSequencer::start_swing(Leg leg, const SwingPlan& plan, double t) {
  swing_.plan(plan);
  swing_target_n_W_ = plan.n_target_W;
  swing_leg_ = leg;
  swing_t0_ = t;
}

void GaitSequencer::land(Leg leg, double t) {
  stance_[at(leg)] = true;
  touch_down_t_[at(leg)] = t;
}

bool GaitSequencer::contact(Leg leg, const BaseState& base, const RobotKinematics& kinematics) const {
  if (config_.contact_source == ContactSource::kProbability) {
    return base.contact_probability[at(leg)] >= config_.contact_probability_threshold;
  }
  return kinematics.force_valid()[at(leg)] &&
         kinematics.f_W()[at(leg)].dot(swing_target_n_W_) >= config_.contact_force_threshold_N;
}

bool GaitSequencer::carries_load(Leg leg, const BaseState& base, const RobotKinematics& kinematics) const {
  if (config_.contact_source == ContactSource::kProbability) {
    return base.contact_probability[at(leg)] >= config_.contact_probability_threshold;
  }
  return kinematics.force_valid()[at(leg)] && kinematics.f_W()[at(leg)].norm() >= config_.contact_force_threshold_N;
}

double GaitSequencer::search_duration_s() const {
  return config_.search_depth_m > 0.0 ? kMinJerkPeakRate * config_.search_depth_m / config_.search_speed_m_s
                                      : 1.0 / config_.rate_hz;
}

double GaitSequencer::gait_phase(double t, double shift_t0) const {
  const double step_s = config_.shift_duration_s + config_.swing_duration_s;
  double within = 0.0;
  if (phase_ == GaitPhase::kShift) within = (t - shift_t0) / step_s;
  if (phase_ == GaitPhase::kSwing) within = (config_.shift_duration_s + t - swing_t0_) / step_s;
  return (cycle_leg_ + std::clamp(within, 0.0, 1.0 - 1e-9)) / kNumLegs;
}

}  // namespace groove::planning
