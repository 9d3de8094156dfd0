#pragma once
// The simulated joints between the driver's torque command and the generalised force on the
// plant:
//
//   τ_cmd     the torque written by the driver at tick t_k, held until the next tick
//   τ_act(t)  actuator output: the command saturated at ±tau_max, then (optionally) a
//             first-order torque-tracking lag T τ̇_act = sat(τ_cmd) − τ_act, whose exact solution
//             under the held command is used:
//                 τ_act(t) = sat(τ_cmd) + (τ_act(t_k) − sat(τ_cmd)) e^{−(t − t_k)/T}
//             so the lag adds no ODE state and is exact at any integrator step. This is what the
//             joint torque sensor measures.
//   τ_joint   τ_act − b q̇ (viscous joint friction, URDF <dynamics damping>)
//             − c tanh(q̇ / ε) (Coulomb joint friction, regularised) + τ_stop(q, q̇)
//   Coulomb   c opposes the motion: ≥ 99 % of c once |q̇| > 2.65 ε; below, a steep viscous
//             friction of slope c / ε. The plant is integrated by CVODE, whose error test and Newton
//             iteration need a right-hand side continuous in q̇: a sign(q̇) jump would make it
//             restart at every velocity reversal. The price: a joint held against a static load
//             τ < c does not stick but creeps at q̇ = ε artanh(τ / c) (3 mrad/s at τ = c/3 for the
//             default ε = 0.01 rad/s, far below a crawl's joint rates of 0.1–1 rad/s).
//   τ_stop    a stiff spring-damper beyond a hard position limit, one-sided: beyond q_max,
//             τ_stop = min(0, −k_s (q − q_max) − d_s q̇); beyond q_min,
//             τ_stop = max(0, −k_s (q − q_min) − d_s q̇); zero inside the range. It only ever
//             pushes the joint back into its range, never pulls it towards the stop.
//
// Project joint order; SI units. All per-step calls are allocation-free.

#include <limits>

#include "groove/types/robot.hpp"

namespace groove::sim {

struct ActuatorConfig {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  // Robot-specific (from the URDF): no defaults.
  JointVector tau_max_Nm{JointVector::Constant(kUnset)};   // > 0
  JointVector q_min_rad{JointVector::Constant(kUnset)};
  JointVector q_max_rad{JointVector::Constant(kUnset)};    // > q_min
  double stop_stiffness_Nm_rad = kUnset;                  // k_s > 0
  double stop_damping_Nm_s_rad = kUnset;                  // d_s ≥ 0
  // Optional effects, off by default.
  JointVector viscous_friction_Nm_s_rad{JointVector::Zero()};  // b ≥ 0
  JointVector coulomb_friction_Nm{JointVector::Zero()};        // c ≥ 0
  double coulomb_velocity_scale_rad_s = 0.01;                   // ε > 0, the tanh's velocity scale
  double lag_time_constant_s = 0.0;                             // T ≥ 0; 0: no lag

  // Throws std::invalid_argument naming the field, joint and value.
  void validate() const;
};

class ActuatorModel {
 public:
  explicit ActuatorModel(const ActuatorConfig& config);

  // Starts at time t0 with the actuators producing tau_Nm (saturated) and commanded to hold it.
  void reset(double t0, const JointVector& tau_Nm);
  // A new command at tick time t_k (≥ the previous one).
  void set_command(double t_k, const JointVector& tau_cmd_Nm);

  // τ_act(t) for t ≥ the last command's time.
  void actuator_torque(double t, JointVector& tau_Nm) const;
  // τ_joint(t, q, q̇): the generalised joint force on the plant.
  void joint_torque(double t, const JointVector& q_rad, const JointVector& qd_rad_s,
                    JointVector& tau_Nm) const;
  // τ_stop alone (see the header comment).
  void stop_torque(const JointVector& q_rad, const JointVector& qd_rad_s, JointVector& tau_Nm) const;

  const ActuatorConfig& config() const { return config_; }

 private:
  ActuatorConfig config_;
  double t_k_ = 0.0;
  JointVector tau_at_k_{JointVector::Zero()};   // τ_act(t_k)
  JointVector target_{JointVector::Zero()};     // sat(τ_cmd)
};

}  // namespace groove::sim
