#include "conversion_checks.hpp"

namespace groove::runtime {

using detail::Checker;

void to_msg(const JointCommand& in, msg::WbcCommand& out) {
  out.header().tick(in.tick);
  detail::to_array(in.tau_ff_Nm, out.tau_ff());
  const bool has_targets = (in.kp_Nm_rad.array() != 0.0).any() || (in.kd_Nm_s_rad.array() != 0.0).any();
  out.has_joint_targets(has_targets);
  detail::to_array(in.q_des_rad, out.q_des());
  detail::to_array(in.qd_des_rad_s, out.qd_des());
  detail::to_array(in.kp_Nm_rad, out.kp());
  detail::to_array(in.kd_Nm_s_rad, out.kd());
}

ConversionResult from_msg(const msg::WbcCommand& in, JointCommand& out) {
  Checker check;
  check.finite(in.tau_ff(), "tau_ff");
  if (in.has_joint_targets()) {
    check.finite(in.q_des(), "q_des");
    check.finite(in.qd_des(), "qd_des");
    check.in_range(in.kp(), 0.0, 1e6, "kp");
    check.in_range(in.kd(), 0.0, 1e5, "kd");
  }
  if (!check.ok()) return check.result();
  JointCommand command;
  command.tick = in.header().tick();
  command.tau_ff_Nm = detail::from_array(in.tau_ff());
  if (in.has_joint_targets()) {
    command.q_des_rad = detail::from_array(in.q_des());
    command.qd_des_rad_s = detail::from_array(in.qd_des());
    command.kp_Nm_rad = detail::from_array(in.kp());
    command.kd_Nm_s_rad = detail::from_array(in.kd());
  }
  out = command;
  return {};
}

void to_msg(const GrfReport& in, msg::WbcGrf& out) {
  out.header().tick(in.tick);
  out.stance(in.stance);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    detail::assign(out.desired_force()[leg], in.f_W[leg]);
    out.friction_margin()[leg] = in.friction_margin_N[leg];
  }
  out.qp_status(static_cast<msg::QpStatus>(in.qp_status));
  out.qp_iterations(in.qp_iterations);
  out.qp_solve_time_us(in.qp_solve_time_us);
  detail::to_array(in.desired_wrench, out.desired_wrench());
  detail::to_array(in.achieved_wrench, out.achieved_wrench());
  out.joint_saturated(in.joint_saturated);
  out.holding_last_forces(in.holding_last_forces);
  detail::to_array(in.feedback_torque_Nm, out.feedback_torque());
}

ConversionResult from_msg(const msg::WbcGrf& in, GrfReport& out) {
  Checker check;
  check.finite(in.desired_force(), "desired_force");
  check.enum_value(static_cast<unsigned>(in.qp_status()), 5, "qp_status");
  check.in_range(in.qp_solve_time_us(), 0.0, 1e12, "qp_solve_time_us");
  check.finite(in.desired_wrench(), "desired_wrench");
  check.finite(in.achieved_wrench(), "achieved_wrench");
  check.finite(in.friction_margin(), "friction_margin");
  check.finite(in.feedback_torque(), "feedback_torque");
  if (!check.ok()) return check.result();
  GrfReport report;
  report.tick = in.header().tick();
  report.stance = in.stance();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    report.f_W[leg] = detail::from_msg(in.desired_force()[leg]);
    report.friction_margin_N[leg] = in.friction_margin()[leg];
  }
  report.qp_status = static_cast<QpStatus>(in.qp_status());
  report.qp_iterations = in.qp_iterations();
  report.qp_solve_time_us = in.qp_solve_time_us();
  report.desired_wrench = detail::from_array(in.desired_wrench());
  report.achieved_wrench = detail::from_array(in.achieved_wrench());
  report.joint_saturated = in.joint_saturated();
  report.holding_last_forces = in.holding_last_forces();
  report.feedback_torque_Nm = detail::from_array(in.feedback_torque());
  out = report;
  return {};
}

}  // namespace groove::runtime
