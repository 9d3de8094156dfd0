#pragma once
// Names of the planner's and the HAL's modes, as logs, reports and summaries print them.

#include "groove/types/hal.hpp"
#include "groove/types/state.hpp"

namespace groove {

constexpr const char* to_string(PlannerMode mode) {
  switch (mode) {
    case PlannerMode::kIdle: return "idle";
    case PlannerMode::kStandUp: return "stand-up";
    case PlannerMode::kStand: return "stand";
    case PlannerMode::kCrawl: return "crawl";
    case PlannerMode::kStopping: return "stopping";
    case PlannerMode::kSitDown: return "sit-down";
    case PlannerMode::kHalted: return "halted";
  }
  return "unknown";
}

constexpr const char* to_string(HalMode mode) {
  switch (mode) {
    case HalMode::kIdle: return "idle";
    case HalMode::kActive: return "active";
    case HalMode::kDamping: return "damping";
    case HalMode::kEStop: return "e-stop";
    case HalMode::kFault: return "fault";
  }
  return "?";
}

}  // namespace groove
