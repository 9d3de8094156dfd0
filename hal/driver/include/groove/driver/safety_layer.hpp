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
//   state              mode, last accepted command, activation tick and blend progress, the
//                      lowering's start (tick, joints, torque) and target, per-joint soft-zone flags
//   parameters         SafetyConfig (below); robot-specific, no defaults
//
// Mode machine (HalMode). Every mode but kActive ignores the controller's torques.
//
//   mode      torque written                                   left by
//   kIdle     damping τ = −D q̇ (+ soft limits) — the start mode  kActivate -> kActive
//   kActive   command resolved (below) (+ soft limits), blended  watchdog trip -> kDamping;
//             in from kDamping's torque                        kDamping; kEStop; kReset -> kIdle
//   kDamping  controlled lowering, then holding the lowered    kActivate -> kActive; kEStop; kReset
//             posture (below) (+ soft limits), latched
//   kEStop    damping τ = −D q̇ only (zero stiffness), latched  kReset -> kIdle only
//   kFault    zero torque, latched                             kReset -> kIdle (re-faults at once if
//                                                             the cause persists)
//
//   kFault is entered when the driver reports a failure, the state holds a NaN/Inf, or the state
//   tick goes backwards. Zero torque because the state that damping needs cannot be trusted; the
//   hardware's own passive mode takes over. Requests are applied in order before the fault check,
//   so kReset and a persisting fault in the same tick end in kFault.
//
// Controlled lowering (kDamping: a watchdog trip, or a damping request from kIdle or kActive).
// Joint damping alone lets a standing robot drop (HyQ, 75 kg: 1.7 m/s at D = 10 N m s/rad), so
// the layer lowers it. At the tick k0 it enters kDamping it takes the joints q0 read then and the
// torque τ0 it wrote the tick before — what held the robot up: its weight and, in the V-groove,
// the feet pressed into the walls within their friction cones — and moves the joint targets
// linearly, in lowering_ticks ticks (T = lowering_ticks · period_s), by lowering_fold:
//   q_l = clamp(q0 + lowering_fold, q_min + m, q_max − m)        (m = soft_limit_margin_rad)
//   s = (k − k0) / lowering_ticks ∈ [0, 1):
//     q_ref = q0 + (q_l − q0) s,  q̇_ref = (q_l − q0) / T,  τ = τ0 + kp_l (q_ref − q) + kd_l (q̇_ref − q̇)
//   from s = 1 on it holds:       τ = τ0 + kp_l (q_l − q) − kd_l q̇, latched until a mode request.
// The fold is relative to the posture at the trip and τ0 stays in force, so the robot keeps the
// stance and the contact forces its controller had chosen (the CoM over the support of the
// feet on the ground, the push into the walls) and only sinks as the knees fold; a fixed target
// posture, the same for every trip, would shift the trunk over the feet towards it (in the
// V-groove crawl that turned the robot over), and fading τ0 out left the feet to the joint PD,
// whose forces do not stay in the walls' friction cones (the feet slid down the walls). At k0 the
// torque is τ0 + kd_l (q̇_ref − q̇): it does not step beyond that damping term. A linear ramp
// reaches the posture at a given peak speed in the shortest time; its velocity step at both ends
// is kd_l (q_l − q0) / T of torque. Since τ0 is kept, a controller whose torques are not to be
// trusted is stopped with kEStop (no torque of its own), not with kDamping.
// The lowering needs joint readings it can trust: once any joint reads outside
// [q_min − reading_margin, q_max + reading_margin] (not a position the joint can reach: a sensor
// fault) the layer falls back to pure damping τ = −D q̇ without soft limits, like kEStop, for the
// rest of that kDamping.
//
// Activation blend. When kActive is entered from kDamping, the lowering's torque (ramp or hold,
// which keeps running) stays in force until the first accepted command of the activation; from
// then on the command takes over linearly in activation_blend_ticks ticks: in the n-th tick with
// a command in force
//   τ = (1 − w) τ_lowering + w τ_command,  w = min(1, n / activation_blend_ticks)
// (soft limits added once), so the step at the hand-over is |τ_command − τ_lowering| /
// activation_blend_ticks per tick instead of the whole difference in one tick. Entered from
// kIdle, whose damping holds nothing up, the command takes over at once (a blend from damping
// only lets a standing robot sag: 1.9 cm at 0.3 m/s over a 0.1 s blend in the simulated standing
// start, against 2 mm at once); until its first command is in force the joints are damped.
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
// from the last accepted command (blended in after an activation, above), plus the soft-limit
// torque, then clamped to ±tau_max (a tick with at least one clamped joint counts once in
// clamped_commands).
//
// Watchdog. The age of the command in force is (current tick − the tick it answers). With
// ref = max(activation tick, tick of the last accepted command), the watchdog trips in the first
// tick where current tick − ref > watchdog_ticks: with watchdog_ticks = N and a last command for
// tick k, tick k + N still applies it and tick k + N + 1 is in kDamping. A trip latches kDamping until
// a mode request; kActivate re-arms the watchdog from the activation tick.
// Command rate. Commands that arrive, but too seldom (a lossy link), never leave the watchdog's
// limit, while each one is held for several ticks: the simulated HyQ crawled with 40 % of its
// commands lost and fell, still active, with 80 %. So kActive also trips to kDamping when, once
// command_window_ticks ticks have passed in kActive, fewer than min_commands_in_window of the
// last command_window_ticks ticks (in kActive) accepted a command. It counts as a watchdog trip;
// SafetyOutput::trip says which of the two tripped.
//
// Soft limits. Inside the band of width soft_limit_margin at each end of [q_min, q_max]
// a restoring spring-damper is added:
//   q > q_max − m:  τ_s = −k_s (q − (q_max − m)) − d_s max(q̇, 0)
//   q < q_min + m:  τ_s = −k_s (q − (q_min + m)) − d_s min(q̇, 0)
// It is continuous in q and q̇ (zero at the band's edge, damping only of outward motion), so
// entering the band does not step the torque; the commanded torque is kept, so a controller that
// insists is resisted by the spring rather than cut off. Each entry of a joint into its band
// counts one soft_limit_event. Not applied in kEStop (zero stiffness), kFault, or the lowering's
// pure-damping fallback.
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
  std::uint32_t command_window_ticks = 0;       // [1, kMaxCommandWindowTicks], see "Command rate"
  std::uint32_t min_commands_in_window = 0;     // [1, command_window_ticks]
  double period_s = kUnset;                     // HAL tick period, s, > 0 (time base of the lowering)

  // The controlled lowering of kDamping (see above).
  JointVector lowering_fold_rad{JointVector::Constant(kUnset)};      // target change from the
                                                                      // trip's joints, rad, |.| <= range
  JointVector lowering_kp_Nm_rad{JointVector::Constant(kUnset)};     // (0, kp_max_Nm_rad]
  JointVector lowering_kd_Nm_s_rad{JointVector::Constant(kUnset)};   // [0, kd_max_Nm_s_rad]
  std::uint32_t lowering_ticks = 0;             // duration of the lowering, ticks, ≥ 1
  double reading_margin_rad = kUnset;           // a joint reading this far past a hard limit is a
                                                // sensor fault (pure damping), rad, ≥ 0
  std::uint32_t activation_blend_ticks = 0;     // ≥ 1; 1: the command takes over at once

  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  static constexpr std::uint32_t kMaxCommandWindowTicks = 4096;

  // Throws std::invalid_argument naming the field, the joint (index and name) and the value.
  void validate() const;
};

// A duration as a whole number of HAL ticks, rounded to the nearest tick; `what` names the
// duration in the error. Throws std::invalid_argument if either value is not finite and
// positive or the result is outside [1, 2^32 − 1] ticks.
std::uint32_t ticks_for(std::string_view what, double duration_s, double period_s);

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

// The law behind the layer's own torque (every mode's torque but the controller's).
enum class SafeTorque : std::uint8_t {
  kDamping = 0,     // τ = −D q̇ + soft limits (kIdle)
  kLowering,        // the lowering ramp (kDamping, s < 1)
  kHolding,         // the joint PD on the lowered posture (kDamping, s ≥ 1)
  kPureDamping,     // τ = −D q̇ only (kEStop; kDamping with joint readings out of range)
  kZero,            // kFault
};
std::string_view to_string(SafeTorque law);

struct SafetyInputs {
  const JointCommand* command = nullptr;        // newest command since the previous tick, or null
  std::span<const ModeRequest> mode_requests;   // requests since the previous tick, oldest first
  bool driver_fault = false;                    // the driver's last read()/write() failed
};

// What tripped kActive to kDamping (SafetyOutput::trip), for the tick of the trip.
enum class WatchdogTrip : std::uint8_t {
  kNone = 0,
  kSilence,      // no accepted command for more than watchdog_ticks
  kCommandRate,  // fewer than min_commands_in_window in the last command_window_ticks
};

struct SafetyOutput {
  TorqueCommand torque;                 // to write this tick; torque.tick = state.tick
  HalStatus status;                     // mode and cumulative counters
  RejectReason last_rejection = RejectReason::kNone;  // reason of the most recent rejection
  bool command_applied = false;         // the controller's command is in this tick's torque
  WatchdogTrip trip = WatchdogTrip::kNone;  // set in the tick of a watchdog trip only
  std::uint32_t commands_in_window = 0;     // accepted in the last command_window_ticks ticks
                                            // of kActive (fewer since the activation)
  double command_weight = 0.0;          // its share w (activation blend), 0 when not applied
  SafeTorque safe_torque = SafeTorque::kDamping;  // the layer's own law this tick (in kActive:
                                                  // the one blended from)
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
  void apply_request(ModeRequest request, const HalState& state) noexcept;
  void enter_damping(const HalState& state) noexcept;
  void enter_fault() noexcept;
  RejectReason validate(const JointCommand& command, std::uint64_t tick) const noexcept;
  bool watchdog_expired(std::uint64_t tick) const noexcept;
  // Records whether this kActive tick accepted a command; true when the command rate trips.
  bool command_rate_too_low(bool accepted) noexcept;
  // kDamping's law at this state: lowering, holding, or pure damping once a reading was out of range.
  SafeTorque damping_law(const HalState& state) noexcept;
  // The torque of `law` at this state, before soft limits and clamping.
  void safe_torque(SafeTorque law, const HalState& state, JointVector& tau_Nm) const noexcept;
  void add_soft_limits(const HalState& state, JointVector& tau_Nm) noexcept;

  SafetyConfig config_;
  JointVector soft_lower_rad_;   // q_min + margin
  JointVector soft_upper_rad_;   // q_max − margin
  JointVector reading_lower_rad_;  // q_min − reading margin
  JointVector reading_upper_rad_;  // q_max + reading margin
  HalMode mode_ = HalMode::kIdle;
  bool has_command_ = false;
  JointCommand command_;         // last accepted
  std::uint64_t activation_tick_ = 0;
  HalMode activated_from_ = HalMode::kIdle;  // kIdle or kDamping: the mode kActive came from
  std::uint32_t blend_ticks_ = 0;            // blend progress n (activation_blend_ticks: done)
  // The command rate: per kActive tick since the activation, whether it accepted a command, in a
  // ring of command_window_ticks slots; the slot of the n-th tick is n mod command_window_ticks.
  std::bitset<SafetyConfig::kMaxCommandWindowTicks> accepted_in_window_;
  std::uint64_t active_ticks_ = 0;
  std::uint64_t lowering_tick_ = 0;                       // k0
  JointVector lowering_q0_rad_{JointVector::Zero()};      // q0
  JointVector lowered_q_rad_{JointVector::Zero()};        // q_l
  JointVector lowering_tau0_Nm_{JointVector::Zero()};     // τ0
  bool readings_untrusted_ = false;  // this kDamping fell back to pure damping
  bool has_state_tick_ = false;
  std::uint64_t last_state_tick_ = 0;
  std::bitset<kNumJoints> was_in_soft_band_;
  SafetyOutput out_;
};

}  // namespace groove::driver
