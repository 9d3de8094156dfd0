// The foothold model on its own: normals from a known terrain (and the fallback where it has no
// surface), the side planes from touch-downs and sliding stance feet, the lateral probe of the
// targets, and the planes kept over a reset that keeps them.
#include "groove/planning/foothold_model.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include <gtest/gtest.h>

#include "groove/model/joint_map.hpp"
#include "groove/model/urdf.hpp"
#include "perfect_tracking.hpp"

namespace groove::planning {
namespace {

using testing::kFootRadius;

std::size_t at(Leg leg) { return static_cast<std::size_t>(index(leg)); }

class FootholdModelTest : public ::testing::Test {
 protected:
  FootholdModelTest()
      : model_(model::load_urdf(testing::hyq_urdf())),
        kinematics_(model_, model::load_joint_map(testing::hyq_joint_map())) {}

  // HyQ's nominal stance footholds on the plane z = slope_y · y (foot centres).
  static FootPositions stance_on_plane(double slope_y) {
    FootPositions p;
    for (const Leg leg : kLegs) {
      const double x = is_front(leg) ? 0.3674 : -0.3674;
      const double y = is_left(leg) ? 0.3233 : -0.3233;
      p[at(leg)] = Eigen::Vector3d(x, y, slope_y * y);
    }
    return p;
  }

  static constexpr FootFlags kAllStance{true, true, true, true};
  model::Model model_;
  RobotKinematics kinematics_;  // never updated: no valid contact force, so vertical priors
};

TEST_F(FootholdModelTest, KnownTerrainGivesEachFootItsSurfaceNormal) {
  const double angle = 20.0 * std::numbers::pi / 180.0;
  // An incline rising towards +y, bounded to |x| ≤ 1 m.
  const Eigen::AlignedBox3d bounds(Eigen::Vector3d(-1.0, -5.0, -5.0), Eigen::Vector3d(1.0, 5.0, 5.0));
  const terrain::Terrain terrain({terrain::make_incline("incline", angle, std::numbers::pi / 2, Eigen::Vector3d::Zero(), 0.7,
                                                bounds)});
  const TerrainMap map(terrain, kFootRadius);
  const Eigen::Vector3d n_true(0.0, -std::sin(angle), std::cos(angle));
  FootholdModel footholds;
  footholds.configure(CrawlConfig{}, map);
  ASSERT_TRUE(footholds.has_terrain());

  FootPositions p;
  for (const Leg leg : kLegs) {
    Eigen::Vector3d n;
    p[at(leg)] = footholds.on_surface(leg, Eigen::Vector2d(is_front(leg) ? 0.37 : -0.37, is_left(leg) ? 0.32 : -0.32), n);
    EXPECT_LT((n - n_true).norm(), 1e-12);
  }
  footholds.place_all(p);
  footholds.init_normals(kAllStance, kinematics_);
  for (const Leg leg : kLegs) EXPECT_LT((footholds.n_W()[at(leg)] - n_true).norm(), 1e-12);
  // With a terrain there is no probe: the nominal target is HyQ's standing pose in the gait frame.
  const Eigen::Vector2d lf = footholds.nominal_target_xy(Leg::LF, Eigen::Vector2d(0.1, 0.0), 0.0);
  EXPECT_LT((lf - Eigen::Vector2d(0.1 + 0.3674, 0.3233)).norm(), 1e-12);

  // A touch-down where the description has no surface keeps the target's normal.
  const Eigen::Vector3d n_target = Eigen::Vector3d(0.1, 0.0, 1.0).normalized();
  footholds.touch_down(Leg::LF, Eigen::Vector3d(3.0, 0.3, 0.5), n_target);
  EXPECT_EQ(footholds.n_W()[at(Leg::LF)], n_target);
  EXPECT_EQ(footholds.steps(Leg::LF), 1);
  // Nothing known at x = 3 m: the foothold's own plane, extended.
  Eigen::Vector3d n;
  const Eigen::Vector3d beyond = footholds.on_surface(Leg::LF, Eigen::Vector2d(3.0, 0.3), n);
  EXPECT_EQ(n, n_target);
  EXPECT_NEAR(beyond.z(), 0.5, 1e-12);
}

TEST_F(FootholdModelTest, WithoutTerrainTheProbedFootholdSpansEachSidesPlane) {
  constexpr double kSlope = 0.2;  // z = 0.2 y: both sides on one plane, tilted about x
  const Eigen::Vector3d n_true = Eigen::Vector3d(0.0, -kSlope, 1.0).normalized();
  CrawlConfig config;
  FootholdModel footholds;
  footholds.configure(config, std::nullopt);
  ASSERT_FALSE(footholds.has_terrain());
  footholds.place_all(stance_on_plane(kSlope));
  footholds.init_normals(kAllStance, kinematics_);
  // Two footholds per side lie on a line along x: they fix the plane's direction, not its tilt.
  EXPECT_EQ(footholds.side_plane(true).kind, PlaneFitKind::kLine);
  EXPECT_LT(std::abs(footholds.n_W()[at(Leg::LF)].x()), 1e-12);

  // The left side's first target is probed up the side (outwards), the next one down.
  const Eigen::Vector2d up = footholds.nominal_target_xy(Leg::LF, Eigen::Vector2d::Zero(), 0.0);
  EXPECT_NEAR(up.y(), config.foot_offset_y_m + config.lateral_probe_m, 1e-12);
  const Eigen::Vector2d right_up = footholds.nominal_target_xy(Leg::RF, Eigen::Vector2d::Zero(), 0.0);
  EXPECT_NEAR(right_up.y(), -config.foot_offset_y_m - config.lateral_probe_m, 1e-12);
  Eigen::Vector3d n;
  const Eigen::Vector3d target = footholds.on_surface(Leg::LF, up, n);
  // The foot lands on the true plane, off the line of the other two: the side's plane is found.
  const Eigen::Vector3d landed(target.x(), target.y(), kSlope * target.y());
  footholds.touch_down(Leg::LF, landed, n);
  EXPECT_EQ(footholds.side_plane(true).kind, PlaneFitKind::kPlane);
  EXPECT_LT((footholds.n_W()[at(Leg::LF)] - n_true).norm(), 1e-9);
  EXPECT_LT((footholds.n_W()[at(Leg::LH)] - n_true).norm(), 1e-9) << "every foot of the side gets its normal";
  EXPECT_EQ(footholds.side_plane(false).kind, PlaneFitKind::kLine) << "the right side is its own plane";
  const Eigen::Vector2d down = footholds.nominal_target_xy(Leg::LF, Eigen::Vector2d::Zero(), 0.0);
  EXPECT_NEAR(down.y(), config.foot_offset_y_m - config.lateral_probe_m, 1e-12);
}

TEST_F(FootholdModelTest, AStanceFootThatSlidesIsASampleAndItsNewFoothold) {
  CrawlConfig config;
  config.plane_sample_spacing_m = 0.01;
  FootholdModel footholds;
  footholds.configure(config, std::nullopt);
  FootPositions p = stance_on_plane(0.0);
  footholds.place_all(p);
  footholds.init_normals(kAllStance, kinematics_);
  FootPositions moved = p;
  moved[at(Leg::RH)].y() -= 0.009;  // less than the spacing: not a sample
  footholds.sample_sliding_feet(kAllStance, moved);
  EXPECT_EQ(footholds.foothold_W()[at(Leg::RH)], p[at(Leg::RH)]);
  moved[at(Leg::RH)].y() -= 0.021;  // 3 cm down the side in all
  FootFlags rh_in_swing = kAllStance;
  rh_in_swing[at(Leg::RH)] = false;
  footholds.sample_sliding_feet(rh_in_swing, moved);  // a swing foot is no sample
  EXPECT_EQ(footholds.foothold_W()[at(Leg::RH)], p[at(Leg::RH)]);
  footholds.sample_sliding_feet(kAllStance, moved);
  EXPECT_EQ(footholds.foothold_W()[at(Leg::RH)], moved[at(Leg::RH)]);
  EXPECT_EQ(footholds.side_plane(false).kind, PlaneFitKind::kPlane) << "the slide spans the side's plane";
  EXPECT_LT((footholds.n_W()[at(Leg::RF)] - Eigen::Vector3d::UnitZ()).norm(), 1e-9);
}

TEST_F(FootholdModelTest, APlaneIsKeptOverAResetThatKeepsItWhileTheFeetAreOnIt) {
  constexpr double kSlope = 0.2;
  FootholdModel footholds;
  footholds.configure(CrawlConfig{}, std::nullopt);
  FootPositions p = stance_on_plane(kSlope);
  footholds.place_all(p);
  footholds.init_normals(kAllStance, kinematics_);
  // Probe touch-downs on both sides give both planes.
  for (const Leg leg : {Leg::LF, Leg::RF}) {
    Eigen::Vector3d n;
    const Eigen::Vector3d target = footholds.on_surface(leg, footholds.nominal_target_xy(leg, Eigen::Vector2d::Zero(), 0.0), n);
    p[at(leg)] = Eigen::Vector3d(target.x(), target.y(), kSlope * target.y());
    footholds.touch_down(leg, p[at(leg)], n);
  }
  ASSERT_EQ(footholds.side_plane(true).kind, PlaneFitKind::kPlane);
  ASSERT_EQ(footholds.side_plane(false).kind, PlaneFitKind::kPlane);
  const Eigen::Vector3d n_left = footholds.side_plane(true).n_W;

  // The same feet after the reset: the planes stay.
  footholds.reset_keeping_planes();
  EXPECT_EQ(footholds.steps(Leg::LF), 0);
  footholds.place_all(p);
  footholds.init_normals(kAllStance, kinematics_);
  EXPECT_EQ(footholds.side_plane(true).kind, PlaneFitKind::kPlane);
  EXPECT_LT((footholds.n_W()[at(Leg::LH)] - n_left).norm(), 1e-9);

  // The right feet 3 cm off their plane (another world frame): that side starts over.
  footholds.reset_keeping_planes();
  FootPositions shifted = p;
  for (const Leg leg : {Leg::RF, Leg::RH}) shifted[at(leg)].z() += 0.03;
  footholds.place_all(shifted);
  footholds.init_normals(kAllStance, kinematics_);
  EXPECT_EQ(footholds.side_plane(true).kind, PlaneFitKind::kPlane);
  EXPECT_EQ(footholds.side_plane(false).kind, PlaneFitKind::kLine);

  // A full reset forgets both.
  footholds.reset();
  EXPECT_EQ(footholds.side_plane(true).kind, PlaneFitKind::kPrior);
  EXPECT_EQ(footholds.side_plane(false).kind, PlaneFitKind::kPrior);
}

}  // namespace
}  // namespace groove::planning
