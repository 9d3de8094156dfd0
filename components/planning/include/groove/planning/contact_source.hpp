#pragma once
// Which signal tells the planner that a swing foot has touched down, from the parameter
// `touch_down.contact_source` and where the base state comes from: "auto" picks the joint torques
// behind the estimator — whose contact probability follows the planner's own schedule, so a swing
// foot would never report its touch-down — and the contact probability behind the simulator's
// ground truth, whose contact flags are the plant's.

#include <string_view>

#include "groove/planning/crawl_planner.hpp"
#include "groove/types/state.hpp"

namespace groove::planning {

struct ContactSourceChoice {
  ContactSource source = ContactSource::kProbability;
  // "probability" behind the estimator: the swing foot may never report its touch-down.
  bool blind_to_touch_down = false;
};

// `setting`: "auto", "probability" or "joint_torque"; anything else throws std::invalid_argument.
ContactSourceChoice choose_contact_source(std::string_view setting, StateSource state_source);

}  // namespace groove::planning
