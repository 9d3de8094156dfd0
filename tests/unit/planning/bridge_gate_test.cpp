// BridgeGate: operator commands wait for an active bridge, a plan is left when the bridge leaves
// active, and nothing is held before the bridge has been heard.
#include "groove/planning/bridge_gate.hpp"

#include <gtest/gtest.h>

namespace groove::planning {
namespace {

OperatorCommand command(OperatorAction action, double step_m = 0.0) {
  OperatorCommand c;
  c.action = action;
  c.step_length_m = step_m;
  return c;
}

using Decision = BridgeGate::CommandDecision;

TEST(BridgeGate, WithoutABridgeHeardEveryCommandPassesAtOnce) {
  BridgeGate gate;
  EXPECT_EQ(gate.on_command(command(OperatorAction::kCrawl)), Decision::kSubmit);
  EXPECT_FALSE(gate.held());
}

TEST(BridgeGate, AMovingCommandWaitsForActivationAndTheNewestOneIsReleased) {
  BridgeGate gate;
  EXPECT_FALSE(gate.on_status(HalMode::kIdle, true).release);
  EXPECT_EQ(gate.on_command(command(OperatorAction::kStand)), Decision::kHold);
  EXPECT_EQ(gate.on_command(command(OperatorAction::kCrawl, 0.12)), Decision::kHold);
  EXPECT_FALSE(gate.on_status(HalMode::kDamping, true).release);
  const auto actions = gate.on_status(HalMode::kActive, true);
  ASSERT_TRUE(actions.release);
  EXPECT_EQ(actions.release->action, OperatorAction::kCrawl);
  EXPECT_EQ(actions.release->step_length_m, 0.12);
  EXPECT_FALSE(actions.abandon_plan);
  EXPECT_FALSE(gate.on_status(HalMode::kActive, false).release);  // released once
  EXPECT_EQ(gate.on_command(command(OperatorAction::kStand)), Decision::kSubmit);  // active: at once
}

TEST(BridgeGate, StopAndSitDownPassAndCancelTheHeldCommand) {
  BridgeGate gate;
  gate.on_status(HalMode::kIdle, true);
  EXPECT_EQ(gate.on_command(command(OperatorAction::kCrawl)), Decision::kHold);
  EXPECT_EQ(gate.on_command(command(OperatorAction::kStop)), Decision::kSubmit);
  EXPECT_FALSE(gate.held());
  EXPECT_FALSE(gate.on_status(HalMode::kActive, true).release);
  EXPECT_EQ(gate.on_command(command(OperatorAction::kSitDown)), Decision::kSubmit);
}

TEST(BridgeGate, LeavingActiveAbandonsARunningPlanOnlyOnce) {
  BridgeGate gate;
  gate.on_status(HalMode::kActive, true);
  EXPECT_FALSE(gate.on_status(HalMode::kActive, false).abandon_plan);
  EXPECT_TRUE(gate.on_status(HalMode::kDamping, false).abandon_plan);
  EXPECT_FALSE(gate.on_status(HalMode::kDamping, false).abandon_plan);  // already left
  gate.on_status(HalMode::kActive, true);
  EXPECT_FALSE(gate.on_status(HalMode::kEStop, true).abandon_plan);     // nothing to leave: idle
  EXPECT_FALSE(gate.bridge_active());
}

}  // namespace
}  // namespace groove::planning
