#pragma once
// The planner's side of the bridge's mode, decided without DDS: an operator command that moves the
// robot (stand, crawl) waits until the bridge is active — a plan started while the joints are
// damped would run ahead of a robot that does not follow it — and a plan is left (the planner goes
// idle) when the bridge leaves active (a watchdog trip, an e-stop, a fault), so that a
// re-activation starts from where the robot is, not from where the old plan had got to.
//
// @system BridgeGate
//   inputs   operator/command samples; hal/status modes
//   outputs  per command: submit now or hold; per status: abandon the plan, release the held command
//   state    whether a hal/status was heard, whether the bridge is active, the held command (the
//            newest one: a later command replaces it)
// Before any hal/status is heard (a planner without a bridge, or started before it) commands pass at
// once: the gate only holds what it knows the bridge cannot follow.

#include <optional>

#include "groove/types/hal.hpp"
#include "groove/types/state.hpp"

namespace groove::planning {

class BridgeGate {
 public:
  enum class CommandDecision { kSubmit, kHold };
  struct StatusActions {
    bool abandon_plan = false;                // the bridge left active while the planner was not idle
    std::optional<OperatorCommand> release;   // the held command: submit it now
  };

  CommandDecision on_command(const OperatorCommand& command);
  StatusActions on_status(HalMode mode, bool planner_idle);

  bool bridge_active() const { return active_; }
  const std::optional<OperatorCommand>& held() const { return held_; }

 private:
  bool heard_ = false;
  bool active_ = false;
  std::optional<OperatorCommand> held_;
};

}  // namespace groove::planning
