#include "groove/bridge/start_pose.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "groove/model/configuration.hpp"
#include "groove/model/data.hpp"
#include "groove/model/feet.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/leg_ik.hpp"

namespace groove::bridge {

namespace {

// A foot whose lift differs from the base's by less than this already stands on the terrain.
constexpr double kOnTerrain_m = 1e-9;
// Below this the support plane counts as level (the tilt axis is undefined).
constexpr double kLevel_rad = 1e-9;

std::string describe(const Eigen::Vector3d& v) {
  std::ostringstream text;
  text << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return text.str();
}

const char* to_string(model::IkStatus status) {
  switch (status) {
    case model::IkStatus::kOk: return "ok";
    case model::IkStatus::kUnreachable: return "out of the leg's reach";
    case model::IkStatus::kOutsideLimits: return "outside the joint limits";
  }
  return "unknown";
}

// The radius of the collision sphere centred on each foot frame.
std::array<double, kNumLegs> foot_radii(const model::Model& model, const model::JointMap& map, const std::string& name) {
  std::array<double, kNumLegs> radii{};
  for (const Leg leg : kLegs) {
    const model::Frame& foot = model.frames()[static_cast<std::size_t>(map.foot_frame(leg))];
    const auto& spheres = model.collision_spheres();
    const auto sphere = std::find_if(spheres.begin(), spheres.end(), [&](const model::CollisionSphere& s) {
      return s.body == foot.body && (s.p_BS - foot.X_BF.p).norm() < 1e-9;
    });
    if (sphere == spheres.end()) {
      throw std::invalid_argument(name + ": foot " + std::string(kLegNames[index(leg)]) + " (frame '" + foot.name +
                                  "') has no collision sphere centred on it");
    }
    radii[static_cast<std::size_t>(index(leg))] = sphere->radius;
  }
  return radii;
}

// Vertical lift of each foot sphere of the base pose (R_WB, origin at height 0) onto the terrain.
FootPositions lifted_feet(const terrain::Terrain& terrain, const FootPositions& p_BF, const std::array<double, kNumLegs>& radii,
                          const Eigen::Vector2d& p_WB_xy, const Eigen::Matrix3d& R_WB, const std::string& name,
                          std::array<double, kNumLegs>& lift_m) {
  FootPositions p_WF;
  for (const Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    p_WF[i] = Eigen::Vector3d(p_WB_xy.x(), p_WB_xy.y(), 0.0) + R_WB * p_BF[i];
    lift_m[i] = terrain.touchdown_lift_m(p_WF[i], radii[i]);
    if (!std::isfinite(lift_m[i])) {
      throw std::invalid_argument(name + ": foot " + std::string(kLegNames[i]) + " at x, y = (" +
                                  std::to_string(p_WF[i].x()) + ", " + std::to_string(p_WF[i].y()) +
                                  ") has no terrain below it");
    }
  }
  return p_WF;
}

}  // namespace

sim::InitialPose place_on_terrain(const model::Model& model, const model::JointMap& map, const terrain::Terrain& terrain,
                                  const sim::InitialPose& pose, double tilt_fraction, const std::string& name) {
  if (!(tilt_fraction >= 0.0 && tilt_fraction <= 1.0)) {
    throw std::invalid_argument(name + ".terrain_tilt_fraction = " + std::to_string(tilt_fraction) +
                                ": must be in [0, 1]");
  }
  const std::array<double, kNumLegs> radii = foot_radii(model, map, name);

  // Feet in the base frame with the given joints.
  model::Data data(model);
  Eigen::VectorXd q = model::neutral(model);
  map.set_positions(pose.q_rad, q);
  model::forward_kinematics(model, data, q);
  const FootPositions p_BF = model::foot_positions(model, data, map);

  // 1. Support plane z = a + b x + c y through the feet lowered onto the terrain.
  const Eigen::Vector3d& rpy = pose.rpy_rad;
  const Eigen::Matrix3d R_given = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
  std::array<double, kNumLegs> lift_m{};
  const FootPositions given = lifted_feet(terrain, p_BF, radii, pose.p_WB_xy_m, R_given, name, lift_m);
  Eigen::Matrix<double, kNumLegs, 3> M;
  Eigen::Matrix<double, kNumLegs, 1> z;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    M.row(static_cast<Eigen::Index>(i)) << 1.0, given[i].x(), given[i].y();
    z[static_cast<Eigen::Index>(i)] = given[i].z() + lift_m[i];
  }
  const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, kNumLegs, 3>> qr(M);
  if (qr.rank() < 3) throw std::invalid_argument(name + ": the feet are collinear: no support plane");
  const Eigen::Vector3d plane = qr.solve(z);
  const Eigen::Vector3d n_support = Eigen::Vector3d(-plane[1], -plane[2], 1.0).normalized();

  // 2. Base orientation.
  sim::InitialPose out = pose;
  Eigen::Matrix3d R_WB = R_given;
  const double tilt_rad = tilt_fraction * std::atan(std::hypot(plane[1], plane[2]));
  if (tilt_rad > kLevel_rad) {
    const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(n_support).normalized();
    R_WB = Eigen::AngleAxisd(tilt_rad, axis).toRotationMatrix() * R_given;
    // InitialPose's convention R = Rz(yaw) Ry(pitch) Rx(roll).
    out.rpy_rad = Eigen::Vector3d(std::atan2(R_WB(2, 1), R_WB(2, 2)),
                                  std::atan2(-R_WB(2, 0), std::hypot(R_WB(2, 1), R_WB(2, 2))),
                                  std::atan2(R_WB(1, 0), R_WB(0, 0)));
  }

  // 3. Footholds and base height.
  lifted_feet(terrain, p_BF, radii, pose.p_WB_xy_m, R_WB, name, lift_m);
  double base_lift_m = 0.0;
  for (const double lift : lift_m) base_lift_m += lift / kNumLegs;

  // 4. Joints.
  const model::LegIk ik(model, map);
  for (const Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    const double dz = lift_m[i] - base_lift_m;
    if (std::abs(dz) <= kOnTerrain_m) continue;
    const Eigen::Vector3d p_BF_target = p_BF[i] + R_WB.transpose() * Eigen::Vector3d(0.0, 0.0, dz);
    const LegVector given_q = pose.q_rad.segment<kJointsPerLeg>(kJointsPerLeg * index(leg));
    // Of the two knee bends, a solution within the limits first, then the one closer to the given
    // joints (bent the same way).
    const auto rank = [&](const model::LegIkResult& r) {
      return std::pair(r.status != model::IkStatus::kOk, (r.q - given_q).norm());
    };
    const model::LegIkResult backward = ik.solve(leg, p_BF_target, model::KneeDirection::kBackward);
    const model::LegIkResult forward = ik.solve(leg, p_BF_target, model::KneeDirection::kForward);
    const model::LegIkResult& best = rank(backward) <= rank(forward) ? backward : forward;
    if (best.status != model::IkStatus::kOk) {
      throw std::invalid_argument(name + ": leg " + std::string(kLegNames[i]) + " cannot put its foot on the terrain at " +
                                  describe(p_BF_target) + " m in the base frame (" + to_string(best.status) +
                                  "); try another terrain_tilt_fraction or base pose");
    }
    out.q_rad.segment<kJointsPerLeg>(kJointsPerLeg * index(leg)) = best.q;
  }
  return out;
}

}  // namespace groove::bridge
