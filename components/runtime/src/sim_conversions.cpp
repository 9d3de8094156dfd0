#include <algorithm>
#include <cstring>
#include <limits>

#include "conversion_checks.hpp"

namespace groove::runtime {

using detail::Checker;

// Longest disturbance a message may ask for.
constexpr double kMaxDisturbanceDuration_s = 60.0;

void to_msg(const GroundTruth& in, msg::GroundTruth& out) {
  out.header().tick(in.tick);
  detail::assign(out.base_position(), in.p_WB);
  detail::assign(out.base_orientation(), in.q_WB);
  detail::assign(out.base_linear_velocity(), in.v_WB);
  detail::assign(out.base_angular_velocity(), in.w_WB_B);
  detail::assign(out.com_position(), in.p_WC);
  detail::assign(out.com_velocity(), in.v_WC);
  out.foot_contact(in.foot_contact);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    detail::assign(out.foot_position()[leg], in.p_WF[leg]);
    detail::assign(out.foot_force()[leg], in.f_W[leg]);
    detail::assign(out.foot_slip_velocity()[leg], in.v_slip_W[leg]);
    detail::assign(out.foot_contact_normal()[leg], in.n_contact_W[leg]);
  }
  out.foot_contact_mu(in.mu_contact);
}

ConversionResult from_msg(const msg::GroundTruth& in, GroundTruth& out) {
  Checker check;
  check.finite(in.base_position(), "base_position");
  const Eigen::Quaterniond q_WB = check.quaternion(in.base_orientation(), "base_orientation");
  check.finite(in.base_linear_velocity(), "base_linear_velocity");
  check.finite(in.base_angular_velocity(), "base_angular_velocity");
  check.finite(in.com_position(), "com_position");
  check.finite(in.com_velocity(), "com_velocity");
  check.finite(in.foot_position(), "foot_position");
  check.finite(in.foot_force(), "foot_force");
  check.finite(in.foot_slip_velocity(), "foot_slip_velocity");
  check.finite(in.foot_contact_normal(), "foot_contact_normal");
  check.in_range(in.foot_contact_mu(), 0.0, std::numeric_limits<double>::max(), "foot_contact_mu");
  if (!check.ok()) return check.result();
  GroundTruth truth;
  truth.tick = in.header().tick();
  truth.p_WB = detail::from_msg(in.base_position());
  truth.q_WB = q_WB;
  truth.v_WB = detail::from_msg(in.base_linear_velocity());
  truth.w_WB_B = detail::from_msg(in.base_angular_velocity());
  truth.p_WC = detail::from_msg(in.com_position());
  truth.v_WC = detail::from_msg(in.com_velocity());
  truth.foot_contact = in.foot_contact();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    truth.p_WF[leg] = detail::from_msg(in.foot_position()[leg]);
    truth.f_W[leg] = detail::from_msg(in.foot_force()[leg]);
    truth.v_slip_W[leg] = detail::from_msg(in.foot_slip_velocity()[leg]);
    truth.n_contact_W[leg] = detail::from_msg(in.foot_contact_normal()[leg]);
  }
  truth.mu_contact = in.foot_contact_mu();
  out = truth;
  return {};
}

void to_msg(const Disturbance& in, msg::Disturbance& out) {
  out.body(in.body.data());
  detail::assign(out.force(), in.force_W);
  detail::assign(out.torque(), in.torque_W);
  out.duration_s(in.duration_s);
}

ConversionResult from_msg(const msg::Disturbance& in, Disturbance& out) {
  Checker check;
  check.finite(in.force(), "force");
  check.finite(in.torque(), "torque");
  check.in_range(in.duration_s(), 0.0, kMaxDisturbanceDuration_s, "duration_s");
  if (in.body().size() == 0) check.fail(ConversionStatus::kOutOfRange, "body");
  if (!check.ok()) return check.result();
  Disturbance disturbance;
  const std::size_t length = std::min(in.body().size(), disturbance.body.size() - 1);
  std::memcpy(disturbance.body.data(), in.body().c_str(), length);
  disturbance.body[length] = '\0';
  disturbance.force_W = detail::from_msg(in.force());
  disturbance.torque_W = detail::from_msg(in.torque());
  disturbance.duration_s = in.duration_s();
  out = disturbance;
  return {};
}

}  // namespace groove::runtime
