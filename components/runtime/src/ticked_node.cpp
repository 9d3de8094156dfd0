#include "groove/runtime/ticked_node.hpp"

#include "groove/runtime/command_line.hpp"
#include "groove/runtime/topics.hpp"

namespace groove::runtime {

BaseStatePort::BaseStatePort(Participant& participant, StateSource source) {
  if (source == StateSource::kEstimator) {
    estimate_.emplace(participant, topics::kEstimatorState);
  } else {
    truth_.emplace(participant, topics::kGroundTruth, &base_state_from_ground_truth);
  }
}

std::string_view BaseStatePort::topic(StateSource source) {
  return source == StateSource::kEstimator ? topics::kEstimatorState.name : topics::kGroundTruth.name;
}

StateSource parse_state_source(const std::optional<std::string>& option) {
  const std::string source = option.value_or("estimator");
  if (source == "estimator") return StateSource::kEstimator;
  if (source == "ground-truth") return StateSource::kGroundTruth;
  throw UsageError("--state-source must be 'estimator' or 'ground-truth'");
}

}  // namespace groove::runtime
