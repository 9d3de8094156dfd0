#include "groove/planning/support_triangle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace groove::planning {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Twice the signed area: > 0 for counter-clockwise vertices.
double twice_area(const Triangle2& t) { return cross(t[1] - t[0], t[2] - t[0]); }

Eigen::Vector2d nearest_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return a + s * ab;
}

}  // namespace

double support_margin(const Eigen::Vector2d& p, const Triangle2& triangle) {
  const double area2 = twice_area(triangle);
  if (std::abs(area2) < 1e-12) return -std::numeric_limits<double>::infinity();
  const double orientation = area2 > 0.0 ? 1.0 : -1.0;
  double margin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d& a = triangle[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& b = triangle[static_cast<std::size_t>((i + 1) % 3)];
    // Left of a→b is inside for counter-clockwise vertices.
    margin = std::min(margin, orientation * cross(b - a, p - a) / (b - a).norm());
  }
  return margin;
}

double inradius(const Triangle2& t) {
  const double perimeter = (t[1] - t[0]).norm() + (t[2] - t[1]).norm() + (t[0] - t[2]).norm();
  return perimeter > 0.0 ? std::abs(twice_area(t)) / perimeter : 0.0;
}

Eigen::Vector2d incenter(const Triangle2& t) {
  // Vertices weighted by the lengths of the opposite sides.
  const double a = (t[2] - t[1]).norm();
  const double b = (t[0] - t[2]).norm();
  const double c = (t[1] - t[0]).norm();
  const double perimeter = a + b + c;
  if (!(perimeter > 0.0) || std::abs(twice_area(t)) < 1e-12) return (t[0] + t[1] + t[2]) / 3.0;
  return (a * t[0] + b * t[1] + c * t[2]) / perimeter;
}

bool nearest_point_with_margin(const Eigen::Vector2d& p, const Triangle2& triangle, double margin_m,
                               Eigen::Vector2d& out) {
  const double r = inradius(triangle);
  const Eigen::Vector2d centre = incenter(triangle);
  if (!(margin_m < r)) {
    out = centre;
    return false;
  }
  // Points with margin ≥ m form the triangle scaled by (r − m)/r about the incenter.
  const double scale = (r - margin_m) / r;
  Triangle2 inset;
  for (std::size_t i = 0; i < 3; ++i) inset[i] = centre + scale * (triangle[i] - centre);
  if (support_margin(p, inset) >= 0.0) {
    out = p;
    return true;
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector2d candidate = nearest_on_segment(p, inset[i], inset[(i + 1) % 3]);
    const double distance = (candidate - p).squaredNorm();
    if (distance < best) {
      best = distance;
      out = candidate;
    }
  }
  return true;
}

}  // namespace groove::planning
