#include "exchange_messages.hpp"

#include <cmath>

namespace groove::exchange {
namespace {

// Values that use all 52 mantissa bits, so a lossy path (float, text) would be caught.
double value(std::uint64_t tick, int field, int index) {
  return std::sin(0.001 * static_cast<double>(tick) + 0.1 * field + 0.01 * index) * (1.0 + field);
}

template <class Array>
void fill(Array& array, std::uint64_t tick, int field) {
  for (std::size_t i = 0; i < array.size(); ++i) array[i] = value(tick, field, static_cast<int>(i));
}

msg::Vector3 vector(std::uint64_t tick, int field) {
  msg::Vector3 v;
  v.x(value(tick, field, 0));
  v.y(value(tick, field, 1));
  v.z(value(tick, field, 2));
  return v;
}

bool equal(const msg::Vector3& a, const msg::Vector3& b) { return a.x() == b.x() && a.y() == b.y() && a.z() == b.z(); }
bool equal(const msg::Quaternion& a, const msg::Quaternion& b) {
  return a.w() == b.w() && a.x() == b.x() && a.y() == b.y() && a.z() == b.z();
}

}  // namespace

msg::HalState make_state(std::uint64_t tick) {
  msg::HalState state;
  state.header().tick(tick);
  state.header().stamp_ns(tick * 1'000'000ULL);
  fill(state.joint_position(), tick, 1);
  fill(state.joint_velocity(), tick, 2);
  fill(state.joint_torque(), tick, 3);
  const double angle = value(tick, 4, 0);
  msg::Quaternion q;
  q.w(std::cos(angle / 2));
  q.x(0.0);
  q.y(0.0);
  q.z(std::sin(angle / 2));
  state.imu_orientation(q);
  state.imu_angular_velocity(vector(tick, 5));
  state.imu_specific_force(vector(tick, 6));
  state.has_contact_switches(tick % 2 == 0);
  for (std::size_t leg = 0; leg < 4; ++leg) state.contact_switch()[leg] = ((tick >> leg) & 1U) != 0;
  return state;
}

msg::WbcCommand make_command(std::uint64_t tick) {
  msg::WbcCommand command;
  command.header().tick(tick);
  command.header().stamp_ns(tick * 1'000'000ULL);
  fill(command.tau_ff(), tick, 7);
  command.has_joint_targets(true);
  fill(command.q_des(), tick, 8);
  fill(command.qd_des(), tick, 9);
  for (std::size_t i = 0; i < 12; ++i) {
    command.kp()[i] = 100.0 + std::abs(value(tick, 10, static_cast<int>(i)));
    command.kd()[i] = 1.0 + std::abs(value(tick, 11, static_cast<int>(i)));
  }
  return command;
}

const char* first_difference(const msg::HalState& a, const msg::HalState& b) {
  if (a.header().tick() != b.header().tick()) return "header.tick";
  if (a.header().stamp_ns() != b.header().stamp_ns()) return "header.stamp_ns";
  if (a.joint_position() != b.joint_position()) return "joint_position";
  if (a.joint_velocity() != b.joint_velocity()) return "joint_velocity";
  if (a.joint_torque() != b.joint_torque()) return "joint_torque";
  if (!equal(a.imu_orientation(), b.imu_orientation())) return "imu_orientation";
  if (!equal(a.imu_angular_velocity(), b.imu_angular_velocity())) return "imu_angular_velocity";
  if (!equal(a.imu_specific_force(), b.imu_specific_force())) return "imu_specific_force";
  if (a.has_contact_switches() != b.has_contact_switches()) return "has_contact_switches";
  if (a.contact_switch() != b.contact_switch()) return "contact_switch";
  return nullptr;
}

const char* first_difference(const msg::WbcCommand& a, const msg::WbcCommand& b) {
  if (a.header().tick() != b.header().tick()) return "header.tick";
  if (a.header().stamp_ns() != b.header().stamp_ns()) return "header.stamp_ns";
  if (a.tau_ff() != b.tau_ff()) return "tau_ff";
  if (a.has_joint_targets() != b.has_joint_targets()) return "has_joint_targets";
  if (a.q_des() != b.q_des()) return "q_des";
  if (a.qd_des() != b.qd_des()) return "qd_des";
  if (a.kp() != b.kp()) return "kp";
  if (a.kd() != b.kd()) return "kd";
  return nullptr;
}

}  // namespace groove::exchange
