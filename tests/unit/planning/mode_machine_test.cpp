// The mode machine on its own: the command table in every mode (and its sub-states), what a halt
// does with a foot in the air, the sit-down's end, the safe-stop watch and the scenario distance.
#include "groove/planning/mode_machine.hpp"

#include <array>

#include <gtest/gtest.h>

namespace groove::planning {
namespace {

OperatorCommand command(OperatorAction action) {
  OperatorCommand c;
  c.action = action;
  return c;
}

// A machine driven into `state` the way the planner gets there.
ModeMachine in(ModeState state) {
  ModeMachine m;
  m.reset();
  const auto crawling = [&] {
    m.submit(command(OperatorAction::kCrawl));
    m.rise();
    m.stand();
    m.crawl();
  };
  switch (state) {
    case ModeState::kIdle: break;
    case ModeState::kPuttingFootDown: m.submit(command(OperatorAction::kStand)); m.put_foot_down(); break;
    case ModeState::kRising: m.submit(command(OperatorAction::kStand)); m.rise(); break;
    case ModeState::kStand: m.submit(command(OperatorAction::kStand)); m.rise(); m.stand(); break;
    case ModeState::kCrawl: crawling(); break;
    case ModeState::kStopping:
      crawling();
      m.submit(command(OperatorAction::kStop));
      m.keep_crawling(false);
      break;
    case ModeState::kSitDown:
      m.submit(command(OperatorAction::kStand));
      m.rise();
      m.stand();
      m.submit(command(OperatorAction::kSitDown));
      m.sit_down();
      break;
    case ModeState::kHalted:
    case ModeState::kLanding:
    case ModeState::kFootHeld:
      crawling();
      m.halt(state == ModeState::kLanding ? HaltReason::kTrunkNotHeld : HaltReason::kTouchDownNotFound,
             state != ModeState::kHalted);
      break;
  }
  EXPECT_EQ(m.state(), state);
  return m;
}

TEST(ModeMachine, EachSubStateIsItsPlannerMode) {
  EXPECT_EQ(mode_of(ModeState::kPuttingFootDown), PlannerMode::kStandUp);
  EXPECT_EQ(mode_of(ModeState::kRising), PlannerMode::kStandUp);
  EXPECT_EQ(mode_of(ModeState::kLanding), PlannerMode::kHalted);
  EXPECT_EQ(mode_of(ModeState::kFootHeld), PlannerMode::kHalted);
  EXPECT_EQ(mode_of(ModeState::kHalted), PlannerMode::kHalted);
  EXPECT_EQ(mode_of(ModeState::kStopping), PlannerMode::kStopping);
}

// The table of mode_machine.hpp, once per sub-state: a sub-state answers like its mode. In
// kStandUp and kStopping no crawl is pending here (stand and stop have nothing to change).
TEST(ModeMachine, CommandTableOfEverySubState) {
  constexpr auto A = CommandStatus::kAccepted;
  constexpr auto I = CommandStatus::kIgnored;
  constexpr auto R = CommandStatus::kRejected;
  struct Row {
    ModeState state;
    std::array<CommandStatus, 4> answers;  // stand, crawl, stop, sit down
  };
  const Row rows[] = {
      {ModeState::kIdle, {A, A, I, I}},     {ModeState::kPuttingFootDown, {I, A, I, R}},
      {ModeState::kRising, {I, A, I, R}},   {ModeState::kStand, {I, A, I, A}},
      {ModeState::kCrawl, {A, A, A, R}},    {ModeState::kStopping, {I, A, I, R}},
      {ModeState::kSitDown, {R, R, I, I}},  {ModeState::kHalted, {R, R, R, R}},
      {ModeState::kLanding, {R, R, R, R}},  {ModeState::kFootHeld, {R, R, R, R}},
  };
  const OperatorAction actions[] = {OperatorAction::kStand, OperatorAction::kCrawl, OperatorAction::kStop,
                                    OperatorAction::kSitDown};
  for (const Row& row : rows) {
    for (std::size_t a = 0; a < 4; ++a) {
      ModeMachine m = in(row.state);
      EXPECT_EQ(m.submit(command(actions[a])), row.answers[a])
          << to_string(mode_of(row.state)) << " (sub-state " << static_cast<int>(row.state) << "), command " << a;
    }
  }
}

TEST(ModeMachine, StandOrStopCancelsAPendingCrawl) {
  ModeMachine rising = in(ModeState::kRising);
  ASSERT_EQ(rising.submit(command(OperatorAction::kCrawl)), CommandStatus::kAccepted);
  EXPECT_EQ(rising.submit(command(OperatorAction::kStand)), CommandStatus::kAccepted);
  EXPECT_EQ(rising.goal(), Goal::kStand);

  ModeMachine idle;
  idle.reset();
  ASSERT_EQ(idle.submit(command(OperatorAction::kCrawl)), CommandStatus::kAccepted);
  EXPECT_TRUE(idle.wants_to_stand_up());
  EXPECT_EQ(idle.submit(command(OperatorAction::kStop)), CommandStatus::kAccepted);
  EXPECT_EQ(idle.goal(), Goal::kNone);  // stop in kIdle forgets the goal
  EXPECT_FALSE(idle.wants_to_stand_up());
}

TEST(ModeMachine, TheLatestCrawlCommandIsKept) {
  ModeMachine m = in(ModeState::kCrawl);
  OperatorCommand faster = command(OperatorAction::kCrawl);
  faster.step_length_m = 0.12;
  faster.yaw_rate_rad_s = -0.1;
  EXPECT_EQ(m.submit(faster), CommandStatus::kAccepted);
  EXPECT_EQ(m.crawl_command().step_length_m, 0.12);
  EXPECT_EQ(m.crawl_command().yaw_rate_rad_s, -0.1);
}

TEST(ModeMachine, AHaltLandsHoldsOrFreezesTheFootInTheAir) {
  struct Case {
    ModeState from;
    HaltReason reason;
    bool foot_in_air;
    ModeState expected;
  };
  const Case cases[] = {
      {ModeState::kCrawl, HaltReason::kTrunkNotHeld, true, ModeState::kLanding},
      {ModeState::kStopping, HaltReason::kStanceFootSliding, true, ModeState::kLanding},
      {ModeState::kCrawl, HaltReason::kTouchDownNotFound, true, ModeState::kFootHeld},
      {ModeState::kCrawl, HaltReason::kStateLost, true, ModeState::kFootHeld},
      {ModeState::kCrawl, HaltReason::kTrunkNotHeld, false, ModeState::kHalted},
      {ModeState::kCrawl, HaltReason::kSupportTooSmall, false, ModeState::kHalted},
      {ModeState::kPuttingFootDown, HaltReason::kTouchDownNotFound, true, ModeState::kFootHeld},
      // No base state: nothing can tell the foot's contact, it goes on down its search.
      {ModeState::kPuttingFootDown, HaltReason::kStateLost, true, ModeState::kHalted},
      {ModeState::kSitDown, HaltReason::kStateLost, false, ModeState::kHalted},
  };
  for (const Case& c : cases) {
    ModeMachine m = in(c.from);
    EXPECT_TRUE(m.controlled());
    EXPECT_EQ(m.halt(c.reason, c.foot_in_air), c.expected) << to_string(c.reason);
    EXPECT_EQ(m.state(), c.expected);
    EXPECT_EQ(m.mode(), PlannerMode::kHalted);
    EXPECT_EQ(m.halt_reason(), c.reason);
    EXPECT_FALSE(m.controlled());
  }
  ModeMachine landed = in(ModeState::kLanding);
  landed.landed();
  EXPECT_EQ(landed.state(), ModeState::kHalted);
  EXPECT_EQ(landed.halt_reason(), HaltReason::kTrunkNotHeld);
  ModeMachine missed = in(ModeState::kLanding);
  missed.landing_failed();
  EXPECT_EQ(missed.state(), ModeState::kFootHeld);
  missed.reset();
  EXPECT_EQ(missed.state(), ModeState::kIdle);
  EXPECT_EQ(missed.halt_reason(), HaltReason::kNone);
}

TEST(ModeMachine, ScenarioDistanceStopsTheCrawlLikeAStand) {
  ModeMachine m = in(ModeState::kCrawl);
  m.keep_crawling(false);
  EXPECT_EQ(m.state(), ModeState::kCrawl);
  m.keep_crawling(true);
  EXPECT_EQ(m.state(), ModeState::kStopping);
  EXPECT_EQ(m.goal(), Goal::kStand);
}

TEST(ModeMachine, SitDownEndsInIdleWithNoGoal) {
  ModeMachine m = in(ModeState::kSitDown);
  m.sat_down();
  EXPECT_EQ(m.state(), ModeState::kIdle);
  EXPECT_EQ(m.goal(), Goal::kNone);
  EXPECT_FALSE(m.wants_to_stand_up());
}

TEST(StanceWatch, OrientationAtOnceSlipOnlyWhenItLasts) {
  StanceWatch watch;
  watch.configure(0.035, 0.15);
  EXPECT_EQ(watch.check(0.0, 0.034, EstimatorStatus::kOk), HaltReason::kNone);
  EXPECT_EQ(watch.check(0.0, 0.036, EstimatorStatus::kOk), HaltReason::kTrunkNotHeld);
  // Slip reports of 0.1 s with a break between them never add up.
  for (int burst = 0; burst < 3; ++burst) {
    const double t0 = burst * 0.2;
    for (double t = t0; t < t0 + 0.1; t += 0.01) {
      EXPECT_EQ(watch.check(t, 0.0, EstimatorStatus::kDegraded), HaltReason::kNone);
    }
    EXPECT_EQ(watch.check(t0 + 0.1, 0.0, EstimatorStatus::kOk), HaltReason::kNone);
  }
  EXPECT_EQ(watch.check(1.0, 0.0, EstimatorStatus::kDegraded), HaltReason::kNone);
  EXPECT_EQ(watch.check(1.149, 0.0, EstimatorStatus::kDegraded), HaltReason::kNone);
  EXPECT_EQ(watch.check(1.2, 0.0, EstimatorStatus::kDegraded), HaltReason::kStanceFootSliding);
}

TEST(ScenarioDistance, CountsFromTheFirstCrawlAndStopsOnce) {
  ScenarioDistance d;
  d.reset();
  d.update(Eigen::Vector2d(5.0, 0.0));  // before any crawl: nothing counts
  EXPECT_EQ(d.distance_m(), 0.0);
  EXPECT_FALSE(d.stop_due(0.3));
  d.start(Eigen::Vector2d(1.0, 0.0));
  d.start(Eigen::Vector2d(9.0, 0.0));  // a later crawl keeps the first origin
  d.update(Eigen::Vector2d(1.2, 0.0));
  EXPECT_FALSE(d.stop_due(0.3));
  d.update(Eigen::Vector2d(1.0, 0.3));
  d.update(Eigen::Vector2d(1.1, 0.0));  // the sway back does not count
  EXPECT_DOUBLE_EQ(d.distance_m(), 0.3);
  EXPECT_FALSE(d.stop_due(0.0));  // 0: never
  EXPECT_TRUE(d.stop_due(0.3));
  EXPECT_FALSE(d.stop_due(0.3));
  EXPECT_EQ(d.progress(), ScenarioDistance::Progress::kStopIssued);
}

}  // namespace
}  // namespace groove::planning
