#pragma once
// The swing-foot trajectory of one step, in world coordinates: lift-off along the terrain normal
// at the old foothold, transfer, approach along the normal at the new foothold, then (if no
// touch-down was detected by then) a bounded search further along the normal.
//
// With P0 the foot centre at lift-off, n0 the unit terrain normal there, P3 the target foot centre
// and n3 the normal at the target, h the step height:
//   p(t) = (1 − σ(t)) (P0 + z(t) n0) + σ(t) (P3 + z(t) n3)                      0 ≤ t ≤ T
//   z(t) = h (s_lift(t) − s_lower(t))     s_lift over [0, 0.4 T], s_lower over [0.6 T, T]
//   σ(t) = s_transfer(t)                  over [0.2 T, 0.8 T]
//   p(t) = P3 − d(t) n3,  d = D s_search(t)   over [T, T + T_search]            (search)
// every s a minimum-jerk profile (min_jerk.hpp). So:
//   - the foot starts and ends at rest, and p, v, a are continuous (C²) over the whole swing and
//     into the search;
//   - for t < 0.2 T the foot moves along n0 only and for t > 0.8 T along −n3 only: on a wall it
//     leaves and approaches the wall, not the vertical;
//   - on a planar terrain through P0 and P3 with normal n0 = n3 = n, the foot's height above the
//     terrain along n is exactly z(t) ≥ 0: it never dips below the footholds' plane, clears it by
//     h on [0.4 T, 0.6 T], and is above 0.5 h whenever it moves sideways.
// Allocation-free; plan() and sample() never throw.

#include <Eigen/Core>

namespace groove::planning {

struct SwingSample {
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};  // foot centre [m]
  Eigen::Vector3d v_W{Eigen::Vector3d::Zero()};  // [m/s]
  Eigen::Vector3d a_W{Eigen::Vector3d::Zero()};  // [m/s²]
};

struct SwingPlan {
  Eigen::Vector3d p_start_W{Eigen::Vector3d::Zero()};   // P0, foot centre at lift-off [m]
  Eigen::Vector3d n_start_W{Eigen::Vector3d::UnitZ()};  // n0, unit
  Eigen::Vector3d p_target_W{Eigen::Vector3d::Zero()};  // P3 [m]
  Eigen::Vector3d n_target_W{Eigen::Vector3d::UnitZ()}; // n3, unit
  double height_m = 0.1;         // h, clearance along the normals at mid-swing
  double duration_s = 1.0;       // T > 0
  double search_depth_m = 0.05;  // D ≥ 0, how far past P3 along −n3 the search goes
  double search_duration_s = 1.0;  // T_search > 0
};

class SwingTrajectory {
 public:
  // Fractions of T that bound the three profiles (see the header comment).
  static constexpr double kLiftEnd = 0.4;
  static constexpr double kTransferStart = 0.2;
  static constexpr double kTransferEnd = 0.8;
  static constexpr double kLowerStart = 0.6;

  void plan(const SwingPlan& plan) { plan_ = plan; }
  const SwingPlan& plan() const { return plan_; }

  // t: time since lift-off [s]; clamped to [0, T + T_search].
  SwingSample sample(double t) const;
  // End of the nominal swing and of the search [s after lift-off].
  double swing_end() const { return plan_.duration_s; }
  double search_end() const { return plan_.duration_s + plan_.search_duration_s; }

 private:
  SwingPlan plan_;
};

}  // namespace groove::planning
