// ControlSchedule: what the wbc answers each tick with — damping until the inputs are usable, the
// controller every decimation-th tick and after a lost tick, the last command held between — on
// the real controller of HyQ standing.
#include "groove/control/control_schedule.hpp"

#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "groove/model/urdf.hpp"

namespace groove::control {
namespace {

const std::string kUrdf = std::string(GROOVE_SOURCE_DIR) + "/hal/hyq/hyq.urdf";
const std::string kJointMap = std::string(GROOVE_SOURCE_DIR) + "/hal/hyq/hyq_joint_map.yaml";

class ControlScheduleTest : public ::testing::Test {
 protected:
  ControlScheduleTest()
      : model_(model::load_urdf(kUrdf)), controller_(model_, model::load_joint_map(kJointMap), WbcConfig{}) {
    for (const Leg leg : kLegs) {
      const double sign = is_front(leg) ? 1.0 : -1.0;
      hal_.q_rad.segment<3>(joint_index(leg, LegJoint::HAA)) << -0.2, sign * 0.75, -sign * 1.5;
    }
    base_.p_WB = {0.0, 0.0, 0.5957};
    base_.status = EstimatorStatus::kOk;
    reference_.mode = PlannerMode::kStand;
    reference_.stance = {true, true, true, true};
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      reference_.n_W[i] = Eigen::Vector3d::UnitZ();
      reference_.mu[i] = 0.5;
    }
    reference_.p_WC = {0.0, 0.0, 0.55};
  }

  // Answers ticks first..last, the CoM reference moving each tick so that every step differs.
  std::vector<ControlAction> run(ControlSchedule& schedule, std::uint64_t first, std::uint64_t last) {
    std::vector<ControlAction> actions;
    for (std::uint64_t k = first; k <= last; ++k) {
      hal_.tick = k;
      reference_.p_WC.x() = 0.001 * static_cast<double>(k);
      actions.push_back(schedule.answer(hal_, base_, reference_, command_, report_));
      EXPECT_EQ(command_.tick, k);
      EXPECT_EQ(report_.tick, k);
    }
    return actions;
  }

  model::Model model_;
  WholeBodyController controller_;
  HalState hal_;
  BaseState base_;
  PlannerReference reference_;
  JointCommand command_;
  GrfReport report_;
};

constexpr ControlAction S = ControlAction::kStep, H = ControlAction::kHold, D = ControlAction::kDamp;

TEST_F(ControlScheduleTest, DampsUntilTheEstimatorHasConvergedAndThePlannerRuns) {
  ControlSchedule schedule(controller_, {1, 8.0});
  base_.status = EstimatorStatus::kNotConverged;
  EXPECT_EQ(run(schedule, 0, 2), (std::vector<ControlAction>{D, D, D}));
  EXPECT_TRUE(command_.tau_ff_Nm.isZero());
  EXPECT_TRUE(command_.kp_Nm_rad.isZero());
  EXPECT_TRUE((command_.kd_Nm_s_rad.array() == 8.0).all());
  EXPECT_EQ(report_.qp_status, QpStatus::kNotSolved);

  base_.status = EstimatorStatus::kOk;
  reference_.mode = PlannerMode::kIdle;
  EXPECT_EQ(run(schedule, 3, 3), (std::vector<ControlAction>{D}));
  reference_.mode = PlannerMode::kStand;
  EXPECT_EQ(run(schedule, 4, 5), (std::vector<ControlAction>{S, S}));
  EXPECT_EQ(report_.qp_status, QpStatus::kOptimal);
  EXPECT_GT(command_.tau_ff_Nm.norm(), 10.0);  // the legs carry the robot
  EXPECT_EQ(schedule.idle_ticks(), 4u);
  EXPECT_EQ(schedule.controlled_ticks(), 2u);
}

TEST_F(ControlScheduleTest, StepsEveryDecimationThTickAndHoldsTheCommandBetween) {
  ControlSchedule schedule(controller_, {6, 0.0});  // 800 Hz / 6: the paper's 133 Hz
  std::vector<ControlAction> actions;
  JointVector stepped = JointVector::Zero();
  for (std::uint64_t k = 10; k < 22; ++k) {
    const auto one = run(schedule, k, k);
    actions.push_back(one[0]);
    if (one[0] == S) stepped = command_.tau_ff_Nm;
    if (one[0] == H) {
      EXPECT_EQ(command_.tau_ff_Nm, stepped);  // held exactly
    }
  }
  EXPECT_EQ(actions, (std::vector<ControlAction>{S, H, H, H, H, H, S, H, H, H, H, H}));
}

TEST_F(ControlScheduleTest, ALostTickStepsAtOnceAndDampingRestartsTheSchedule) {
  ControlSchedule schedule(controller_, {4, 0.0});
  EXPECT_EQ(run(schedule, 0, 1), (std::vector<ControlAction>{S, H}));
  EXPECT_EQ(run(schedule, 3, 3), (std::vector<ControlAction>{S}));  // tick 2 was lost
  base_.status = EstimatorStatus::kNotConverged;
  EXPECT_EQ(run(schedule, 4, 4), (std::vector<ControlAction>{D}));
  base_.status = EstimatorStatus::kOk;
  EXPECT_EQ(run(schedule, 5, 6), (std::vector<ControlAction>{S, H}));
  schedule.reset();  // a restarted bridge
  EXPECT_EQ(run(schedule, 0, 1), (std::vector<ControlAction>{S, H}));
}

TEST_F(ControlScheduleTest, RejectsDecimationZeroAndBadDamping) {
  EXPECT_THROW(ControlSchedule(controller_, {0, 1.0}), std::invalid_argument);
  EXPECT_THROW(ControlSchedule(controller_, {1, -1.0}), std::invalid_argument);
  EXPECT_THROW(ControlSchedule(controller_, {1, std::numeric_limits<double>::quiet_NaN()}), std::invalid_argument);
}

}  // namespace
}  // namespace groove::control
