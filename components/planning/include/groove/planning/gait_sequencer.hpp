#pragma once
// The crawl's gait: the gait frame and its cycles, the order the legs step in, each step's shift
// and swing, lift-off and touch-down, and the foot in the air (its swing trajectory, the normal it
// approaches, the position it holds on a halt). The stance set is this sequencer's.
//
// @system GaitSequencer (CrawlPlanner owns one; allocation-free after configure(), no exception)
//   inputs   the crawl command (step length or speeds, yaw rate) at the start of each cycle;
//            the measured foot centre at lift-off; contact (BaseState::contact_probability or
//            the joint-torque force estimate of RobotKinematics) during a swing
//   output   phase(), stance(), swing_leg(), swing() (trajectory since swing_t0()),
//            swing_target_n_W(), held_p_W(), gait_phase(), progression_xy(), step_yaw(),
//            touch_down_t() (load ramps), steps_completed()
//   state    GaitPhase, the gait frame at the start and end of the cycle, the leg order of the
//            cycle, the position in it, the stance flags, the swing trajectory and lift-off time
//   params   CrawlConfig: shift_duration_s, swing_duration_s, step_height_m, max_step_length_m,
//            max_yaw_rate_rad_s, early_contact_fraction, search_depth_m, search_speed_m_s,
//            contact_source and its thresholds, rate_hz
//
// A cycle is four steps, one per leg, in kCrawlOrder (LH, LF, RH, RF), or kBackwardCrawlOrder
// (LF, LH, RF, RH) on a cycle whose step goes backwards: the trailing leg of a side steps first
// either way. Each step is a shift (four feet stance, the CoM moves; kShift) then a swing (three
// feet stance, the swing foot follows its trajectory; kSwing); a stop ends with kRecentre (the
// CoM back over the four feet). The gait frame G (x, y, yaw) advances once per cycle by the
// commanded step (step_length_m, or forward/lateral speed × cycle time, bounded by
// max_step_length_m) and yaw (yaw rate × cycle time): the footholds follow G, not where the feet
// actually landed, so they do not drift.

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "groove/planning/crawl_config.hpp"
#include "groove/planning/foothold_model.hpp"
#include "groove/planning/robot_kinematics.hpp"
#include "groove/planning/swing_trajectory.hpp"
#include "groove/types/robot.hpp"
#include "groove/types/state.hpp"

namespace groove::planning {

// The crawl order: LH, LF, RH, RF; on a cycle whose step goes backwards (x < 0 in the gait frame)
// the mirror image, LF, LH, RF, RH: the trailing leg of a side steps first either way.
inline constexpr std::array<Leg, kNumLegs> kCrawlOrder{Leg::LH, Leg::LF, Leg::RH, Leg::RF};
inline constexpr std::array<Leg, kNumLegs> kBackwardCrawlOrder{Leg::LF, Leg::LH, Leg::RF, Leg::RH};

// Where the crawl is going: the centre of the nominal stance and its heading.
struct GaitFrame {
  Eigen::Vector2d xy{Eigen::Vector2d::Zero()};  // world x, y [m]
  double yaw = 0.0;                              // [rad]
};

enum class GaitPhase : std::uint8_t {
  kNotStarted = 0,  // no crawl since reset(): the gait frame is not set
  kShift,           // four feet stance, the CoM moves over the next support triangle
  kSwing,           // three feet stance, the swing foot follows swing() (then searches)
  kRecentre,        // stopping: the CoM moves back over the centre of the four feet
};

class GaitSequencer {
 public:
  // config must be valid (validate()). Then reset().
  void configure(const CrawlConfig& config);
  // kNotStarted, all feet stance, no touch-down yet, no foot held.
  void reset();

  // The first crawl since reset() sets the gait frame at xy [m], yaw [rad] and starts the cycle
  // at its first leg; later crawls continue the cycle where it stopped.
  void begin(const Eigen::Vector2d& xy, double yaw);
  bool started() const { return phase_ != GaitPhase::kNotStarted; }

  // A new step: on a new cycle (its first leg), the gait frame's next pose from the crawl command
  // and the cycle's leg order. Returns the leg that steps now (swing_leg()).
  Leg begin_step(const OperatorCommand& crawl_command);
  // Where the CoM goes on this step: the gait frame advanced by (j + ½)/4 of the cycle for the
  // j-th step. And the trunk's yaw at the end of the step: (j + 1)/4 of the cycle's yaw step.
  Eigen::Vector2d progression_xy() const;
  double step_yaw() const;
  // The swing of `leg` to its nominal target xy [m] (FootholdModel::nominal_target_xy), put on the
  // terrain and pulled back towards the old foothold by quarters (down to stepping in place) until
  // the leg can follow the whole swing (sampled every tenth) inside its joint limits from the base
  // pose (p_WB, q_WB) expected during the swing.
  void plan_swing(Leg leg, const Eigen::Vector2d& nominal_xy, const FootholdModel& footholds,
                  const RobotKinematics& kinematics, const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB);
  void shift() { phase_ = GaitPhase::kShift; }
  void recentre() { phase_ = GaitPhase::kRecentre; }

  // End of the shift at time t [s]: the swing leg leaves the stance set and its swing starts where
  // the foot is, p_WF (not at its touch-down foothold: a stance foot creeps by millimetres, and an
  // impedance pulled towards the old foothold would drag the foot along the terrain).
  void lift_off(double t, const Eigen::Vector3d& p_WF);
  // In a swing at t: contacts count (after early_contact_fraction of the swing; before, the foot
  // is leaving the ground), and the search has ended without one.
  bool contact_counts(double t) const;
  bool search_over(double t) const;
  // The swing foot touched down at t: stance again, its load ramps in from t, the cycle moves on
  // (and the gait frame to its next pose after the cycle's last leg).
  void touch_down(double t);

  // The stand-up: all four feet stance.
  void stand_on_all_feet();
  // The stand-up with `leg` in the air: the other three stance.
  void lift(Leg leg);
  // `leg` follows `plan` from t on (the put-down before a stand-up, a landing on a halt).
  void start_swing(Leg leg, const SwingPlan& plan, double t);
  // `leg` is stance again at t without a step (a landing); or only its load ramp restarts at t.
  void land(Leg leg, double t);
  void load_from(Leg leg, double t) { touch_down_t_[at(leg)] = t; }
  // The foot in the air holds p_W [m] (a halt with no contact).
  void hold(const Eigen::Vector3d& p_W) { held_p_W_ = p_W; }

  // Contact of `leg`: contact probability, or the joint-torque force along the swing target's
  // normal at least contact_force_threshold_N.
  bool contact(Leg leg, const BaseState& base, const RobotKinematics& kinematics) const;
  // The foot carries part of the robot: a contact force of any direction, or contact probability.
  bool carries_load(Leg leg, const BaseState& base, const RobotKinematics& kinematics) const;
  // The search part of a swing plan [s]: search_depth_m at search_speed_m_s peak.
  double search_duration_s() const;

  // PlannerReference::gait_phase at t [s] in [0, 1): the cycle's progress; shift_t0: the start of
  // the current CoM segment [s].
  double gait_phase(double t, double shift_t0) const;

  GaitPhase phase() const { return phase_; }
  const FootFlags& stance() const { return stance_; }
  Leg swing_leg() const { return swing_leg_; }
  double swing_t0() const { return swing_t0_; }
  const SwingTrajectory& swing() const { return swing_; }
  const Eigen::Vector3d& swing_target_n_W() const { return swing_target_n_W_; }
  const Eigen::Vector3d& held_p_W() const { return held_p_W_; }
  const std::array<double, kNumLegs>& touch_down_t() const { return touch_down_t_; }
  std::uint64_t steps_completed() const { return steps_completed_; }
  int cycle_leg() const { return cycle_leg_; }
  const std::array<Leg, kNumLegs>& order() const { return order_; }
  const GaitFrame& frame() const { return gait_; }
  const GaitFrame& next_frame() const { return gait_next_; }

 private:
  static std::size_t at(Leg leg) { return static_cast<std::size_t>(index(leg)); }

  CrawlConfig config_;
  GaitPhase phase_ = GaitPhase::kNotStarted;
  GaitFrame gait_{};                          // at the start of the current cycle
  GaitFrame gait_next_{};                     // at its end
  int cycle_leg_ = 0;                         // position in order_ of the leg stepping now or next
  std::array<Leg, kNumLegs> order_ = kCrawlOrder;  // this cycle's
  FootFlags stance_{};
  Leg swing_leg_ = kCrawlOrder[0];
  double swing_t0_ = 0.0;                     // lift-off time [s]
  SwingTrajectory swing_;
  Eigen::Vector3d swing_target_n_W_{Eigen::Vector3d::UnitZ()};
  Eigen::Vector3d held_p_W_{Eigen::Vector3d::Zero()};
  std::array<double, kNumLegs> touch_down_t_{};  // each foot's latest touch-down [s] (load ramp)
  std::uint64_t steps_completed_ = 0;
};

}  // namespace groove::planning
