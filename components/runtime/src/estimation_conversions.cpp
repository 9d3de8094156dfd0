#include "conversion_checks.hpp"

namespace groove::runtime {

using detail::Checker;

void to_msg(const BaseState& in, msg::EstimatorState& out) {
  out.header().tick(in.tick);
  out.status(static_cast<msg::EstimatorStatus>(in.status));
  detail::assign(out.base_position(), in.p_WB);
  detail::assign(out.base_orientation(), in.q_WB);
  detail::assign(out.base_linear_velocity(), in.v_WB);
  detail::assign(out.base_angular_velocity(), in.w_WB_B);
  // Row-major in the message, whatever Eigen's storage order.
  for (int row = 0; row < 9; ++row) {
    for (int col = 0; col < 9; ++col) out.covariance()[static_cast<std::size_t>(9 * row + col)] = in.covariance(row, col);
  }
  out.contact_probability(in.contact_probability);
}

ConversionResult from_msg(const msg::EstimatorState& in, BaseState& out) {
  Checker check;
  check.enum_value(static_cast<unsigned>(in.status()), 3, "status");
  check.finite(in.base_position(), "base_position");
  const Eigen::Quaterniond q_WB = check.quaternion(in.base_orientation(), "base_orientation");
  check.finite(in.base_linear_velocity(), "base_linear_velocity");
  check.finite(in.base_angular_velocity(), "base_angular_velocity");
  check.finite(in.covariance(), "covariance");
  check.in_range(in.contact_probability(), 0.0, 1.0, "contact_probability");
  if (!check.ok()) return check.result();
  BaseState state;
  state.tick = in.header().tick();
  state.status = static_cast<EstimatorStatus>(in.status());
  state.p_WB = detail::from_msg(in.base_position());
  state.q_WB = q_WB;
  state.v_WB = detail::from_msg(in.base_linear_velocity());
  state.w_WB_B = detail::from_msg(in.base_angular_velocity());
  for (int row = 0; row < 9; ++row) {
    for (int col = 0; col < 9; ++col) state.covariance(row, col) = in.covariance()[static_cast<std::size_t>(9 * row + col)];
  }
  state.contact_probability = in.contact_probability();
  out = state;
  return {};
}

}  // namespace groove::runtime
