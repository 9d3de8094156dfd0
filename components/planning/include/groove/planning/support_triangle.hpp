#pragma once
// Static stability of a quasi-static crawl: the projection of the CoM along gravity (its world
// x, y) must lie inside the support triangle of the three stance feet, a margin away from every
// edge. Everything here is 2-D, in world x, y [m], allocation-free.

#include <array>

#include <Eigen/Core>

namespace groove::planning {

using Triangle2 = std::array<Eigen::Vector2d, 3>;

// Signed distance [m] of p from the nearest edge line of the triangle: positive inside, negative
// outside (then it is minus the distance to the nearest edge line, not to the triangle). The
// vertex order does not matter. A degenerate triangle (collinear vertices) gives −∞.
double support_margin(const Eigen::Vector2d& p, const Triangle2& triangle);

// Radius [m] and centre of the largest circle inside the triangle: the largest margin any point
// can have. 0 and the centroid for a degenerate triangle.
double inradius(const Triangle2& triangle);
Eigen::Vector2d incenter(const Triangle2& triangle);

// The point nearest to p whose margin is at least margin_m (the triangle shrunk by margin_m
// about its incenter, which is the set of such points). If margin_m ≥ inradius no point has that
// margin: returns false and sets `out` to the incenter (the largest margin there is).
bool nearest_point_with_margin(const Eigen::Vector2d& p, const Triangle2& triangle, double margin_m,
                               Eigen::Vector2d& out);

}  // namespace groove::planning
