#pragma once
// The robot conventions every component shares: leg and joint order, fixed sizes.
// Legs in HyQ order LF, RF, LH, RH; joints per leg HAA, HFE, KFE; 12-vectors in that order.

#include <array>
#include <cstddef>
#include <string_view>

#include <Eigen/Core>

namespace groove {

inline constexpr int kNumLegs = 4;
inline constexpr int kJointsPerLeg = 3;
inline constexpr int kNumJoints = kNumLegs * kJointsPerLeg;

enum class Leg : int { LF = 0, RF = 1, LH = 2, RH = 3 };
enum class LegJoint : int { HAA = 0, HFE = 1, KFE = 2 };

inline constexpr std::array<Leg, kNumLegs> kLegs{Leg::LF, Leg::RF, Leg::LH, Leg::RH};
inline constexpr std::array<std::string_view, kNumLegs> kLegNames{"LF", "RF", "LH", "RH"};
inline constexpr std::array<std::string_view, kJointsPerLeg> kLegJointNames{"HAA", "HFE", "KFE"};

constexpr int index(Leg leg) { return static_cast<int>(leg); }
constexpr int joint_index(Leg leg, LegJoint joint) {
  return index(leg) * kJointsPerLeg + static_cast<int>(joint);
}
constexpr bool is_left(Leg leg) { return leg == Leg::LF || leg == Leg::LH; }
constexpr bool is_front(Leg leg) { return leg == Leg::LF || leg == Leg::RF; }

using JointVector = Eigen::Matrix<double, kNumJoints, 1>;
using LegVector = Eigen::Matrix<double, kJointsPerLeg, 1>;
using FootForces = std::array<Eigen::Vector3d, kNumLegs>;
using FootPositions = std::array<Eigen::Vector3d, kNumLegs>;
using FootFlags = std::array<bool, kNumLegs>;

// Eigen leaves fixed-size vectors uninitialised: every per-foot array starts from this.
inline std::array<Eigen::Vector3d, kNumLegs> zero_per_foot() {
  std::array<Eigen::Vector3d, kNumLegs> values;
  for (auto& v : values) v.setZero();
  return values;
}

}  // namespace groove
