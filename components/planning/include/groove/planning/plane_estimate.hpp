#pragma once
// On-line terrain planes from footholds, for a planner that has no terrain description.
//
// Each side of the robot (left feet LF, LH; right feet RF, RH) keeps its own plane, estimated from
// that side's recent foothold samples (foot centres at touch-down, and where a stance foot has
// slid to; world frame): on a V-groove each wall is a plane of its own. A foot's centre lies on
// the terrain offset by the foot radius along its normal, so the samples' plane has the terrain's
// normal.
//
// fit_plane (least squares, total: the plane minimising the sum of squared distances):
//   c = mean of the points,  C = Σ (p − c)(p − c)ᵀ / N  with eigenvalues λ0 ≤ λ1 ≤ λ2.
//   - kPlane: N ≥ 3 and √λ1 ≥ min_spread_m (the points span two directions): n = the eigenvector
//     of λ0, signed to agree with the prior.
//   - kLine: √λ2 ≥ min_spread_m but not √λ1 (two points, or collinear ones): the points fix only
//     a line u (the eigenvector of λ2); the plane contains u and leans as the prior does:
//     n = normalize(prior − (prior·u) u).
//   - kPrior: fewer than two distinct points: n = prior.
// The prior is the side's previous estimate; before the first one, the direction of the measured
// contact forces of that side's stance feet (when they carry at least a threshold), else the
// vertical.
//
// Why the footholds must span two directions: walking straight along a V-groove, the footholds of
// one side lie on a line along the groove, so they fix the wall's direction but not its slope; the
// contact force direction only bounds the slope (a static force can be anywhere inside the
// friction cone). The crawl planner therefore, when it estimates, moves each foot's target
// alternately up and down the wall by a probe offset (CrawlConfig::lateral_probe_m): after the
// first step of a side its footholds span the wall. Feet that slide down a wall (while the prior
// is wrong) span it too.

#include <array>
#include <cstdint>
#include <span>

#include <Eigen/Core>

namespace groove::planning {

enum class PlaneFitKind : std::uint8_t { kPrior = 0, kLine = 1, kPlane = 2 };

struct PlaneFit {
  PlaneFitKind kind = PlaneFitKind::kPrior;
  Eigen::Vector3d n_W{Eigen::Vector3d::UnitZ()};     // unit normal
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};      // a point on the plane (the points' mean) [m]
  double rms_residual_m = 0.0;                       // RMS distance of the points from the plane
};

// prior_n_W: unit. min_spread_m > 0: the standard deviation along a direction below which the
// points are taken not to extend along it. Allocation-free.
PlaneFit fit_plane(std::span<const Eigen::Vector3d> points_W, const Eigen::Vector3d& prior_n_W,
                   double min_spread_m);

// The plane of one side of the robot from its last `window` footholds.
class SidePlaneEstimator {
 public:
  static constexpr int kMaxWindow = 16;

  // window in [3, kMaxWindow]; min_spread_m > 0. Forgets every foothold; the prior becomes the
  // vertical.
  void reset(int window, double min_spread_m);
  // Sets the prior used until (and unless) the footholds determine the plane. Unit.
  void set_prior(const Eigen::Vector3d& n_W);
  // Adds a foothold (the oldest drops out of a full window) and refits; the result becomes the
  // prior of the next fit.
  void add(const Eigen::Vector3d& p_W);

  const PlaneFit& estimate() const { return estimate_; }
  int size() const { return count_; }

 private:
  void refit();

  std::array<Eigen::Vector3d, kMaxWindow> points_{};
  int window_ = kMaxWindow;
  int count_ = 0;
  int next_ = 0;
  double min_spread_m_ = 0.01;
  Eigen::Vector3d prior_n_W_{Eigen::Vector3d::UnitZ()};
  PlaneFit estimate_;
};

}  // namespace groove::planning
