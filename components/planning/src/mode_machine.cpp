#include "groove/planning/mode_machine.hpp"

#include <algorithm>

namespace groove::planning {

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

PlannerMode mode_of(ModeState state) {
  switch (state) {
    case ModeState::kIdle: return PlannerMode::kIdle;
    case ModeState::kPuttingFootDown:
    case ModeState::kRising: return PlannerMode::kStandUp;
    case ModeState::kStand: return PlannerMode::kStand;
    case ModeState::kCrawl: return PlannerMode::kCrawl;
    case ModeState::kStopping: return PlannerMode::kStopping;
    case ModeState::kSitDown: return PlannerMode::kSitDown;
    case ModeState::kHalted:
    case ModeState::kLanding:
    case ModeState::kFootHeld: return PlannerMode::kHalted;
  }
  return PlannerMode::kHalted;
}

void ModeMachine::reset() {
  state_ = ModeState::kIdle;
  halt_reason_ = HaltReason::kNone;
  goal_ = Goal::kNone;
  crawl_command_ = OperatorCommand{};
}

bool ModeMachine::wants_to_stand_up() const {
  return state_ == ModeState::kIdle && (goal_ == Goal::kStand || goal_ == Goal::kCrawl);
}

CommandStatus ModeMachine::submit(const OperatorCommand& command) {
  const PlannerMode mode = this->mode();
  if (mode == PlannerMode::kHalted) return CommandStatus::kRejected;
  const bool crawl_pending = goal_ == Goal::kCrawl && mode != PlannerMode::kCrawl;
  switch (command.action) {
    case OperatorAction::kStand:
      if (mode == PlannerMode::kSitDown) return CommandStatus::kRejected;
      if (mode == PlannerMode::kIdle || mode == PlannerMode::kCrawl || crawl_pending) {
        const bool changes = goal_ != Goal::kStand;
        goal_ = Goal::kStand;
        return changes ? CommandStatus::kAccepted : CommandStatus::kIgnored;
      }
      return CommandStatus::kIgnored;
    case OperatorAction::kCrawl:
      if (mode == PlannerMode::kSitDown) return CommandStatus::kRejected;
      goal_ = Goal::kCrawl;
      crawl_command_ = command;
      return CommandStatus::kAccepted;
    case OperatorAction::kStop:
      if (mode == PlannerMode::kCrawl || crawl_pending) {
        goal_ = mode == PlannerMode::kIdle ? Goal::kNone : Goal::kStand;
        return CommandStatus::kAccepted;
      }
      if (mode == PlannerMode::kIdle) goal_ = Goal::kNone;
      return CommandStatus::kIgnored;
    case OperatorAction::kSitDown:
      if (mode == PlannerMode::kIdle || mode == PlannerMode::kSitDown) return CommandStatus::kIgnored;
      if (mode != PlannerMode::kStand) return CommandStatus::kRejected;
      goal_ = Goal::kSitDown;
      return CommandStatus::kAccepted;
  }
  return CommandStatus::kRejected;
}

void ModeMachine::sat_down() {
  state_ = ModeState::kIdle;
  goal_ = Goal::kNone;
}

void ModeMachine::keep_crawling(bool scenario_distance_reached) {
  if (scenario_distance_reached) goal_ = Goal::kStand;
  if (goal_ != Goal::kCrawl) state_ = ModeState::kStopping;
}

ModeState ModeMachine::halt(HaltReason reason, bool foot_in_air) {
  const bool in_gait = state_ == ModeState::kCrawl || state_ == ModeState::kStopping;
  const bool safe_stop = reason == HaltReason::kTrunkNotHeld || reason == HaltReason::kStanceFootSliding;
  ModeState next = ModeState::kHalted;
  if (foot_in_air && in_gait) {
    next = safe_stop ? ModeState::kLanding : ModeState::kFootHeld;
  } else if (foot_in_air && state_ == ModeState::kPuttingFootDown && reason == HaltReason::kTouchDownNotFound) {
    next = ModeState::kFootHeld;
  }
  state_ = next;
  halt_reason_ = reason;
  return next;
}

void StanceWatch::configure(double max_orientation_error_rad, double max_slip_duration_s) {
  max_orientation_error_rad_ = max_orientation_error_rad;
  max_slip_duration_s_ = max_slip_duration_s;
  sliding_since_s_.reset();
}

HaltReason StanceWatch::check(double t, double orientation_error_rad, EstimatorStatus status) {
  if (orientation_error_rad > max_orientation_error_rad_) return HaltReason::kTrunkNotHeld;
  if (status != EstimatorStatus::kDegraded) {
    sliding_since_s_.reset();
    return HaltReason::kNone;
  }
  if (!sliding_since_s_) sliding_since_s_ = t;
  if (t - *sliding_since_s_ >= max_slip_duration_s_) return HaltReason::kStanceFootSliding;
  return HaltReason::kNone;
}

void ScenarioDistance::reset() {
  progress_ = Progress::kNotStarted;
  distance_m_ = 0.0;
  origin_xy_.setZero();
}

void ScenarioDistance::start(const Eigen::Vector2d& origin_xy) {
  if (progress_ != Progress::kNotStarted) return;
  progress_ = Progress::kCounting;
  origin_xy_ = origin_xy;
}

void ScenarioDistance::update(const Eigen::Vector2d& p_WC_xy) {
  if (progress_ != Progress::kNotStarted) distance_m_ = std::max(distance_m_, (p_WC_xy - origin_xy_).norm());
}

bool ScenarioDistance::stop_due(double stop_after_m) {
  if (!(stop_after_m > 0.0) || progress_ != Progress::kCounting || distance_m_ < stop_after_m) return false;
  progress_ = Progress::kStopIssued;
  return true;
}

}  // namespace groove::planning
