#pragma once
// What the whole-body controller answers each HAL tick with, decided without DDS: the policy the
// wbc's shell applies to the inputs of tick k before and around WholeBodyController::step.
//
// @system ControlSchedule (one answer per HAL tick)
//   inputs   HalState, BaseState, PlannerReference of tick k (the shell's synchronised inputs)
//   outputs  JointCommand and GrfReport of tick k (both carry tick k)
//   state    ticks since the controller last stepped; counts of controlled and idle ticks
//   params   decimation (the controller steps every decimation-th tick: 800 Hz / 6 = 133 Hz is the
//            paper's set-up), idle_damping_Nm_s_rad
//
// Per tick:
// - inputs not usable (the estimator has not converged, or the planner is idle): a damping
//   command — no torque, kd = idle_damping on every joint — an empty report, and the controller
//   is reset (its warm start and fallback forces belong to the motion that ended); the next
//   usable tick steps the controller at once.
// - usable: the controller steps on every decimation-th tick and on the tick after a lost one (a
//   held command answers one tick only); on the ticks between, the last command and report are
//   held (the bridge's joint loop still runs every tick).

#include <cstdint>

#include "groove/control/whole_body_controller.hpp"
#include "groove/types/hal.hpp"
#include "groove/types/state.hpp"

namespace groove::control {

struct ControlScheduleConfig {
  std::uint64_t decimation = 1;        // ≥ 1
  double idle_damping_Nm_s_rad = 0.0;  // ≥ 0
};

enum class ControlAction : std::uint8_t {
  kDamp,  // inputs not usable: damping command
  kStep,  // the controller computed this tick's command
  kHold,  // a decimated tick: the last command held
};

class ControlSchedule {
 public:
  // Throws std::invalid_argument naming the field for decimation 0 or a negative/NaN damping.
  ControlSchedule(WholeBodyController& controller, const ControlScheduleConfig& config);

  // Writes the command and report of hal.tick. Allocation-free.
  ControlAction answer(const HalState& hal, const BaseState& base, const PlannerReference& reference,
                       JointCommand& command, GrfReport& report);
  // A new time base (the bridge restarted): the controller is reset and the next usable tick steps.
  void reset();

  std::uint64_t controlled_ticks() const { return controlled_; }
  std::uint64_t idle_ticks() const { return idle_; }

  // The estimator has converged and the planner runs: the controller has what it needs.
  static bool usable(const BaseState& base, const PlannerReference& reference) {
    return base.status != EstimatorStatus::kNotConverged && reference.mode != PlannerMode::kIdle;
  }

 private:
  WholeBodyController& controller_;
  ControlScheduleConfig config_;
  std::uint64_t ticks_since_step_;
  std::uint64_t controlled_ = 0, idle_ = 0;
};

}  // namespace groove::control
