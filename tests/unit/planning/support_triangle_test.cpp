// Support-triangle margins and the nearest point with a margin, against brute-force geometry.
#include "groove/planning/support_triangle.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace groove::planning {
namespace {

// Distance from p to the segment ab.
double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double s = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (a + s * (b - a) - p).norm();
}

bool inside(const Eigen::Vector2d& p, const Triangle2& t) {
  const auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d0 = cross(t[1] - t[0], p - t[0]);
  const double d1 = cross(t[2] - t[1], p - t[1]);
  const double d2 = cross(t[0] - t[2], p - t[2]);
  return (d0 >= 0 && d1 >= 0 && d2 >= 0) || (d0 <= 0 && d1 <= 0 && d2 <= 0);
}

Triangle2 random_triangle(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  return {Eigen::Vector2d(u(rng), u(rng)), Eigen::Vector2d(u(rng), u(rng)), Eigen::Vector2d(u(rng), u(rng))};
}

TEST(SupportTriangle, MarginIsTheDistanceToTheBoundaryInside) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Triangle2 t = random_triangle(rng);
    if (inradius(t) < 1e-3) continue;
    const Eigen::Vector2d p(u(rng), u(rng));
    const double boundary = std::min({segment_distance(p, t[0], t[1]), segment_distance(p, t[1], t[2]),
                                      segment_distance(p, t[2], t[0])});
    const double margin = support_margin(p, t);
    if (inside(p, t)) {
      EXPECT_NEAR(margin, boundary, 1e-12);
    } else {
      EXPECT_LT(margin, 0.0);
    }
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(SupportTriangle, VertexOrderDoesNotMatter) {
  const Triangle2 ccw{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  const Triangle2 cw{Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 0)};
  const Eigen::Vector2d p(0.2, 0.3);
  EXPECT_NEAR(support_margin(p, ccw), 0.2, 1e-15);
  EXPECT_NEAR(support_margin(p, cw), 0.2, 1e-15);
}

TEST(SupportTriangle, IncenterHasTheInradiusAsMargin) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const Triangle2 t = random_triangle(rng);
    if (inradius(t) < 1e-3) continue;
    EXPECT_NEAR(support_margin(incenter(t), t), inradius(t), 1e-12);
  }
  // 3-4-5 right triangle: r = (a + b − c) / 2 = 1.
  const Triangle2 right{Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 0), Eigen::Vector2d(0, 4)};
  EXPECT_NEAR(inradius(right), 1.0, 1e-15);
  EXPECT_TRUE(incenter(right).isApprox(Eigen::Vector2d(1, 1)));
}

// The nearest point with margin m is the projection of p onto the convex set of points with that
// margin: it has the margin, and no point of a fine grid with the margin is closer or lies beyond
// it ((p − x*)·(x − x*) ≤ 0 for every such x, the projection's variational inequality).
TEST(SupportTriangle, NearestPointWithMarginIsTheProjection) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  int checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Triangle2 t = random_triangle(rng);
    const double r = inradius(t);
    if (r < 0.05) continue;
    const double margin = 0.5 * r;
    const Eigen::Vector2d p(u(rng), u(rng));
    Eigen::Vector2d best;
    ASSERT_TRUE(nearest_point_with_margin(p, t, margin, best));
    EXPECT_GE(support_margin(best, t), margin - 1e-12);
    double worst_inequality = -std::numeric_limits<double>::infinity();
    double grid_best = std::numeric_limits<double>::infinity();
    constexpr int kGrid = 300;
    for (int i = 0; i <= kGrid; ++i) {
      for (int j = 0; j <= kGrid; ++j) {
        const Eigen::Vector2d x(-0.5 + i / static_cast<double>(kGrid), -0.5 + j / static_cast<double>(kGrid));
        if (support_margin(x, t) < margin) continue;
        grid_best = std::min(grid_best, (x - p).norm());
        worst_inequality = std::max(worst_inequality, (p - best).dot(x - best));
      }
    }
    EXPECT_LE((best - p).norm(), grid_best + 1e-12);
    EXPECT_LE(worst_inequality, 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(SupportTriangle, PointsWithTheMarginAreKept) {
  const Triangle2 t{Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 0), Eigen::Vector2d(0, 4)};
  Eigen::Vector2d out;
  ASSERT_TRUE(nearest_point_with_margin(Eigen::Vector2d(1.0, 1.2), t, 0.5, out));
  EXPECT_TRUE(out.isApprox(Eigen::Vector2d(1.0, 1.2)));
}

TEST(SupportTriangle, MarginAboveTheInradiusFallsBackToTheIncenter) {
  const Triangle2 t{Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 0), Eigen::Vector2d(0, 4)};
  Eigen::Vector2d out;
  EXPECT_FALSE(nearest_point_with_margin(Eigen::Vector2d(5.0, 5.0), t, 1.0, out));
  EXPECT_TRUE(out.isApprox(Eigen::Vector2d(1, 1)));
  const Triangle2 flat{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0)};
  EXPECT_FALSE(nearest_point_with_margin(Eigen::Vector2d(0, 1), flat, 0.01, out));
  EXPECT_EQ(support_margin(Eigen::Vector2d(0, 1), flat), -std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace groove::planning
