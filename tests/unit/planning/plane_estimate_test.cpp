// Terrain planes from footholds: a synthetic 50° V-groove with noisy footholds (each wall is
// recovered within 1°), the degenerate cases (collinear footholds keep the prior's lean), and the
// sliding window.
#include "groove/planning/plane_estimate.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "groove/planning/crawl_planner.hpp"
#include "groove/testing/allocation_counter.hpp"

namespace groove::planning {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) / kDeg;
}

// The V-groove of deploy/config/terrain_vgroove50.yaml: bottom 0.30 m wide at z = 0, walls at 50°.
struct Wall {
  double sign;  // +1 left (y > 0), −1 right
  Eigen::Vector3d normal() const { return {0.0, -sign * std::sin(50 * kDeg), std::cos(50 * kDeg)}; }
  // Foot centre (radius r) on the wall at (x, y).
  Eigen::Vector3d foot(double x, double y, double r = 0.02175) const {
    const double z_surface = (sign * y - 0.15) * std::tan(50 * kDeg);
    return Eigen::Vector3d(x, y, z_surface) + r * normal();
  }
};

// Footholds as the crawl makes them while estimating: the side's front and hind feet stepping
// 0.2 m at a time, alternately up and down the wall by the planner's default probe offset, with
// Gaussian noise of sigma_m on each coordinate.
std::vector<Eigen::Vector3d> crawl_footholds(const Wall& wall, int steps, double sigma_m, std::mt19937& rng) {
  const double probe_m = CrawlConfig{}.lateral_probe_m;
  std::normal_distribution<double> noise(0.0, sigma_m);
  std::vector<Eigen::Vector3d> points;
  const double y0 = wall.sign * 0.3233;
  points.push_back(wall.foot(0.3674, y0));
  points.push_back(wall.foot(-0.3674, y0));
  for (int k = 0; k < steps; ++k) {
    const double probe = (k % 2 == 0 ? 1.0 : -1.0) * wall.sign * probe_m;
    points.push_back(wall.foot(-0.3674 + 0.2 * (k + 1), y0 + probe));
    points.push_back(wall.foot(0.3674 + 0.2 * (k + 1), y0 + probe));
  }
  for (auto& p : points) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  return points;
}

TEST(PlaneEstimate, RecoversEachWallOfA50DegreeGrooveWithin1Degree) {
  std::mt19937 rng(2024);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    for (const Wall wall : {Wall{1.0}, Wall{-1.0}}) {
      // The planner's defaults: window and spread threshold.
      SidePlaneEstimator estimator;
      estimator.reset(CrawlConfig{}.plane_window, CrawlConfig{}.plane_min_spread_m);
      // 1 mm of noise per coordinate: well above joint-encoder error, of the order of the foot
      // sphere's load-dependent penetration. Six cycles: the window is full.
      for (const auto& p : crawl_footholds(wall, 12, 0.001, rng)) estimator.add(p);
      ASSERT_EQ(estimator.estimate().kind, PlaneFitKind::kPlane);
      worst = std::max(worst, angle_deg(estimator.estimate().n_W, wall.normal()));
    }
  }
  EXPECT_LT(worst, 1.0) << "worst normal error over 400 walls [deg]";
  RecordProperty("worst_wall_normal_error_deg", std::to_string(worst));
}

TEST(PlaneEstimate, ExactPointsGiveTheExactPlane) {
  const Wall left{1.0};
  std::mt19937 rng(1);
  const auto points = crawl_footholds(left, 2, 0.0, rng);
  const PlaneFit fit = fit_plane(points, Eigen::Vector3d::UnitZ(), 0.01);
  ASSERT_EQ(fit.kind, PlaneFitKind::kPlane);
  EXPECT_LT(angle_deg(fit.n_W, left.normal()), 1e-7);
  EXPECT_LT(fit.rms_residual_m, 1e-12);
  // The plane passes through the points (the foot-centre plane).
  EXPECT_NEAR((points[3] - fit.p_W).dot(fit.n_W), 0.0, 1e-12);
}

TEST(PlaneEstimate, CollinearFootholdsKeepThePriorsLean) {
  // Straight along the wall without probing: only the groove's direction is known. The plane
  // contains that line and leans as the prior does.
  const Wall left{1.0};
  std::vector<Eigen::Vector3d> line;
  for (int k = 0; k < 5; ++k) line.push_back(left.foot(-0.4 + 0.2 * k, 0.3233));
  const PlaneFit vertical_prior = fit_plane(line, Eigen::Vector3d::UnitZ(), 0.01);
  EXPECT_EQ(vertical_prior.kind, PlaneFitKind::kLine);
  EXPECT_LT(angle_deg(vertical_prior.n_W, Eigen::Vector3d::UnitZ()), 1e-9);
  const Eigen::Vector3d tilted = Eigen::Vector3d(0.3, -0.6, 0.7).normalized();
  const PlaneFit tilted_prior = fit_plane(line, tilted, 0.01);
  EXPECT_NEAR(tilted_prior.n_W.x(), 0.0, 1e-12) << "perpendicular to the line";
  EXPECT_NEAR(tilted_prior.n_W.norm(), 1.0, 1e-12);
  EXPECT_LT(angle_deg(tilted_prior.n_W, Eigen::Vector3d(0.0, -0.6, 0.7)), 1e-9);
}

TEST(PlaneEstimate, TooFewPointsReturnThePrior) {
  const Eigen::Vector3d prior = Eigen::Vector3d(0.0, -0.5, 1.0).normalized();
  EXPECT_EQ(fit_plane({}, prior, 0.01).kind, PlaneFitKind::kPrior);
  const std::vector<Eigen::Vector3d> one{Eigen::Vector3d(1, 2, 3)};
  const PlaneFit fit = fit_plane(one, prior, 0.01);
  EXPECT_EQ(fit.kind, PlaneFitKind::kPrior);
  EXPECT_TRUE(fit.n_W.isApprox(prior));
  EXPECT_TRUE(fit.p_W.isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(PlaneEstimate, WindowForgetsOldFootholds) {
  // Four footholds on flat ground, then the side walks onto a 20° ramp: once the window holds
  // only ramp footholds the estimate is the ramp's.
  SidePlaneEstimator estimator;
  estimator.reset(4, 0.01);
  for (const auto& p : {Eigen::Vector3d(0, 0.3, 0), Eigen::Vector3d(0.2, 0.35, 0), Eigen::Vector3d(0.4, 0.3, 0),
                        Eigen::Vector3d(0.6, 0.35, 0)}) {
    estimator.add(p);
  }
  EXPECT_LT(angle_deg(estimator.estimate().n_W, Eigen::Vector3d::UnitZ()), 1e-9);
  const Eigen::Vector3d ramp_n(-std::sin(20 * kDeg), 0.0, std::cos(20 * kDeg));
  const auto on_ramp = [](double x, double y) { return Eigen::Vector3d(x, y, (x - 0.7) * std::tan(20 * kDeg)); };
  for (int k = 0; k < 4; ++k) estimator.add(on_ramp(0.8 + 0.2 * k, k % 2 == 0 ? 0.3 : 0.35));
  EXPECT_EQ(estimator.size(), 4);
  EXPECT_LT(angle_deg(estimator.estimate().n_W, ramp_n), 1e-7);
}

TEST(PlaneEstimate, AddingAndFittingDoNotAllocate) {
  SidePlaneEstimator estimator;
  estimator.reset(SidePlaneEstimator::kMaxWindow, 0.01);
  const groove::testing::AllocationCounter counter;
  for (int k = 0; k < 40; ++k) estimator.add(Eigen::Vector3d(0.1 * k, 0.3 + 0.02 * (k % 3), 0.0));
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(estimator.size(), SidePlaneEstimator::kMaxWindow);
  EXPECT_EQ(estimator.estimate().kind, PlaneFitKind::kPlane);
}

}  // namespace
}  // namespace groove::planning
