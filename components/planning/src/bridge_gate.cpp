#include "groove/planning/bridge_gate.hpp"

namespace groove::planning {

BridgeGate::CommandDecision BridgeGate::on_command(const OperatorCommand& command) {
  const bool moves = command.action == OperatorAction::kStand || command.action == OperatorAction::kCrawl;
  if (heard_ && !active_ && moves) {
    held_ = command;
    return CommandDecision::kHold;
  }
  held_.reset();  // a stop or sit-down cancels what was waiting
  return CommandDecision::kSubmit;
}

BridgeGate::StatusActions BridgeGate::on_status(HalMode mode, bool planner_idle) {
  const bool active = mode == HalMode::kActive;
  heard_ = true;
  StatusActions actions;
  actions.abandon_plan = active_ && !active && !planner_idle;
  active_ = active;
  if (active && held_) {
    actions.release = held_;
    held_.reset();
  }
  return actions;
}

}  // namespace groove::planning
