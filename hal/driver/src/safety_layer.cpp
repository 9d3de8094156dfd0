#include "groove/driver/safety_layer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace groove::driver {

namespace {

// "SafetyConfig.field[4] (RF HFE) = value: requirement" (joint order of robot.hpp); joint < 0:
// a scalar field.
[[noreturn]] void reject_field(std::string_view field, int joint, double value,
                               std::string_view requirement) {
  std::ostringstream msg;
  msg << "SafetyConfig." << field;
  if (joint >= 0) {
    msg << "[" << joint << "] (" << kLegNames[static_cast<std::size_t>(joint / kJointsPerLeg)] << " "
        << kLegJointNames[static_cast<std::size_t>(joint % kJointsPerLeg)] << ")";
  }
  msg << " = " << value << ": " << requirement;
  throw std::invalid_argument(msg.str());
}

void require_positive(std::string_view field, const JointVector& v) {
  for (int j = 0; j < kNumJoints; ++j) {
    if (!(v[j] > 0.0) || !std::isfinite(v[j])) reject_field(field, j, v[j], "must be finite and > 0");
  }
}

void require_non_negative(std::string_view field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    reject_field(field, -1, value, "must be finite and >= 0");
  }
}

void require_within(std::string_view field, const JointVector& v, double min, double max,
                    std::string_view requirement) {
  for (int j = 0; j < kNumJoints; ++j) {
    if (!(v[j] >= min && v[j] <= max)) reject_field(field, j, v[j], requirement);
  }
}

bool all_finite(const JointVector& v) { return v.allFinite(); }

}  // namespace

void SafetyConfig::validate() const {
  require_positive("tau_max_Nm", tau_max_Nm);
  for (int j = 0; j < kNumJoints; ++j) {
    if (!std::isfinite(q_min_rad[j])) reject_field("q_min_rad", j, q_min_rad[j], "must be finite");
    if (!std::isfinite(q_max_rad[j]) || !(q_max_rad[j] > q_min_rad[j])) {
      reject_field("q_max_rad", j, q_max_rad[j], "must be finite and > q_min_rad");
    }
  }
  require_positive("qd_max_rad_s", qd_max_rad_s);
  require_non_negative("soft_limit_margin_rad", soft_limit_margin_rad);
  for (int j = 0; j < kNumJoints; ++j) {
    if (!(2.0 * soft_limit_margin_rad < q_max_rad[j] - q_min_rad[j])) {
      reject_field("soft_limit_margin_rad", j, soft_limit_margin_rad,
                   "must be less than half of the joint's range q_max_rad - q_min_rad");
    }
  }
  require_non_negative("soft_limit_stiffness_Nm_rad", soft_limit_stiffness_Nm_rad);
  require_non_negative("soft_limit_damping_Nm_s_rad", soft_limit_damping_Nm_s_rad);
  require_non_negative("kp_max_Nm_rad", kp_max_Nm_rad);
  require_non_negative("kd_max_Nm_s_rad", kd_max_Nm_s_rad);
  if (!(damping_Nm_s_rad > 0.0) || !std::isfinite(damping_Nm_s_rad)) {
    reject_field("damping_Nm_s_rad", -1, damping_Nm_s_rad, "must be finite and > 0");
  }
  if (watchdog_ticks < 1) reject_field("watchdog_ticks", -1, watchdog_ticks, "must be >= 1");
  if (command_window_ticks < 1 || command_window_ticks > kMaxCommandWindowTicks) {
    reject_field("command_window_ticks", -1, command_window_ticks,
                 "must be >= 1 and <= " + std::to_string(kMaxCommandWindowTicks));
  }
  if (min_commands_in_window < 1 || min_commands_in_window > command_window_ticks) {
    reject_field("min_commands_in_window", -1, min_commands_in_window,
                 "must be >= 1 and <= command_window_ticks (" + std::to_string(command_window_ticks) + ")");
  }
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    reject_field("period_s", -1, period_s, "must be finite and > 0");
  }
  for (int j = 0; j < kNumJoints; ++j) {
    const double range = q_max_rad[j] - q_min_rad[j];
    if (!(std::abs(lowering_fold_rad[j]) <= range)) {
      reject_field("lowering_fold_rad", j, lowering_fold_rad[j],
                   "must be finite and at most the joint's range q_max_rad - q_min_rad (" + std::to_string(range) + ")");
    }
  }
  require_within("lowering_kp_Nm_rad", lowering_kp_Nm_rad, std::numeric_limits<double>::min(), kp_max_Nm_rad,
                 "must be > 0 and <= kp_max_Nm_rad (" + std::to_string(kp_max_Nm_rad) + ")");
  require_within("lowering_kd_Nm_s_rad", lowering_kd_Nm_s_rad, 0.0, kd_max_Nm_s_rad,
                 "must be >= 0 and <= kd_max_Nm_s_rad (" + std::to_string(kd_max_Nm_s_rad) + ")");
  if (lowering_ticks < 1) reject_field("lowering_ticks", -1, lowering_ticks, "must be >= 1");
  require_non_negative("reading_margin_rad", reading_margin_rad);
  if (activation_blend_ticks < 1) {
    reject_field("activation_blend_ticks", -1, activation_blend_ticks, "must be >= 1");
  }
}

std::uint32_t ticks_for(std::string_view what, double duration_s, double period_s) {
  const std::string name(what);
  if (!(duration_s > 0.0) || !std::isfinite(duration_s)) {
    throw std::invalid_argument(name + " " + std::to_string(duration_s) + " s: must be finite and > 0");
  }
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw std::invalid_argument("HAL period " + std::to_string(period_s) + " s: must be finite and > 0");
  }
  const double ticks = std::round(duration_s / period_s);
  if (ticks < 1.0 || ticks > static_cast<double>(std::numeric_limits<std::uint32_t>::max())) {
    throw std::invalid_argument(name + " " + std::to_string(duration_s) + " s at period " +
                                std::to_string(period_s) + " s: must be between 1 and 2^32-1 ticks");
  }
  return static_cast<std::uint32_t>(ticks);
}

std::string_view to_string(RejectReason reason) {
  switch (reason) {
    case RejectReason::kNone: return "none";
    case RejectReason::kNonFinite: return "non-finite value";
    case RejectReason::kFutureTick: return "tick in the future";
    case RejectReason::kOutOfOrder: return "older than the last accepted command";
    case RejectReason::kTooOld: return "older than the watchdog limit";
    case RejectReason::kGainOutOfRange: return "gain out of range";
    case RejectReason::kTargetOutOfRange: return "target out of range";
  }
  return "unknown";
}

std::string_view to_string(SafeTorque law) {
  switch (law) {
    case SafeTorque::kDamping: return "damping";
    case SafeTorque::kLowering: return "lowering";
    case SafeTorque::kHolding: return "holding the lowered posture";
    case SafeTorque::kPureDamping: return "pure damping";
    case SafeTorque::kZero: return "zero torque";
  }
  return "unknown";
}

SafetyLayer::SafetyLayer(const SafetyConfig& config) : config_(config) {
  config_.validate();
  soft_lower_rad_ = config_.q_min_rad.array() + config_.soft_limit_margin_rad;
  soft_upper_rad_ = config_.q_max_rad.array() - config_.soft_limit_margin_rad;
  reading_lower_rad_ = config_.q_min_rad.array() - config_.reading_margin_rad;
  reading_upper_rad_ = config_.q_max_rad.array() + config_.reading_margin_rad;
  out_.status.mode = mode_;
}

const SafetyOutput& SafetyLayer::step(const HalState& state, const SafetyInputs& inputs) noexcept {
  const std::uint64_t tick = state.tick;
  for (const ModeRequest request : inputs.mode_requests) apply_request(request, state);

  const bool state_finite = all_finite(state.q_rad) && all_finite(state.qd_rad_s);
  const bool tick_went_back = has_state_tick_ && tick < last_state_tick_;
  if (inputs.driver_fault || !state_finite || tick_went_back) enter_fault();
  if (!tick_went_back) last_state_tick_ = tick;
  has_state_tick_ = true;

  bool accepted = false;
  if (inputs.command != nullptr) {
    const RejectReason reason = validate(*inputs.command, tick);
    if (reason == RejectReason::kNone) {
      command_ = *inputs.command;
      has_command_ = true;
      accepted = true;
    } else {
      ++out_.status.rejected_commands;
      out_.last_rejection = reason;
    }
  }

  out_.trip = WatchdogTrip::kNone;
  if (mode_ == HalMode::kActive) {
    const bool rate_too_low = command_rate_too_low(accepted);
    if (watchdog_expired(tick)) {
      out_.trip = WatchdogTrip::kSilence;
    } else if (rate_too_low) {
      out_.trip = WatchdogTrip::kCommandRate;
    }
    if (out_.trip != WatchdogTrip::kNone) {
      enter_damping(state);
      ++out_.status.watchdog_trips;
    }
  }

  JointVector& tau = out_.torque.tau_Nm;
  out_.command_applied = false;
  out_.command_weight = 0.0;
  switch (mode_) {
    case HalMode::kActive: {
      out_.safe_torque = activated_from_ == HalMode::kDamping ? damping_law(state) : SafeTorque::kDamping;
      safe_torque(out_.safe_torque, state, tau);
      if (has_command_ && tick - command_.tick <= config_.watchdog_ticks) {
        const JointVector commanded =
            command_.tau_ff_Nm.array() +
            command_.kp_Nm_rad.array() * (command_.q_des_rad - state.q_rad).array() +
            command_.kd_Nm_s_rad.array() * (command_.qd_des_rad_s - state.qd_rad_s).array();
        blend_ticks_ = std::min(blend_ticks_ + 1, config_.activation_blend_ticks);
        if (blend_ticks_ == config_.activation_blend_ticks) {
          tau = commanded;
          out_.command_weight = 1.0;
        } else {
          const double w = static_cast<double>(blend_ticks_) / config_.activation_blend_ticks;
          tau = (1.0 - w) * tau + w * commanded;
          out_.command_weight = w;
        }
        out_.command_applied = true;
      }
      add_soft_limits(state, tau);
      break;
    }
    case HalMode::kIdle:
      out_.safe_torque = SafeTorque::kDamping;
      safe_torque(out_.safe_torque, state, tau);
      add_soft_limits(state, tau);
      break;
    case HalMode::kDamping:
      out_.safe_torque = damping_law(state);
      safe_torque(out_.safe_torque, state, tau);
      if (out_.safe_torque == SafeTorque::kPureDamping) {
        out_.in_soft_band.reset();
        was_in_soft_band_.reset();
      } else {
        add_soft_limits(state, tau);
      }
      break;
    case HalMode::kEStop:
      out_.safe_torque = SafeTorque::kPureDamping;
      safe_torque(out_.safe_torque, state, tau);
      out_.in_soft_band.reset();
      was_in_soft_band_.reset();
      break;
    case HalMode::kFault:
      out_.safe_torque = SafeTorque::kZero;
      tau.setZero();
      out_.in_soft_band.reset();
      was_in_soft_band_.reset();
      break;
  }

  for (int j = 0; j < kNumJoints; ++j) {
    const double limit = config_.tau_max_Nm[j];
    const double clamped = std::clamp(tau[j], -limit, limit);
    out_.clamped[static_cast<std::size_t>(j)] = clamped != tau[j];
    tau[j] = clamped;
  }
  if (out_.command_applied && out_.clamped.any()) ++out_.status.clamped_commands;

  out_.torque.tick = tick;
  out_.status.tick = tick;
  out_.status.mode = mode_;
  return out_;
}

void SafetyLayer::apply_request(ModeRequest request, const HalState& state) noexcept {
  switch (request) {
    case ModeRequest::kActivate:
      if (mode_ == HalMode::kIdle || mode_ == HalMode::kDamping) {
        activated_from_ = mode_;
        // Idle's damping holds nothing up, so there is nothing to hand over from: the command
        // takes over at once (see "Activation blend").
        blend_ticks_ = mode_ == HalMode::kDamping ? 0 : config_.activation_blend_ticks;
        mode_ = HalMode::kActive;
        activation_tick_ = state.tick;
        accepted_in_window_.reset();
        active_ticks_ = 0;
        out_.commands_in_window = 0;
      }
      break;
    case ModeRequest::kDamping:
      if (mode_ == HalMode::kIdle || mode_ == HalMode::kActive) enter_damping(state);
      break;
    case ModeRequest::kEStop:
      if (mode_ != HalMode::kFault) mode_ = HalMode::kEStop;
      break;
    case ModeRequest::kReset:
      mode_ = HalMode::kIdle;
      break;
  }
}

void SafetyLayer::enter_damping(const HalState& state) noexcept {
  mode_ = HalMode::kDamping;
  lowering_tick_ = state.tick;
  lowering_q0_rad_ = state.q_rad;
  lowered_q_rad_ = (state.q_rad + config_.lowering_fold_rad).cwiseMax(soft_lower_rad_).cwiseMin(soft_upper_rad_);
  lowering_tau0_Nm_ = out_.torque.tau_Nm;  // still the torque written the tick before
  readings_untrusted_ = false;
}

SafeTorque SafetyLayer::damping_law(const HalState& state) noexcept {
  if (!readings_untrusted_) {
    readings_untrusted_ = (state.q_rad.array() < reading_lower_rad_.array()).any() ||
                          (state.q_rad.array() > reading_upper_rad_.array()).any();
  }
  if (readings_untrusted_) return SafeTorque::kPureDamping;
  return state.tick - lowering_tick_ < config_.lowering_ticks ? SafeTorque::kLowering : SafeTorque::kHolding;
}

void SafetyLayer::safe_torque(SafeTorque law, const HalState& state, JointVector& tau_Nm) const noexcept {
  const JointVector& kp = config_.lowering_kp_Nm_rad;
  const JointVector& kd = config_.lowering_kd_Nm_s_rad;
  switch (law) {
    case SafeTorque::kDamping:
    case SafeTorque::kPureDamping:
      tau_Nm = -config_.damping_Nm_s_rad * state.qd_rad_s;
      break;
    case SafeTorque::kLowering: {
      const double s = static_cast<double>(state.tick - lowering_tick_) / config_.lowering_ticks;
      const JointVector travel_rad = lowered_q_rad_ - lowering_q0_rad_;
      const JointVector q_ref_rad = lowering_q0_rad_ + s * travel_rad;
      const JointVector qd_ref_rad_s = travel_rad / (config_.lowering_ticks * config_.period_s);
      tau_Nm = lowering_tau0_Nm_.array() + kp.array() * (q_ref_rad - state.q_rad).array() +
               kd.array() * (qd_ref_rad_s - state.qd_rad_s).array();
      break;
    }
    case SafeTorque::kHolding:
      tau_Nm = lowering_tau0_Nm_.array() + kp.array() * (lowered_q_rad_ - state.q_rad).array() -
               kd.array() * state.qd_rad_s.array();
      break;
    case SafeTorque::kZero:
      tau_Nm.setZero();
      break;
  }
}

void SafetyLayer::enter_fault() noexcept { mode_ = HalMode::kFault; }

RejectReason SafetyLayer::validate(const JointCommand& command, std::uint64_t tick) const noexcept {
  if (!all_finite(command.tau_ff_Nm) || !all_finite(command.q_des_rad) ||
      !all_finite(command.qd_des_rad_s) || !all_finite(command.kp_Nm_rad) ||
      !all_finite(command.kd_Nm_s_rad)) {
    return RejectReason::kNonFinite;
  }
  if (command.tick > tick) return RejectReason::kFutureTick;
  if (has_command_ && command.tick < command_.tick) return RejectReason::kOutOfOrder;
  if (tick - command.tick > config_.watchdog_ticks) return RejectReason::kTooOld;
  for (int j = 0; j < kNumJoints; ++j) {
    const double kp = command.kp_Nm_rad[j];
    const double kd = command.kd_Nm_s_rad[j];
    if (kp < 0.0 || kp > config_.kp_max_Nm_rad || kd < 0.0 || kd > config_.kd_max_Nm_s_rad) {
      return RejectReason::kGainOutOfRange;
    }
    if (kp > 0.0 && (command.q_des_rad[j] < config_.q_min_rad[j] ||
                     command.q_des_rad[j] > config_.q_max_rad[j])) {
      return RejectReason::kTargetOutOfRange;
    }
    if (kd > 0.0 && std::abs(command.qd_des_rad_s[j]) > config_.qd_max_rad_s[j]) {
      return RejectReason::kTargetOutOfRange;
    }
  }
  return RejectReason::kNone;
}

bool SafetyLayer::watchdog_expired(std::uint64_t tick) const noexcept {
  const std::uint64_t ref =
      has_command_ ? std::max(activation_tick_, command_.tick) : activation_tick_;
  return tick - ref > config_.watchdog_ticks;
}

bool SafetyLayer::command_rate_too_low(bool accepted) noexcept {
  const std::size_t slot = static_cast<std::size_t>(active_ticks_ % config_.command_window_ticks);
  if (accepted_in_window_[slot]) --out_.commands_in_window;  // the tick leaving the window
  accepted_in_window_[slot] = accepted;
  if (accepted) ++out_.commands_in_window;
  ++active_ticks_;
  return active_ticks_ >= config_.command_window_ticks && out_.commands_in_window < config_.min_commands_in_window;
}

void SafetyLayer::add_soft_limits(const HalState& state, JointVector& tau_Nm) noexcept {
  const double k = config_.soft_limit_stiffness_Nm_rad;
  const double d = config_.soft_limit_damping_Nm_s_rad;
  for (int j = 0; j < kNumJoints; ++j) {
    const double q = state.q_rad[j];
    const double qd = state.qd_rad_s[j];
    bool inside = false;
    if (q > soft_upper_rad_[j]) {
      tau_Nm[j] += -k * (q - soft_upper_rad_[j]) - d * std::max(qd, 0.0);
      inside = true;
    } else if (q < soft_lower_rad_[j]) {
      tau_Nm[j] += -k * (q - soft_lower_rad_[j]) - d * std::min(qd, 0.0);
      inside = true;
    }
    const auto bit = static_cast<std::size_t>(j);
    if (inside && !was_in_soft_band_[bit]) ++out_.status.soft_limit_events;
    was_in_soft_band_[bit] = inside;
    out_.in_soft_band[bit] = inside;
  }
}

}  // namespace groove::driver
