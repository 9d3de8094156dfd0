// Swing trajectories: continuity (the analytic velocity and acceleration are the derivatives of
// the position, and neither jumps), rest at both ends, lift-off and approach along the terrain
// normal, and clearance against a flat plane and a 50° wall.
#include "groove/planning/swing_trajectory.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace groove::planning {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Checks {
  double max_velocity_fd_error = 0.0;      // |v − Δp/Δt| (central)
  double max_acceleration_fd_error = 0.0;  // |a − Δv/Δt|
  double max_velocity_jump = 0.0;          // |v(t + dt) − v(t)|
  double max_acceleration_jump = 0.0;
  double min_height = 1e9;                 // along the plane normal, relative to the footholds' plane
  double max_height = -1e9;
  double min_height_while_moving_sideways = 1e9;
};

// Samples [0, T + T_search] at dt against the plane through P0 with normal n.
Checks check(const SwingTrajectory& swing, const Eigen::Vector3d& n, double dt) {
  Checks c;
  const SwingPlan& plan = swing.plan();
  const Eigen::Vector3d tangent = (plan.p_target_W - plan.p_start_W).normalized();
  SwingSample previous = swing.sample(0.0);
  for (double t = dt; t <= swing.search_end() - dt; t += dt) {
    const SwingSample s = swing.sample(t);
    const SwingSample before = swing.sample(t - 1e-6);
    const SwingSample after = swing.sample(t + 1e-6);
    c.max_velocity_fd_error = std::max(c.max_velocity_fd_error, (s.v_W - (after.p_W - before.p_W) / 2e-6).norm());
    c.max_acceleration_fd_error =
        std::max(c.max_acceleration_fd_error, (s.a_W - (after.v_W - before.v_W) / 2e-6).norm());
    c.max_velocity_jump = std::max(c.max_velocity_jump, (s.v_W - previous.v_W).norm());
    c.max_acceleration_jump = std::max(c.max_acceleration_jump, (s.a_W - previous.a_W).norm());
    if (t <= swing.swing_end()) {
      const double height = (s.p_W - plan.p_start_W).dot(n);
      c.min_height = std::min(c.min_height, height);
      c.max_height = std::max(c.max_height, height);
      if (std::abs(s.v_W.dot(tangent)) > 1e-3) {
        c.min_height_while_moving_sideways = std::min(c.min_height_while_moving_sideways, height);
      }
    }
    previous = s;
  }
  return c;
}

SwingPlan plan_on_plane(const Eigen::Vector3d& n, const Eigen::Vector3d& start, const Eigen::Vector3d& step) {
  SwingPlan plan;
  plan.p_start_W = start;
  plan.n_start_W = n;
  plan.p_target_W = start + step - step.dot(n) * n;  // on the plane
  plan.n_target_W = n;
  plan.height_m = 0.1;
  plan.duration_s = 0.8;
  plan.search_depth_m = 0.08;
  plan.search_duration_s = 3.0;
  return plan;
}

void expect_smooth_and_clear(const SwingPlan& plan, const Eigen::Vector3d& n) {
  SwingTrajectory swing;
  swing.plan(plan);
  constexpr double dt = 1e-3;
  const Checks c = check(swing, n, dt);
  EXPECT_LT(c.max_velocity_fd_error, 1e-5);
  EXPECT_LT(c.max_acceleration_fd_error, 1e-3);
  // C¹ (indeed C²): per-millisecond changes bounded by the peak acceleration and jerk times dt.
  EXPECT_LT(c.max_velocity_jump, 10.0 * dt);
  EXPECT_LT(c.max_acceleration_jump, 400.0 * dt);
  EXPECT_GE(c.min_height, -1e-12) << "the foot dips below the footholds' plane";
  EXPECT_NEAR(c.max_height, plan.height_m, 1e-9) << "clearance at mid-swing";
  EXPECT_GE(c.min_height_while_moving_sideways, 0.5 * plan.height_m - 1e-9);
  // At rest at lift-off, touch-down and the end of the search.
  EXPECT_LT(swing.sample(0.0).v_W.norm(), 1e-12);
  EXPECT_LT(swing.sample(swing.swing_end()).v_W.norm(), 1e-12);
  EXPECT_LT(swing.sample(swing.search_end()).v_W.norm(), 1e-12);
  EXPECT_TRUE(swing.sample(0.0).p_W.isApprox(plan.p_start_W, 1e-12));
  EXPECT_TRUE(swing.sample(swing.swing_end()).p_W.isApprox(plan.p_target_W, 1e-12));
  EXPECT_TRUE(swing.sample(swing.search_end()).p_W.isApprox(plan.p_target_W - plan.search_depth_m * n, 1e-12));
  // Lift-off and approach along the normal: the first and last fifth move along n only.
  for (const double t : {0.01, 0.05, 0.1, 0.15}) {
    const Eigen::Vector3d v_off = swing.sample(t).v_W;
    const Eigen::Vector3d v_on = swing.sample(plan.duration_s - t).v_W;
    EXPECT_GT(v_off.normalized().dot(n), 1.0 - 1e-12) << "t = " << t;
    EXPECT_LT(v_on.normalized().dot(n), -1.0 + 1e-12) << "t = " << plan.duration_s - t;
  }
}

TEST(SwingTrajectory, FlatGround) {
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  expect_smooth_and_clear(plan_on_plane(n, Eigen::Vector3d(-0.367, 0.323, 0.02175), Eigen::Vector3d(0.2, 0.0, 0.0)), n);
}

TEST(SwingTrajectory, FiftyDegreeWallLeavesAndApproachesTheWall) {
  // The left wall of the V-groove: rises towards +y, normal (0, −sin 50°, cos 50°).
  const Eigen::Vector3d n(0.0, -std::sin(50 * kDeg), std::cos(50 * kDeg));
  // A step along the groove and one up the wall.
  expect_smooth_and_clear(plan_on_plane(n, Eigen::Vector3d(0.367, 0.323, 0.24), Eigen::Vector3d(0.2, 0.0, 0.0)), n);
  expect_smooth_and_clear(plan_on_plane(n, Eigen::Vector3d(0.367, 0.323, 0.24), Eigen::Vector3d(0.2, 0.05, 0.06)), n);
  SwingTrajectory swing;
  swing.plan(plan_on_plane(n, Eigen::Vector3d(0.367, 0.323, 0.24), Eigen::Vector3d(0.2, 0.0, 0.0)));
  // Not the vertical: 50° away from it.
  EXPECT_NEAR(std::acos(swing.sample(0.05).v_W.normalized().z()), 50 * kDeg, 1e-9);
}

TEST(SwingTrajectory, BetweenTwoPlanesEachEndFollowsItsNormal) {
  // From flat ground onto a 30° ramp: lift-off along z, approach along the ramp's normal.
  const Eigen::Vector3d n0 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d n3(-std::sin(30 * kDeg), 0.0, std::cos(30 * kDeg));
  SwingPlan plan;
  plan.p_start_W = Eigen::Vector3d(0.0, 0.0, 0.02);
  plan.n_start_W = n0;
  plan.p_target_W = Eigen::Vector3d(0.2, 0.0, 0.08);
  plan.n_target_W = n3;
  plan.height_m = 0.1;
  plan.duration_s = 1.0;
  plan.search_depth_m = 0.05;
  plan.search_duration_s = 1.0;
  SwingTrajectory swing;
  swing.plan(plan);
  EXPECT_GT(swing.sample(0.05).v_W.normalized().dot(n0), 1.0 - 1e-12);
  EXPECT_LT(swing.sample(0.95).v_W.normalized().dot(n3), -1.0 + 1e-12);
  // Above each foothold's plane by at least its share of the clearance near each end.
  EXPECT_NEAR((swing.sample(0.5).p_W - 0.5 * (plan.p_start_W + plan.p_target_W)).dot(0.5 * (n0 + n3)),
              plan.height_m * 0.5 * (1.0 + n0.dot(n3)), 1e-9);
}

}  // namespace
}  // namespace groove::planning
