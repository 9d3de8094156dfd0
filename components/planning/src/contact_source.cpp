#include "groove/planning/contact_source.hpp"

#include <stdexcept>
#include <string>

namespace groove::planning {

ContactSourceChoice choose_contact_source(std::string_view setting, StateSource state_source) {
  const bool estimator = state_source == StateSource::kEstimator;
  ContactSourceChoice choice;
  if (setting == "joint_torque" || (setting == "auto" && estimator)) {
    choice.source = ContactSource::kJointTorque;
  } else if (setting == "probability" || setting == "auto") {
    choice.source = ContactSource::kProbability;
    choice.blind_to_touch_down = estimator;
  } else {
    throw std::invalid_argument("touch_down.contact_source: '" + std::string(setting) +
                                "' must be auto, probability or joint_torque");
  }
  return choice;
}

}  // namespace groove::planning
