#include "conversion_checks.hpp"

namespace groove::runtime {

using detail::Checker;

// Accepted deviation of a contact normal's length from 1.
constexpr double kNormalTolerance = 1e-3;
// Largest friction coefficient a planner may hand the controller.
constexpr double kMaxFrictionCoefficient = 2.0;

void to_msg(const PlannerReference& in, msg::PlannerReference& out) {
  out.header().tick(in.tick);
  out.mode(static_cast<msg::PlannerMode>(in.mode));
  out.gait_phase(in.gait_phase);
  detail::assign(out.com_position(), in.p_WC);
  detail::assign(out.com_velocity(), in.v_WC);
  detail::assign(out.com_acceleration(), in.a_WC);
  detail::assign(out.base_orientation(), in.q_WB);
  detail::assign(out.base_angular_velocity(), in.w_WB);
  detail::assign(out.base_angular_acceleration(), in.wd_WB);
  out.stance(in.stance);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    detail::assign(out.contact_normal()[leg], in.n_W[leg]);
    out.friction_coefficient()[leg] = in.mu[leg];
    out.load_fraction()[leg] = in.load_fraction[leg];
    detail::assign(out.foot_position()[leg], in.p_WF[leg]);
    detail::assign(out.foot_velocity()[leg], in.v_WF[leg]);
    detail::assign(out.foot_acceleration()[leg], in.a_WF[leg]);
  }
}

ConversionResult from_msg(const msg::PlannerReference& in, PlannerReference& out) {
  Checker check;
  check.enum_value(static_cast<unsigned>(in.mode()), 7, "mode");
  check.in_range(in.gait_phase(), 0.0, 1.0, "gait_phase");
  check.finite(in.com_position(), "com_position");
  check.finite(in.com_velocity(), "com_velocity");
  check.finite(in.com_acceleration(), "com_acceleration");
  const Eigen::Quaterniond q_WB = check.quaternion(in.base_orientation(), "base_orientation");
  check.finite(in.base_angular_velocity(), "base_angular_velocity");
  check.finite(in.base_angular_acceleration(), "base_angular_acceleration");
  check.finite(in.contact_normal(), "contact_normal");
  check.finite(in.foot_position(), "foot_position");
  check.finite(in.foot_velocity(), "foot_velocity");
  check.finite(in.foot_acceleration(), "foot_acceleration");
  check.finite(in.load_fraction(), "load_fraction");
  for (int leg = 0; leg < kNumLegs && check.ok(); ++leg) {
    if (!in.stance()[leg]) continue;
    check.in_range(in.friction_coefficient()[leg], 0.0, kMaxFrictionCoefficient, "friction_coefficient");
    if (!(in.load_fraction()[leg] > 0.0 && in.load_fraction()[leg] <= 1.0)) {
      check.fail(ConversionStatus::kOutOfRange, "load_fraction");
    }
    const double norm = detail::from_msg(in.contact_normal()[leg]).norm();
    if (std::abs(norm - 1.0) > kNormalTolerance) check.fail(ConversionStatus::kOutOfRange, "contact_normal");
  }
  if (!check.ok()) return check.result();
  PlannerReference reference;
  reference.tick = in.header().tick();
  reference.mode = static_cast<PlannerMode>(in.mode());
  reference.gait_phase = in.gait_phase();
  reference.p_WC = detail::from_msg(in.com_position());
  reference.v_WC = detail::from_msg(in.com_velocity());
  reference.a_WC = detail::from_msg(in.com_acceleration());
  reference.q_WB = q_WB;
  reference.w_WB = detail::from_msg(in.base_angular_velocity());
  reference.wd_WB = detail::from_msg(in.base_angular_acceleration());
  reference.stance = in.stance();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector3d n = detail::from_msg(in.contact_normal()[leg]);
    reference.n_W[leg] = in.stance()[leg] ? n.normalized() : n;
    reference.mu[leg] = in.friction_coefficient()[leg];
    reference.load_fraction[leg] = in.stance()[leg] ? in.load_fraction()[leg] : 1.0;
    reference.p_WF[leg] = detail::from_msg(in.foot_position()[leg]);
    reference.v_WF[leg] = detail::from_msg(in.foot_velocity()[leg]);
    reference.a_WF[leg] = detail::from_msg(in.foot_acceleration()[leg]);
  }
  out = reference;
  return {};
}

}  // namespace groove::runtime
