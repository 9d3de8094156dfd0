#include <algorithm>
#include <cstring>

#include "conversion_checks.hpp"

namespace groove::runtime {

using detail::Checker;

const char* to_string(ConversionStatus status) {
  switch (status) {
    case ConversionStatus::kOk: return "ok";
    case ConversionStatus::kNonFinite: return "NaN or Inf";
    case ConversionStatus::kOutOfRange: return "out of range";
    case ConversionStatus::kUnknownEnum: return "unknown enum value";
  }
  return "?";
}

void to_msg(const HalState& in, msg::HalState& out) {
  out.header().tick(in.tick);
  out.header().stamp_ns(static_cast<std::uint64_t>(in.stamp_ns));
  detail::to_array(in.q_rad, out.joint_position());
  detail::to_array(in.qd_rad_s, out.joint_velocity());
  detail::to_array(in.tau_measured_Nm, out.joint_torque());
  detail::assign(out.imu_orientation(), in.imu.q_WI);
  detail::assign(out.imu_angular_velocity(), in.imu.w_I);
  detail::assign(out.imu_specific_force(), in.imu.specific_force_I);
  out.has_contact_switches(in.has_contact_switches);
  out.contact_switch(in.contact_switch);
}

ConversionResult from_msg(const msg::HalState& in, HalState& out) {
  Checker check;
  check.finite(in.joint_position(), "joint_position");
  check.finite(in.joint_velocity(), "joint_velocity");
  check.finite(in.joint_torque(), "joint_torque");
  const Eigen::Quaterniond q_WI = check.quaternion(in.imu_orientation(), "imu_orientation");
  check.finite(in.imu_angular_velocity(), "imu_angular_velocity");
  check.finite(in.imu_specific_force(), "imu_specific_force");
  if (!check.ok()) return check.result();
  HalState state;
  state.tick = in.header().tick();
  state.stamp_ns = static_cast<std::int64_t>(in.header().stamp_ns());
  state.q_rad = detail::from_array(in.joint_position());
  state.qd_rad_s = detail::from_array(in.joint_velocity());
  state.tau_measured_Nm = detail::from_array(in.joint_torque());
  state.imu.q_WI = q_WI;
  state.imu.w_I = detail::from_msg(in.imu_angular_velocity());
  state.imu.specific_force_I = detail::from_msg(in.imu_specific_force());
  state.has_contact_switches = in.has_contact_switches();
  state.contact_switch = in.contact_switch();
  out = state;
  return {};
}

void to_msg(const HalStatus& in, msg::HalStatus& out) {
  out.header().tick(in.tick);
  out.mode(static_cast<msg::HalMode>(in.mode));
  out.watchdog_trips(in.watchdog_trips);
  out.rejected_commands(in.rejected_commands);
  out.clamped_commands(in.clamped_commands);
  out.soft_limit_events(in.soft_limit_events);
  out.period_mean_s(in.period_mean_s);
  out.period_max_s(in.period_max_s);
  out.overruns(in.overruns);
  out.last_event(in.last_event.data());
}

ConversionResult from_msg(const msg::HalStatus& in, HalStatus& out) {
  Checker check;
  check.enum_value(static_cast<unsigned>(in.mode()), 5, "mode");
  check.in_range(in.period_mean_s(), 0.0, 1e9, "period_mean_s");
  check.in_range(in.period_max_s(), 0.0, 1e9, "period_max_s");
  if (!check.ok()) return check.result();
  HalStatus status;
  status.tick = in.header().tick();
  status.mode = static_cast<HalMode>(in.mode());
  status.watchdog_trips = in.watchdog_trips();
  status.rejected_commands = in.rejected_commands();
  status.clamped_commands = in.clamped_commands();
  status.soft_limit_events = in.soft_limit_events();
  status.period_mean_s = in.period_mean_s();
  status.period_max_s = in.period_max_s();
  status.overruns = in.overruns();
  const std::size_t length = std::min(in.last_event().size(), status.last_event.size() - 1);
  std::memcpy(status.last_event.data(), in.last_event().c_str(), length);
  status.last_event[length] = '\0';
  out = status;
  return {};
}

}  // namespace groove::runtime
