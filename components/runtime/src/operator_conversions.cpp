#include "conversion_checks.hpp"

namespace groove::runtime {

using detail::Checker;

// Bounds an operator command must respect; the planner clamps further to its own limits.
constexpr double kMaxSpeed_m_s = 2.0;
constexpr double kMaxStepLength_m = 0.5;
constexpr double kMaxYawRate_rad_s = 2.0;

void to_msg(const OperatorCommand& in, msg::OperatorCommand& out) {
  out.action(static_cast<msg::OperatorAction>(in.action));
  out.forward_speed(in.forward_speed_m_s);
  out.lateral_speed(in.lateral_speed_m_s);
  out.step_length(in.step_length_m);
  out.yaw_rate(in.yaw_rate_rad_s);
}

ConversionResult from_msg(const msg::OperatorCommand& in, OperatorCommand& out) {
  Checker check;
  check.enum_value(static_cast<unsigned>(in.action()), 4, "action");
  check.in_range(in.forward_speed(), -kMaxSpeed_m_s, kMaxSpeed_m_s, "forward_speed");
  check.in_range(in.lateral_speed(), -kMaxSpeed_m_s, kMaxSpeed_m_s, "lateral_speed");
  check.in_range(in.step_length(), 0.0, kMaxStepLength_m, "step_length");
  check.in_range(in.yaw_rate(), -kMaxYawRate_rad_s, kMaxYawRate_rad_s, "yaw_rate");
  if (!check.ok()) return check.result();
  OperatorCommand command;
  command.action = static_cast<OperatorAction>(in.action());
  command.forward_speed_m_s = in.forward_speed();
  command.lateral_speed_m_s = in.lateral_speed();
  command.step_length_m = in.step_length();
  command.yaw_rate_rad_s = in.yaw_rate();
  out = command;
  return {};
}

}  // namespace groove::runtime
