// choose_contact_source: "auto" is joint torques behind the estimator and the contact probability
// behind ground truth; an explicit choice is kept, and flagged where it cannot see a touch-down.
#include "groove/planning/contact_source.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace groove::planning {
namespace {

TEST(ContactSource, AutoFollowsTheStateSource) {
  EXPECT_EQ(choose_contact_source("auto", StateSource::kEstimator).source, ContactSource::kJointTorque);
  EXPECT_EQ(choose_contact_source("auto", StateSource::kGroundTruth).source, ContactSource::kProbability);
  EXPECT_FALSE(choose_contact_source("auto", StateSource::kGroundTruth).blind_to_touch_down);
}

TEST(ContactSource, AnExplicitChoiceIsKeptAndProbabilityBehindTheEstimatorIsFlagged) {
  EXPECT_EQ(choose_contact_source("joint_torque", StateSource::kGroundTruth).source, ContactSource::kJointTorque);
  const auto blind = choose_contact_source("probability", StateSource::kEstimator);
  EXPECT_EQ(blind.source, ContactSource::kProbability);
  EXPECT_TRUE(blind.blind_to_touch_down);
  EXPECT_THROW(choose_contact_source("force", StateSource::kEstimator), std::invalid_argument);
}

}  // namespace
}  // namespace groove::planning
