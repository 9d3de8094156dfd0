#include "groove/control/control_schedule.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace groove::control {

ControlSchedule::ControlSchedule(WholeBodyController& controller, const ControlScheduleConfig& config)
    : controller_(controller), config_(config), ticks_since_step_(config.decimation) {
  if (config.decimation < 1) throw std::invalid_argument("ControlScheduleConfig.decimation: 0 must be >= 1");
  if (!(config.idle_damping_Nm_s_rad >= 0.0) || !std::isfinite(config.idle_damping_Nm_s_rad)) {
    throw std::invalid_argument("ControlScheduleConfig.idle_damping_Nm_s_rad: " +
                                std::to_string(config.idle_damping_Nm_s_rad) + " must be finite and >= 0");
  }
}

ControlAction ControlSchedule::answer(const HalState& hal, const BaseState& base, const PlannerReference& reference,
                                      JointCommand& command, GrfReport& report) {
  ControlAction action = ControlAction::kHold;
  if (!usable(base, reference)) {
    command = JointCommand{};
    command.kd_Nm_s_rad.setConstant(config_.idle_damping_Nm_s_rad);
    report = GrfReport{};
    controller_.reset();
    ticks_since_step_ = config_.decimation;
    ++idle_;
    action = ControlAction::kDamp;
  } else {
    if (ticks_since_step_ >= config_.decimation || command.tick + 1 < hal.tick) {
      controller_.step(hal, base, reference, command, report);
      ticks_since_step_ = 0;
      action = ControlAction::kStep;
    }
    ++ticks_since_step_;
    ++controlled_;
  }
  command.tick = hal.tick;
  report.tick = hal.tick;
  return action;
}

void ControlSchedule::reset() {
  controller_.reset();
  ticks_since_step_ = config_.decimation;
}

}  // namespace groove::control
