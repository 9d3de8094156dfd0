#include "groove/planning/swing_trajectory.hpp"

#include <algorithm>

#include "groove/planning/min_jerk.hpp"

namespace groove::planning {

SwingSample SwingTrajectory::sample(double t) const {
  const SwingPlan& s = plan_;
  const double T = s.duration_s;
  SwingSample out;
  if (t > T) {
    const ProfileSample d = min_jerk(std::min(t, search_end()), T, s.search_duration_s);
    out.p_W = s.p_target_W - s.search_depth_m * d.s * s.n_target_W;
    out.v_W = -s.search_depth_m * d.ds * s.n_target_W;
    out.a_W = -s.search_depth_m * d.dds * s.n_target_W;
    return out;
  }
  t = std::max(t, 0.0);
  const ProfileSample lift = min_jerk(t, 0.0, kLiftEnd * T);
  const ProfileSample lower = min_jerk(t, kLowerStart * T, (1.0 - kLowerStart) * T);
  const ProfileSample sigma = min_jerk(t, kTransferStart * T, (kTransferEnd - kTransferStart) * T);
  const double z = s.height_m * (lift.s - lower.s);
  const double dz = s.height_m * (lift.ds - lower.ds);
  const double ddz = s.height_m * (lift.dds - lower.dds);
  // p = A + σ (B − A) with A = P0 + z n0 and B = P3 + z n3.
  const Eigen::Vector3d A = s.p_start_W + z * s.n_start_W;
  const Eigen::Vector3d B = s.p_target_W + z * s.n_target_W;
  const Eigen::Vector3d dA = dz * s.n_start_W;
  const Eigen::Vector3d dB = dz * s.n_target_W;
  const Eigen::Vector3d ddA = ddz * s.n_start_W;
  const Eigen::Vector3d ddB = ddz * s.n_target_W;
  out.p_W = A + sigma.s * (B - A);
  out.v_W = dA + sigma.ds * (B - A) + sigma.s * (dB - dA);
  out.a_W = ddA + sigma.dds * (B - A) + 2.0 * sigma.ds * (dB - dA) + sigma.s * (ddB - ddA);
  return out;
}

}  // namespace groove::planning
