#pragma once
// The crawl planner's mode machine: which mode the planner is in, what the operator has asked for,
// why it halted, and the landings that belong to a mode (a foot put down before a stand-up, the
// swing foot landing on a safe stop). Pure logic, no robot model: CrawlPlanner (the facade) does
// the motion each transition starts and tells the machine when it is done.
//
// @system ModeMachine (CrawlPlanner owns one; every call allocation-free and noexcept in effect)
//   inputs   submit(OperatorCommand)      answered at once (CommandStatus), see the table below
//            transition calls from step() stand_up(), rise(), stand(), crawl(), sat_down(),
//                                         keep_crawling(), halt(), landed(), landing_failed()
//   output   state() (ModeState: PlannerMode and its sub-state), mode(), goal(), halt_reason(),
//            crawl_command() (the latest crawl command: speeds, step length, yaw rate)
//   state    ModeState, Goal, HaltReason, the latest crawl command
//
// One enum, ModeState, holds the mode and its sub-state, so that no combination of flags can
// contradict another: kStandUp is kPuttingFootDown then kRising, kHalted is kHalted, kLanding or
// kFootHeld.
//
//   kIdle      --stand|crawl, base state usable-->  kRising (or kPuttingFootDown: one foot carries
//                                                    nothing, so it is put down first)
//   kPuttingFootDown --contact-->                   kRising       --height ramp done--> kStand
//   kStand     --crawl-->  kCrawl  --stop|stand, scenario distance-->  kStopping  --step done-->  kStand
//   kStand     --sit down-->  kSitDown  --height ramp done-->  kIdle (goal forgotten)
//   any mode but kIdle --fault-->  kHalted | kLanding | kFootHeld   (only reset() leaves them)
//   kLanding   --contact-->  kHalted;   --end of the search-->  kFootHeld
//
// submit() per (command, mode); "·" = ignored (nothing to change):
//            kIdle     kStandUp   kStand    kCrawl    kStopping  kSitDown  kHalted
//   stand    accepted  ·          ·         accepted  ·          rejected  rejected
//   crawl    accepted  accepted   accepted  accepted  accepted   rejected  rejected
//   stop     ·         ·          ·         accepted  ·          ·         rejected
//   sit down ·         rejected   accepted  rejected  rejected   ·         rejected
// A stand or stop that cancels a pending crawl (commanded in kIdle, kStandUp or kStopping) is
// accepted too; stop in kIdle forgets the goal.

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "groove/types/mode_names.hpp"
#include "groove/types/state.hpp"

namespace groove::planning {

enum class CommandStatus : std::uint8_t { kAccepted = 0, kIgnored = 1, kRejected = 2 };

enum class HaltReason : std::uint8_t {
  kNone = 0,
  kStateLost = 1,          // base state no longer usable while the robot was controlled
  kTouchDownNotFound = 2,  // no contact within search_depth_m past the target
  kSupportTooSmall = 3,    // the next support triangle's inradius is below the margin
  kTrunkNotHeld = 4,       // base orientation error above max_orientation_error_rad while crawling
  kStanceFootSliding = 5,  // the estimator reported a sliding stance foot for max_slip_duration_s
};

const char* to_string(CommandStatus status);
const char* to_string(HaltReason reason);

// The planner's mode with its sub-state.
enum class ModeState : std::uint8_t {
  kIdle = 0,
  kPuttingFootDown,  // kStandUp: the foot that carries nothing goes down until contact
  kRising,           // kStandUp: four feet stance, the CoM rises to the standing height
  kStand,
  kCrawl,
  kStopping,
  kSitDown,
  kHalted,    // the reference frozen at rest; every foot stance but, after the base state was lost
              // while a foot was being put down, that foot, which goes on down its search (no
              // state: no contact can end it)
  kLanding,   // halted on a safe stop: the foot in the air lands on the terrain under it
  kFootHeld,  // halted with a foot in the air that found no contact: it holds its last position
};

PlannerMode mode_of(ModeState state);

// What the operator last asked for; the machine works towards it at tick boundaries.
enum class Goal : std::uint8_t { kNone, kStand, kCrawl, kSitDown };

class ModeMachine {
 public:
  // kIdle, no goal, no halt reason, no crawl command.
  void reset();

  CommandStatus submit(const OperatorCommand& command);

  ModeState state() const { return state_; }
  PlannerMode mode() const { return mode_of(state_); }
  Goal goal() const { return goal_; }
  HaltReason halt_reason() const { return halt_reason_; }
  const OperatorCommand& crawl_command() const { return crawl_command_; }

  // The robot is under the planner's control: neither idle nor halted (a lost base state halts).
  bool controlled() const { return mode() != PlannerMode::kIdle && mode() != PlannerMode::kHalted; }
  // kIdle with a stand or crawl to do.
  bool wants_to_stand_up() const;

  // Transitions, each from the mode(s) named; the facade calls them when their condition holds.
  void put_foot_down() { state_ = ModeState::kPuttingFootDown; }  // kIdle
  void rise() { state_ = ModeState::kRising; }                    // kIdle, kPuttingFootDown
  void stand() { state_ = ModeState::kStand; }                    // kRising, kStopping
  void crawl() { state_ = ModeState::kCrawl; }                    // kStand
  void sit_down() { state_ = ModeState::kSitDown; }               // kStand
  void sat_down();                                                // kSitDown -> kIdle, no goal
  // kCrawl, every tick: the scenario distance (once) acts like a stand command; any goal other
  // than crawling starts the stop (the step in progress is finished first).
  void keep_crawling(bool scenario_distance_reached);
  // Any controlled mode: to kHalted, kLanding or kFootHeld. foot_in_air: a foot is out of the
  // stance set. Returns the new state. On a safe stop (kTrunkNotHeld, kStanceFootSliding) a swing
  // foot lands, three feet being what failed; any other fault in a swing, or a foot put down
  // before a stand-up that finds nothing, holds the foot where it is.
  ModeState halt(HaltReason reason, bool foot_in_air);
  void landed() { state_ = ModeState::kHalted; }            // kLanding: the foot is stance now
  void landing_failed() { state_ = ModeState::kFootHeld; }  // kLanding: no contact in the search

 private:
  ModeState state_ = ModeState::kIdle;
  HaltReason halt_reason_ = HaltReason::kNone;
  Goal goal_ = Goal::kNone;
  OperatorCommand crawl_command_{};
};

// The safe stop while crawling: the two signs that the stance no longer holds the robot.
class StanceWatch {
 public:
  // max_orientation_error_rad > 0, max_slip_duration_s > 0.
  void configure(double max_orientation_error_rad, double max_slip_duration_s);
  void reset() { sliding_since_s_.reset(); }
  // One tick at time t [s]: orientation_error_rad = |log(R_ref⁻¹ R)|, status the estimator's.
  // kNone while the stance holds; an orientation error above the limit is kTrunkNotHeld at once; a
  // slip report (kDegraded) that lasts max_slip_duration_s without a break is kStanceFootSliding.
  HaltReason check(double t, double orientation_error_rad, EstimatorStatus status);

 private:
  double max_orientation_error_rad_ = 0.035;
  double max_slip_duration_s_ = 0.15;
  std::optional<double> sliding_since_s_;  // start of the estimator's current slip report [s]
};

// The scenario distance: how far, horizontally, the CoM reference has gone from where the first
// crawl started, and the one stop it gives at stop_after_distance_m.
class ScenarioDistance {
 public:
  enum class Progress : std::uint8_t {
    kNotStarted,  // no crawl since reset()
    kCounting,    // the first crawl started at origin_xy
    kStopIssued,  // the distance was reached and acted on; still counted
  };

  void reset();
  // The first crawl starts at the CoM reference xy [m]; later crawls keep that origin.
  void start(const Eigen::Vector2d& origin_xy);
  // Every tick, with the CoM reference of the tick.
  void update(const Eigen::Vector2d& p_WC_xy);
  // True once, on the first call with the distance at least stop_after_m (> 0; 0: never).
  bool stop_due(double stop_after_m);

  Progress progress() const { return progress_; }
  double distance_m() const { return distance_m_; }

 private:
  Progress progress_ = Progress::kNotStarted;
  double distance_m_ = 0.0;
  Eigen::Vector2d origin_xy_{Eigen::Vector2d::Zero()};
};

}  // namespace groove::planning
