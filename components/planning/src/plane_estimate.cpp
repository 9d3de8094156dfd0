#include "groove/planning/plane_estimate.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace groove::planning {
namespace {

// A unit vector perpendicular to u, as close to `preferred` as possible; the most vertical one if
// `preferred` is parallel to u.
Eigen::Vector3d perpendicular_towards(const Eigen::Vector3d& u, const Eigen::Vector3d& preferred) {
  Eigen::Vector3d n = preferred - preferred.dot(u) * u;
  if (n.norm() < 1e-6) {
    n = Eigen::Vector3d::UnitZ() - u.z() * u;
    if (n.norm() < 1e-6) n = Eigen::Vector3d::UnitX() - u.x() * u;
  }
  return n.normalized();
}

}  // namespace

PlaneFit fit_plane(std::span<const Eigen::Vector3d> points_W, const Eigen::Vector3d& prior_n_W,
                   double min_spread_m) {
  PlaneFit fit;
  fit.n_W = prior_n_W;
  if (points_W.empty()) return fit;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points_W) mean += p;
  mean /= static_cast<double>(points_W.size());
  fit.p_W = mean;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points_W) scatter += (p - mean) * (p - mean).transpose();
  scatter /= static_cast<double>(points_W.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  const Eigen::Vector3d lambda = eigen.eigenvalues().cwiseMax(0.0);  // ascending
  const double min_variance = min_spread_m * min_spread_m;
  if (points_W.size() >= 3 && lambda[1] >= min_variance) {
    fit.kind = PlaneFitKind::kPlane;
    fit.n_W = eigen.eigenvectors().col(0);
    if (fit.n_W.dot(prior_n_W) < 0.0) fit.n_W = -fit.n_W;
    fit.rms_residual_m = std::sqrt(lambda[0]);
  } else if (lambda[2] >= min_variance) {
    fit.kind = PlaneFitKind::kLine;
    fit.n_W = perpendicular_towards(eigen.eigenvectors().col(2), prior_n_W);
    fit.rms_residual_m = std::sqrt(lambda[0] + lambda[1]);
  }
  return fit;
}

void SidePlaneEstimator::reset(int window, double min_spread_m) {
  window_ = std::clamp(window, 3, kMaxWindow);
  min_spread_m_ = min_spread_m;
  count_ = 0;
  next_ = 0;
  prior_n_W_ = Eigen::Vector3d::UnitZ();
  estimate_ = PlaneFit{};
}

void SidePlaneEstimator::set_prior(const Eigen::Vector3d& n_W) {
  prior_n_W_ = n_W.normalized();
  refit();
}

void SidePlaneEstimator::add(const Eigen::Vector3d& p_W) {
  points_[static_cast<std::size_t>(next_)] = p_W;
  next_ = (next_ + 1) % window_;
  count_ = std::min(count_ + 1, window_);
  refit();
  prior_n_W_ = estimate_.n_W;
}

void SidePlaneEstimator::refit() {
  estimate_ = fit_plane(std::span<const Eigen::Vector3d>(points_.data(), static_cast<std::size_t>(count_)),
                        prior_n_W_, min_spread_m_);
  if (count_ == 0) estimate_.p_W.setZero();
}

}  // namespace groove::planning
