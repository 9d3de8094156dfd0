#include "groove/model/leg_ik.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "groove/model/configuration.hpp"
#include "groove/model/data.hpp"
#include "groove/model/kinematics.hpp"

namespace groove::model {
namespace {

constexpr double kAxisTolerance = 1e-9;

double wrap_angle(double angle) {
  angle = std::remainder(angle, 2.0 * std::numbers::pi);
  return angle <= -std::numbers::pi ? angle + 2.0 * std::numbers::pi : angle;
}

double angle_of(const Eigen::Vector2d& x) { return std::atan2(x.y(), x.x()); }

Eigen::Vector2d rotated(const Eigen::Vector2d& x, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {c * x.x() - s * x.y(), s * x.x() + c * x.y()};
}

}  // namespace

LegIk::LegIk(const Model& model, const JointMap& map) {
  Data data(model);
  forward_kinematics(model, data, neutral(model));
  // At the neutral configuration the base frame is the world frame.
  for (Leg leg : kLegs) {
    const std::string leg_name(kLegNames[index(leg)]);
    auto fail = [&](const std::string& problem) {
      throw std::invalid_argument("leg IK, leg " + leg_name + ": " + problem);
    };
    std::array<const Joint*, 3> joints{};
    std::array<Eigen::Vector3d, 3> origin;
    std::array<Eigen::Vector3d, 3> axis;
    Geometry& g = legs_[index(leg)];
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const Joint& joint = model.joints()[map.model_joint(joint_index(leg, static_cast<LegJoint>(j)))];
      if (joint.type == JointType::kPrismatic) fail("joint '" + joint.name + "' is not revolute");
      joints[j] = &joint;
      const Body& body = model.bodies()[joint.body];
      origin[j] = data.X_WB[joint.body].p;
      axis[j] = data.X_WB[joint.body].R * body.axis;
      g.lower[j] = joint.lower;
      g.upper[j] = joint.upper;
    }
    const Frame& foot = model.frames()[map.foot_frame(leg)];
    if (model.bodies()[joints[1]->body].parent != joints[0]->body ||
        model.bodies()[joints[2]->body].parent != joints[1]->body || foot.body != joints[2]->body) {
      fail("HAA, HFE, KFE and the foot frame are not one chain");
    }
    g.p_BH = origin[0];
    g.a = axis[0];
    g.b = axis[1];
    if (std::abs(g.a.dot(g.b)) > kAxisTolerance) fail("the HFE axis is not perpendicular to HAA");
    if (g.b.cross(axis[2]).norm() > kAxisTolerance) fail("the KFE axis is not parallel to HFE");
    g.knee_sign = g.b.dot(axis[2]) > 0.0 ? 1.0 : -1.0;
    g.c = g.a.cross(g.b);
    const Eigen::Vector3d p_foot = frame_pose(model, data, map.foot_frame(leg)).p;
    g.d1 = origin[1] - origin[0];
    const Eigen::Vector3d u2 = origin[2] - origin[1];
    const Eigen::Vector3d u3 = p_foot - origin[2];
    g.U2 = {g.c.dot(u2), g.a.dot(u2)};
    g.U3 = {g.c.dot(u3), g.a.dot(u3)};
    if (g.U2.norm() < kAxisTolerance || g.U3.norm() < kAxisTolerance) fail("a leg segment has no length");
    g.y0 = g.b.dot(g.d1 + u2 + u3);
    g.z_sign = g.c.dot(g.d1 + u2 + u3) >= 0.0 ? 1.0 : -1.0;
    // Which way of bending the knee puts it ahead (+x) of the HFE -> foot line, at HAA = HFE = 0.
    const double relative = 0.5 - (angle_of(g.U3) - angle_of(g.U2));
    const Eigen::Vector2d W = g.U2 + rotated(g.U3, relative);
    const Eigen::Vector2d normal(-W.y(), W.x());
    const Eigen::Vector2d forward(g.c.x(), g.a.x());
    const double side = g.U2.dot(normal) * forward.dot(normal);
    if (std::abs(side) < kAxisTolerance) fail("the knee bends sideways, not forward or backward");
    g.forward_bend = side > 0.0 ? 1.0 : -1.0;
  }
}

LegIkResult LegIk::solve(Leg leg, const Eigen::Vector3d& p_BF, KneeDirection knee) const {
  const Geometry& g = legs_[index(leg)];
  const double bend = knee == KneeDirection::kForward ? g.forward_bend : -g.forward_bend;
  // Two HAA angles place the leg plane through the target; prefer the one the leg hangs on at
  // q = 0, unless only the other respects the joint limits.
  const LegIkResult nominal = solve_branch(g, p_BF, g.z_sign, bend);
  if (nominal.status == IkStatus::kOk) return nominal;
  const LegIkResult other = solve_branch(g, p_BF, -g.z_sign, bend);
  return other.status == IkStatus::kOk ? other : nominal;
}

LegIkResult LegIk::solve_branch(const Geometry& g, const Eigen::Vector3d& p_BF, double z_sign, double bend) {
  LegIkResult result;
  bool reachable = true;

  // HAA: rotating about a turns the foot's (b, c) components from (y0, z) into the target's.
  const Eigen::Vector3d p = p_BF - g.p_BH;
  const double pb = g.b.dot(p);
  const double pc = g.c.dot(p);
  double z_sq = pb * pb + pc * pc - g.y0 * g.y0;
  if (z_sq < 0.0) {
    reachable = false;
    z_sq = 0.0;
  }
  const double z = z_sign * std::sqrt(z_sq);
  const double q_haa = std::atan2(pc, pb) - std::atan2(z, g.y0);

  // The target in the leg plane with HAA undone (coordinates along c and a), relative to HFE.
  const double ch = std::cos(q_haa);
  const double sh = std::sin(q_haa);
  const Eigen::Vector2d W(-sh * pb + ch * pc - g.c.dot(g.d1), g.a.dot(p) - g.a.dot(g.d1));

  const double l2 = g.U2.norm();
  const double l3 = g.U3.norm();
  double cos_knee = (W.squaredNorm() - l2 * l2 - l3 * l3) / (2.0 * l2 * l3);
  if (cos_knee > 1.0 || cos_knee < -1.0) {
    reachable = false;
    cos_knee = std::clamp(cos_knee, -1.0, 1.0);
  }
  // Planar rotation of the lower leg relative to its q = 0 direction.
  const double relative = bend * std::acos(cos_knee) - (angle_of(g.U3) - angle_of(g.U2));
  const double q_kfe = g.knee_sign * relative;
  const double q_hfe = angle_of(W) - angle_of(g.U2 + rotated(g.U3, relative));

  result.q << wrap_angle(q_haa), wrap_angle(q_hfe), wrap_angle(q_kfe);
  if (!reachable) {
    result.status = IkStatus::kUnreachable;
    return result;
  }
  for (int j = 0; j < kJointsPerLeg; ++j) {
    if (result.q[j] < g.lower[j] || result.q[j] > g.upper[j]) result.status = IkStatus::kOutsideLimits;
  }
  return result;
}

}  // namespace groove::model
