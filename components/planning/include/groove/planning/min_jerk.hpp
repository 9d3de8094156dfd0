#pragma once
// The minimum-jerk rest-to-rest profile every planned motion of the crawl is built from:
//   s(τ) = 10τ³ − 15τ⁴ + 6τ⁵,  τ = (t − t0) / T ∈ [0, 1],
// which goes from 0 to 1 with zero velocity and zero acceleration at both ends. Segments that
// start and end at rest therefore join into trajectories with continuous position, velocity and
// acceleration (C²), whatever their lengths and durations.

#include <algorithm>

namespace groove::planning {

struct ProfileSample {
  double s = 0.0;    // progress in [0, 1]
  double ds = 0.0;   // ds/dt [1/s]
  double dds = 0.0;  // d²s/dt² [1/s²]
};

// The profile at time t of a segment that starts at t0 and lasts duration_s (> 0) seconds. Before
// t0 it is 0 and after t0 + duration_s it is 1, both at rest.
inline ProfileSample min_jerk(double t, double t0, double duration_s) {
  const double tau = std::clamp((t - t0) / duration_s, 0.0, 1.0);
  const double tau2 = tau * tau;
  const double tau3 = tau2 * tau;
  ProfileSample p;
  p.s = tau3 * (10.0 - 15.0 * tau + 6.0 * tau2);
  p.ds = 30.0 * tau2 * (1.0 - 2.0 * tau + tau2) / duration_s;
  p.dds = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * tau2) / (duration_s * duration_s);
  return p;
}

// Peak of ds/dt over a segment: 1.875 / T (at τ = ½).
inline constexpr double kMinJerkPeakRate = 1.875;

}  // namespace groove::planning
