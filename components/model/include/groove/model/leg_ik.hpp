#pragma once
// Closed-form inverse kinematics of HyQ-type 3-DoF legs: HAA, then HFE perpendicular to it, then
// KFE parallel to HFE (any offsets between the joints). The geometry is read from the model at
// q = 0 through the joint map, so the same code serves any robot with that leg layout.
//
// Input: the foot frame origin p_BF in the base frame [m]. Output: (HAA, HFE, KFE) [rad] and a
// status; never throws once constructed. Of the two knee solutions, `knee` picks the direction
// of bending: kForward is the one that, from the straight leg at HAA = HFE = 0, moves the knee
// ahead (+x of the base) of the line from the HFE joint to the foot. For HyQ, kBackward is
// KFE < 0 and kForward KFE > 0; it stands with its front knees pointing backward and its hind
// knees forward: kInwardKnees. Of the two HAA solutions the one the leg hangs on at q = 0 is
// preferred, unless only the other respects the joint limits.

#include <array>

#include <Eigen/Core>

#include "groove/model/joint_map.hpp"
#include "groove/model/model.hpp"
#include "groove/types/robot.hpp"

namespace groove::model {

enum class KneeDirection { kBackward, kForward };

inline constexpr std::array<KneeDirection, kNumLegs> kInwardKnees{
    KneeDirection::kBackward, KneeDirection::kBackward, KneeDirection::kForward, KneeDirection::kForward};

enum class IkStatus {
  kOk,
  kUnreachable,    // out of the leg's workspace: q places the foot as close as the leg allows
  kOutsideLimits,  // exact solution, but outside the joint position limits
};

struct LegIkResult {
  LegVector q = LegVector::Zero();  // HAA, HFE, KFE [rad], each wrapped to (-pi, pi]
  IkStatus status = IkStatus::kOk;
};

class LegIk {
 public:
  // Throws std::invalid_argument naming the leg if its joints are not a HAA-HFE-KFE chain ending
  // at the foot frame with that axis layout, or a joint is not revolute.
  LegIk(const Model& model, const JointMap& map);

  LegIkResult solve(Leg leg, const Eigen::Vector3d& p_BF, KneeDirection knee) const;

 private:
  struct Geometry {
    Eigen::Vector3d p_BH;  // HAA joint origin, base frame
    Eigen::Vector3d a;     // HAA axis
    Eigen::Vector3d b;     // HFE axis at HAA = 0
    Eigen::Vector3d c;     // a × b
    Eigen::Vector3d d1;    // HAA origin -> HFE origin at q = 0
    Eigen::Vector2d U2;    // HFE -> KFE in the (c, a) leg plane at q = 0
    Eigen::Vector2d U3;    // KFE -> foot in the (c, a) leg plane at q = 0
    double y0;             // constant b-component of the foot relative to the HAA origin
    double z_sign;         // side of the HAA axis the leg hangs on (c component sign)
    double knee_sign;      // +1 if the KFE axis is +b, -1 if -b
    double forward_bend;   // sign of the planar knee bend that points the knee forward
    std::array<double, 3> lower;
    std::array<double, 3> upper;
  };
  static LegIkResult solve_branch(const Geometry& g, const Eigen::Vector3d& p_BF, double z_sign,
                                  double bend);

  std::array<Geometry, kNumLegs> legs_;
};

}  // namespace groove::model
