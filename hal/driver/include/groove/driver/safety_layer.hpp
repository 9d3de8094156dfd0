#pragma once
// The safety layer between the bridge loop and every RobotDriver. Once per HAL tick it takes the
// robot state, the newest controller command (if one arrived) and the mode requests received on
// `system/mode`, and returns the 12 joint torques to write plus the HalStatus for `hal/status`.
//
// @system SafetyLayer
//   inputs (per tick)  state      HalState, this tick's sensor sample (its tick is the clock)
//                      command    JointCommand*, newest `wbc/command` since the previous tick, or null
//                      requests   ModeRequest[], `system/mode` requests since the previous tick, in order
//                      driver_fault  the driver's read() or write() failed this tick
//   outputs            torque     TorqueCommand, N m, project joint order, what the driver applies
//                      status     HalStatus (mode and cumulative counters) for `hal/status`
//   state              mode, last accepted command, activation tick, per-joint soft-zone flags
//   parameters         SafetyConfig (below); robot-specific, no defaults
//
// Mode machine (HalMode). Every mode but kActive ignores the controller's torques.
//
//   mode      torque written                                   left by
//   kIdle     damping τ = −D q̇ (+ soft limits) — the start mode  kActivate -> kActive
//   kActive   command resolved (below) (+ soft limits)         watchdog trip -> kDamping;
//                                                             kDamping; kEStop; kReset -> kIdle
//   kDamping  damping τ = −D q̇ (+ soft limits), latched        kActivate -> kActive; kEStop; kReset
//   kEStop    damping τ = −D q̇ only (zero stiffness), latched  kReset -> kIdle only
//   kFault    zero torque, latched                             kReset -> kIdle (re-faults at once if
//                                                             the cause persists)
//
//   kFault is entered when the driver reports a failure, the state holds a NaN/Inf, or the state
//   tick goes backwards. Zero torque because the state that damping needs cannot be trusted; the
//   hardware's own passive mode takes over. Requests are applied in order before the fault check,
//   so kReset and a persisting fault in the same tick end in kFault.
//
// Commands. A command is validated on arrival, in every mode, and is accepted only if
//   - every entry of tau_ff, q_des, qd_des, kp, kd is finite,
//   - its tick (the state tick it answers) is ≤ the current tick, not older than the last
//     accepted command's tick, and at most watchdog_ticks behind the current tick,
//   - 0 ≤ kp ≤ kp_max and 0 ≤ kd ≤ kd_max for every joint,
//   - q_des lies in [q_min, q_max] wherever kp > 0, and |qd_des| ≤ qd_max wherever kd > 0
//     (targets of joints without that gain are unused and not checked).
// A rejected command is counted (HalStatus::rejected_commands, reason in last_rejection) and
// dropped: the last accepted command stays in force, but a rejection never feeds the watchdog,
// so a controller that only sends bad commands trips it like a silent one.
//
// In kActive the torque is fully resolved here:
//   τ = tau_ff + kp (q_des − q) + kd (qd_des − qd)
// from the last accepted command, plus the soft-limit torque, then clamped to ±tau_max (a tick
// with at least one clamped joint counts once in clamped_commands). Until the first accepted
// command of an activation is in force the joints are damped.
//
// Watchdog. The age of the command in force is (current tick − the tick it answers). With
// ref = max(activation tick, tick of the last accepted command), the watchdog trips in the first
// tick where current tick − ref > watchdog_ticks: with watchdog_ticks = N and a last command for
// tick k, tick k + N still applies it and tick k + N + 1 is damped. A trip latches kDamping until
// a mode request; kActivate re-arms the watchdog from the activation tick.
//
// Soft limits. Inside the band of width soft_limit_margin at each end of [q_min, q_max]
// a restoring spring-damper is added:
//   q > q_max − m:  τ_s = −k_s (q − (q_max − m)) − d_s max(q̇, 0)
//   q < q_min + m:  τ_s = −k_s (q − (q_min + m)) − d_s min(q̇, 0)
// It is continuous in q and q̇ (zero at the band's edge, damping only of outward motion), so
// entering the band does not step the torque; the commanded torque is kept, so a controller that
// insists is resisted by the spring rather than cut off. Each entry of a joint into its band
// counts one soft_limit_event. Not applied in kEStop (zero stiffness) or kFault.
//
// The loop-timing fields of HalStatus (period statistics, overruns) belong to the bridge loop and
// are left at zero here. step() is allocation-free, exception-free and lock-free.

#include <bitset>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>

#include "groove/driver/robot_driver.hpp"
#include "groove/types/hal.hpp"

namespace groove::driver {

// Limits and gains of the safety layer. Every field is robot- and rate-specific, so none has a
// default: a default-constructed config fails validate() naming the first unset field.
struct SafetyConfig {
  JointVector tau_max_Nm{JointVector::Constant(kUnset)};      // |τ| limit, N m, > 0 (URDF effort)
  JointVector q_min_rad{JointVector::Constant(kUnset)};       // hard lower limit, rad (URDF lower)
  JointVector q_max_rad{JointVector::Constant(kUnset)};       // hard upper limit, rad, > q_min
  JointVector qd_max_rad_s{JointVector::Constant(kUnset)};    // |qd_des| accepted, rad/s, > 0
  double soft_limit_margin_rad = kUnset;        // soft band width, rad, ≥ 0, < half of each range
  double soft_limit_stiffness_Nm_rad = kUnset;  // k_s, ≥ 0
  double soft_limit_damping_Nm_s_rad = kUnset;  // d_s, ≥ 0
  double kp_max_Nm_rad = kUnset;                // largest accepted kp, ≥ 0
  double kd_max_Nm_s_rad = kUnset;              // largest accepted kd, ≥ 0
  // D of the damping torque τ = −D q̇, N m s/rad, > 0. A zero-order-held damper is stable only
  // for D < 2 I/Δt, with I the smallest joint-space inertia (lightest free-swinging link) and
  // Δt the HAL period: choose D well below that bound.
  double damping_Nm_s_rad = kUnset;
  std::uint32_t watchdog_ticks = 0;             // ≥ 1, see "Watchdog" above

  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

  // Throws std::invalid_argument naming the field, the joint index and the value.
  void validate() const;
};

// watchdog_ticks for a timeout in seconds at a HAL period: the number of whole periods in the
// timeout, rounded to the nearest tick. Throws std::invalid_argument if either value is not
// positive or the result is below one tick.
std::uint32_t watchdog_ticks_for(double timeout_s, double period_s);

enum class RejectReason : std::uint8_t {
  kNone = 0,
  kNonFinite,             // a NaN or Inf in tau_ff, q_des, qd_des, kp or kd
  kFutureTick,            // answers a tick that has not happened yet
  kOutOfOrder,            // older than the last accepted command
  kTooOld,                // more than watchdog_ticks behind the current tick
  kGainOutOfRange,        // kp or kd negative or above its maximum
  kTargetOutOfRange,      // q_des outside the hard limits or |qd_des| above qd_max
};
std::string_view to_string(RejectReason reason);

struct SafetyInputs {
  const JointCommand* command = nullptr;        // newest command since the previous tick, or null
  std::span<const ModeRequest> mode_requests;   // requests since the previous tick, oldest first
  bool driver_fault = false;                    // the driver's last read()/write() failed
};

struct SafetyOutput {
  TorqueCommand torque;                 // to write this tick; torque.tick = state.tick
  HalStatus status;                     // mode and cumulative counters
  RejectReason last_rejection = RejectReason::kNone;  // reason of the most recent rejection
  bool command_applied = false;         // torque resolved from the controller's command this tick
  std::bitset<kNumJoints> clamped;      // joints clamped to ±tau_max this tick
  std::bitset<kNumJoints> in_soft_band; // joints inside their soft-limit band this tick
};

class SafetyLayer {
 public:
  // Validates `config` (throws std::invalid_argument). Starts in kIdle.
  explicit SafetyLayer(const SafetyConfig& config);

  // One HAL tick; see the header comment. The reference stays valid until the next call.
  const SafetyOutput& step(const HalState& state, const SafetyInputs& inputs) noexcept;

  HalMode mode() const { return mode_; }
  const SafetyOutput& output() const { return out_; }
  const SafetyConfig& config() const { return config_; }

 private:
  void apply_request(ModeRequest request, std::uint64_t tick) noexcept;
  void enter_fault() noexcept;
  RejectReason validate(const JointCommand& command, std::uint64_t tick) const noexcept;
  bool watchdog_expired(std::uint64_t tick) const noexcept;
  void add_soft_limits(const HalState& state, JointVector& tau_Nm) noexcept;

  SafetyConfig config_;
  JointVector soft_lower_rad_;   // q_min + margin
  JointVector soft_upper_rad_;   // q_max − margin
  HalMode mode_ = HalMode::kIdle;
  bool has_command_ = false;
  JointCommand command_;         // last accepted
  std::uint64_t activation_tick_ = 0;
  bool has_state_tick_ = false;
  std::uint64_t last_state_tick_ = 0;
  std::bitset<kNumJoints> was_in_soft_band_;
  SafetyOutput out_;
};

}  // namespace groove::driver
