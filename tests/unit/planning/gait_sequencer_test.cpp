// The gait sequencer on its own: the leg order forwards and backwards, the gait frame's advance
// once per cycle (bounded step and yaw rate), the progression point, lift-off and touch-down on
// the stance set, the contact window and search end of a swing, and the gait phase.
#include "groove/planning/gait_sequencer.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "groove/model/joint_map.hpp"
#include "groove/model/urdf.hpp"
#include "groove/planning/min_jerk.hpp"
#include "perfect_tracking.hpp"

namespace groove::planning {
namespace {

OperatorCommand crawl(double step_length_m, double yaw_rate_rad_s = 0.0) {
  OperatorCommand c;
  c.action = OperatorAction::kCrawl;
  c.step_length_m = step_length_m;
  c.yaw_rate_rad_s = yaw_rate_rad_s;
  return c;
}

// The legs of one cycle, each step lifted off and touched down.
std::vector<Leg> one_cycle(GaitSequencer& gait, const OperatorCommand& command, double& t) {
  std::vector<Leg> legs;
  for (int j = 0; j < kNumLegs; ++j) {
    legs.push_back(gait.begin_step(command));
    gait.shift();
    gait.lift_off(t, Eigen::Vector3d::Zero());
    t += 1.0;
    gait.touch_down(t);
  }
  return legs;
}

TEST(GaitSequencer, TheTrailingLegOfASideStepsFirstEitherWay) {
  GaitSequencer gait;
  gait.configure(CrawlConfig{});
  EXPECT_FALSE(gait.started());
  gait.begin(Eigen::Vector2d::Zero(), 0.0);
  EXPECT_TRUE(gait.started());
  EXPECT_EQ(gait.phase(), GaitPhase::kShift);
  double t = 0.0;
  EXPECT_EQ(one_cycle(gait, crawl(0.15), t), (std::vector<Leg>{Leg::LH, Leg::LF, Leg::RH, Leg::RF}));
  OperatorCommand backwards = crawl(0.0);
  backwards.forward_speed_m_s = -0.0125;  // × the 8 s cycle: 0.1 m back
  EXPECT_EQ(one_cycle(gait, backwards, t), (std::vector<Leg>{Leg::LF, Leg::LH, Leg::RF, Leg::RH}));
  EXPECT_NEAR(gait.frame().xy.x(), 0.15 - 0.1, 1e-12);
  EXPECT_EQ(gait.steps_completed(), 8u);
}

TEST(GaitSequencer, TheGaitFrameAdvancesOncePerCycleWithinItsBounds) {
  CrawlConfig config;  // cycle 4 × (1 s + 1 s), max step 0.25 m, max yaw rate 0.2 rad/s
  GaitSequencer gait;
  gait.configure(config);
  gait.begin(Eigen::Vector2d(1.0, 2.0), 0.0);
  ASSERT_EQ(gait.begin_step(crawl(0.5, 1.0)), Leg::LH);
  const double yaw_step = 0.2 * 8.0;
  EXPECT_NEAR(gait.next_frame().yaw, yaw_step, 1e-12);
  // The step, bounded to 0.25 m, goes along the cycle's mean heading.
  EXPECT_NEAR((gait.next_frame().xy - Eigen::Vector2d(1.0, 2.0)).norm(), 0.25, 1e-12);
  EXPECT_NEAR(gait.next_frame().xy.x() - 1.0, 0.25 * std::cos(0.5 * yaw_step), 1e-12);
  // The j-th step's CoM target heads for (j + ½)/4 of the way, its trunk for (j + 1)/4 of the yaw.
  const Eigen::Vector2d start = gait.frame().xy;
  const Eigen::Vector2d end = gait.next_frame().xy;
  double t = 0.0;
  for (int j = 0; j < kNumLegs; ++j) {
    if (j > 0) gait.begin_step(crawl(0.5, 1.0));
    EXPECT_NEAR((gait.progression_xy() - (start + (j + 0.5) / 4.0 * (end - start))).norm(), 0.0, 1e-12);
    EXPECT_NEAR(gait.step_yaw(), (j + 1.0) / 4.0 * yaw_step, 1e-12);
    EXPECT_EQ(gait.frame().xy, start) << "the frame moves only at the end of the cycle";
    gait.lift_off(t, Eigen::Vector3d::Zero());
    gait.touch_down(t += 1.0);
  }
  EXPECT_EQ(gait.frame().xy, end);
  EXPECT_EQ(gait.cycle_leg(), 0);
}

TEST(GaitSequencer, LiftOffAndTouchDownMoveTheSwingLegInAndOutOfTheStanceSet) {
  CrawlConfig config;
  config.swing_duration_s = 1.0;
  config.early_contact_fraction = 0.5;
  config.search_depth_m = 0.08;
  config.search_speed_m_s = 0.15;
  GaitSequencer gait;
  gait.configure(config);
  gait.begin(Eigen::Vector2d::Zero(), 0.0);
  const Leg leg = gait.begin_step(crawl(0.15));
  const auto i = static_cast<std::size_t>(index(leg));
  for (const bool s : gait.stance()) EXPECT_TRUE(s);
  SwingPlan plan;
  plan.p_start_W = Eigen::Vector3d(0.0, 0.0, 0.0);
  plan.p_target_W = Eigen::Vector3d(0.15, 0.0, 0.0);
  plan.duration_s = config.swing_duration_s;
  plan.search_depth_m = config.search_depth_m;
  plan.search_duration_s = gait.search_duration_s();
  gait.start_swing(leg, plan, 0.0);
  // The swing starts where the foot is at lift-off.
  const Eigen::Vector3d p_lift(0.003, -0.002, 0.001);
  gait.lift_off(2.0, p_lift);
  EXPECT_EQ(gait.phase(), GaitPhase::kSwing);
  EXPECT_FALSE(gait.stance()[i]);
  EXPECT_LT((gait.swing().sample(0.0).p_W - p_lift).norm(), 1e-12);
  EXPECT_FALSE(gait.contact_counts(2.49)) << "contacts early in the swing are the foot leaving the ground";
  EXPECT_TRUE(gait.contact_counts(2.5));
  const double search_s = kMinJerkPeakRate * 0.08 / 0.15;
  EXPECT_NEAR(gait.search_duration_s(), search_s, 1e-12);
  EXPECT_FALSE(gait.search_over(3.0 + search_s - 1e-6));
  EXPECT_TRUE(gait.search_over(3.0 + search_s + 1e-6));
  gait.touch_down(2.8);
  EXPECT_TRUE(gait.stance()[i]);
  EXPECT_EQ(gait.touch_down_t()[i], 2.8);
  EXPECT_EQ(gait.steps_completed(), 1u);
  EXPECT_EQ(gait.cycle_leg(), 1);
}

TEST(GaitSequencer, GaitPhaseRunsThroughTheCycle) {
  GaitSequencer gait;
  gait.configure(CrawlConfig{});  // a step is 1 s shift + 1 s swing
  gait.begin(Eigen::Vector2d::Zero(), 0.0);
  gait.begin_step(crawl(0.15));
  gait.shift();
  EXPECT_NEAR(gait.gait_phase(10.5, 10.0), 0.25 * 0.25, 1e-12);
  gait.lift_off(11.0, Eigen::Vector3d::Zero());
  EXPECT_NEAR(gait.gait_phase(11.5, 10.0), 0.25 * 0.75, 1e-12);
  EXPECT_LT(gait.gait_phase(30.0, 10.0), 0.25) << "a long search stays in its step";
  gait.touch_down(12.0);
  gait.begin_step(crawl(0.15));
  gait.shift();
  EXPECT_NEAR(gait.gait_phase(12.0, 12.0), 0.25, 1e-12);
}

TEST(GaitSequencer, ContactFromTheProbabilityOrTheForceAlongTheTargetNormal) {
  const model::Model model = model::load_urdf(testing::hyq_urdf());
  const RobotKinematics kinematics(model, model::load_joint_map(testing::hyq_joint_map()));
  CrawlConfig config;
  config.contact_source = ContactSource::kProbability;
  config.contact_probability_threshold = 0.5;
  GaitSequencer gait;
  gait.configure(config);
  BaseState base;
  base.contact_probability = {0.49, 0.5, 0.0, 1.0};
  EXPECT_FALSE(gait.contact(Leg::LF, base, kinematics));
  EXPECT_TRUE(gait.contact(Leg::RF, base, kinematics));
  EXPECT_TRUE(gait.carries_load(Leg::RH, base, kinematics));
  // Joint torques: the kinematics were never updated, so no force estimate is valid.
  config.contact_source = ContactSource::kJointTorque;
  gait.configure(config);
  EXPECT_FALSE(gait.contact(Leg::RH, base, kinematics));
  EXPECT_FALSE(gait.carries_load(Leg::RH, base, kinematics));
}

TEST(GaitSequencer, ResetForgetsTheGait) {
  GaitSequencer gait;
  gait.configure(CrawlConfig{});
  gait.begin(Eigen::Vector2d(1.0, 0.0), 0.3);
  double t = 0.0;
  OperatorCommand backwards = crawl(0.0);
  backwards.forward_speed_m_s = -0.01;
  one_cycle(gait, backwards, t);
  gait.lift(Leg::RF);
  gait.reset();
  EXPECT_FALSE(gait.started());
  EXPECT_EQ(gait.steps_completed(), 0u);
  EXPECT_EQ(gait.order(), kCrawlOrder);
  for (const bool s : gait.stance()) EXPECT_TRUE(s);
  for (const double td : gait.touch_down_t()) EXPECT_TRUE(std::isinf(td) && td < 0.0);
}

}  // namespace
}  // namespace groove::planning
