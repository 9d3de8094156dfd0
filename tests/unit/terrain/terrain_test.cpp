// Terrain geometry, the builders, and the YAML files (the project's own in deploy/config/ and
// malformed ones, whose errors must name file, key and value).
#include "groove/terrain/terrain.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "groove/terrain/terrain_yaml.hpp"
#include "groove/testing/allocation_counter.hpp"

namespace groove::terrain {
namespace {

constexpr double kFootRadius = 0.02175;  // HyQ's foot sphere (FACTS §4)
constexpr double kDeg = std::numbers::pi / 180.0;

std::string config_path(const char* name) {
  return std::string(GROOVE_SOURCE_DIR) + "/deploy/config/" + name;
}

TEST(Terrain, FlatGroundDepthNormalAndPoint) {
  const Terrain terrain({make_flat("ground", 0.1, 0.8)});
  SphereContacts out;
  terrain.contacts(Eigen::Vector3d(1.0, 2.0, 0.1 + kFootRadius - 0.002), kFootRadius, out);
  ASSERT_EQ(out.count, 1);
  const SurfaceContact& c = out.contacts[0];
  EXPECT_EQ(c.surface, 0);
  EXPECT_NEAR(c.depth_m, 0.002, 1e-12);
  EXPECT_TRUE(c.n_W.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(c.p_WP.isApprox(Eigen::Vector3d(1.0, 2.0, 0.1)));
  EXPECT_DOUBLE_EQ(c.mu, 0.8);
  terrain.contacts(Eigen::Vector3d(1.0, 2.0, 0.1 + kFootRadius + 1e-6), kFootRadius, out);
  EXPECT_EQ(out.count, 0) << "just above: no contact";
}

TEST(Terrain, InclineRisesTowardsItsAzimuth) {
  const double theta = 30.0 * kDeg;
  const double psi = 90.0 * kDeg;  // rises towards +y
  const Surface s = make_incline("slope", theta, psi, Eigen::Vector3d::Zero(), 0.7);
  EXPECT_TRUE(s.n_W.isApprox(Eigen::Vector3d(0.0, -std::sin(theta), std::cos(theta))));
  // A point 1 m up the slope (along the surface) is on the plane, at height sin θ.
  const Eigen::Vector3d up_slope(0.0, std::cos(theta), std::sin(theta));
  EXPECT_NEAR(s.signed_distance(up_slope), 0.0, 1e-12);
  EXPECT_NEAR(s.signed_distance(Eigen::Vector3d(5.0, 0.0, 0.0)), 0.0, 1e-12) << "level along x";
  // Orthonormal, right-handed tangent basis.
  EXPECT_NEAR(s.t1_W.dot(s.n_W), 0.0, 1e-12);
  EXPECT_NEAR(s.t1_W.cross(s.t2_W).dot(s.n_W), 1.0, 1e-12);
  EXPECT_THROW(make_incline("bad", 90.0 * kDeg, 0.0, Eigen::Vector3d::Zero(), 0.7),
               std::invalid_argument);
}

TEST(Terrain, BoundsLimitWhereContactsExist) {
  Eigen::AlignedBox3d box = Surface::unbounded();
  box.min().x() = 0.0;
  box.max().x() = 1.0;
  const Terrain terrain({make_flat("patch", 0.0, 0.5, box)});
  SurfaceContact c;
  EXPECT_TRUE(terrain.contact(0, Eigen::Vector3d(0.5, 0.0, 0.01), kFootRadius, c));
  EXPECT_FALSE(terrain.contact(0, Eigen::Vector3d(1.01, 0.0, 0.01), kFootRadius, c));
  EXPECT_FALSE(terrain.contact(0, Eigen::Vector3d(-0.01, 0.0, 0.01), kFootRadius, c));
}

TEST(Terrain, SurfacesAreValidated) {
  EXPECT_THROW(Surface::plane("zero", Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.5),
               std::invalid_argument);
  EXPECT_THROW(make_flat("neg", 0.0, -0.1), std::invalid_argument);
  EXPECT_THROW(Terrain({make_flat("a", 0.0, 0.5), make_flat("a", 1.0, 0.5)}), std::invalid_argument);
  const Surface tilted = Surface::plane("n", Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 5), 0.5);
  EXPECT_DOUBLE_EQ(tilted.n_W.norm(), 1.0);
}

// A sphere at rest against a wall of the groove: its centre lies r from the wall's plane.
Eigen::Vector3d on_left_wall(double y_centre, double bottom_width, double angle) {
  const double z = (kFootRadius + (y_centre - 0.5 * bottom_width) * std::sin(angle)) / std::cos(angle);
  return {0.3, y_centre, z};
}

TEST(Terrain, VGrooveWallsBottomAndCorner) {
  VGrooveSpec g;
  g.name = "g";
  g.length_m = 2.0;
  g.bottom_width_m = 0.3;
  g.bottom_mu = 0.6;
  g.wall_height_m = 0.5;
  g.left = {.angle_rad = 50.0 * kDeg, .mu = 0.7};
  g.right = {.angle_rad = 40.0 * kDeg, .mu = 0.9};
  const Terrain terrain(make_vgroove(g));
  ASSERT_EQ(terrain.size(), 3);
  const int bottom = terrain.find("g.bottom");
  const int left = terrain.find("g.left");
  const int right = terrain.find("g.right");
  ASSERT_GE(bottom, 0);
  EXPECT_TRUE(terrain.surface(left).n_W.isApprox(
      Eigen::Vector3d(0.0, -std::sin(50.0 * kDeg), std::cos(50.0 * kDeg))));
  EXPECT_TRUE(terrain.surface(right).n_W.isApprox(
      Eigen::Vector3d(0.0, std::sin(40.0 * kDeg), std::cos(40.0 * kDeg))));

  SphereContacts out;
  // In the middle of the bottom.
  terrain.contacts(Eigen::Vector3d(0.5, 0.0, kFootRadius - 0.001), kFootRadius, out);
  ASSERT_EQ(out.count, 1);
  EXPECT_EQ(out.contacts[0].surface, bottom);
  EXPECT_DOUBLE_EQ(out.contacts[0].mu, 0.6);

  // Pressed 1 mm into the left wall.
  Eigen::Vector3d c = on_left_wall(0.3, 0.3, 50.0 * kDeg);
  c -= 0.001 * terrain.surface(left).n_W;
  terrain.contacts(c, kFootRadius, out);
  ASSERT_EQ(out.count, 1);
  EXPECT_EQ(out.contacts[0].surface, left);
  EXPECT_NEAR(out.contacts[0].depth_m, 0.001, 1e-12);
  EXPECT_DOUBLE_EQ(out.contacts[0].mu, 0.7);

  // In the left corner, pressed into both: two contacts, deepest first.
  const Eigen::Vector3d corner(0.5, 0.15 - 0.0075, kFootRadius - 0.002);
  terrain.contacts(corner, kFootRadius, out);
  ASSERT_EQ(out.count, 2);
  EXPECT_GE(out.contacts[0].depth_m, out.contacts[1].depth_m);
  const bool both = (out.contacts[0].surface == left && out.contacts[1].surface == bottom) ||
                    (out.contacts[0].surface == bottom && out.contacts[1].surface == left);
  EXPECT_TRUE(both);

  // Beyond the groove's end: nothing.
  terrain.contacts(Eigen::Vector3d(2.1, 0.0, 0.0), kFootRadius, out);
  EXPECT_EQ(out.count, 0);
  // Above the wall's top edge (extended plane, outside its bounds): nothing.
  terrain.contacts(on_left_wall(0.8, 0.3, 50.0 * kDeg) - 0.001 * terrain.surface(left).n_W,
                   kFootRadius, out);
  EXPECT_EQ(out.count, 0);
}

TEST(Terrain, KeepsTheDeepestContactsWhenThereAreMore) {
  std::vector<Surface> s;
  for (int i = 0; i < 5; ++i) {
    s.push_back(make_flat("layer" + std::to_string(i), 0.001 * i, 0.5));
  }
  const Terrain terrain(std::move(s));
  SphereContacts out;
  terrain.contacts(Eigen::Vector3d(0, 0, kFootRadius), kFootRadius, out);
  ASSERT_EQ(out.count, SphereContacts::kMaxContacts);
  EXPECT_EQ(out.contacts[0].surface, 4);
  EXPECT_EQ(out.contacts[1].surface, 3);
  EXPECT_EQ(out.contacts[2].surface, 2);
}

TEST(Terrain, QueriesDoNotAllocate) {
  const Terrain terrain = load_terrain_file(config_path("terrain_vgroove50.yaml"));
  SphereContacts out;
  int total = 0;
  const groove::testing::AllocationCounter allocations;
  for (int i = 0; i < 1000; ++i) {
    terrain.contacts(Eigen::Vector3d(0.001 * i, 0.2, 0.05), kFootRadius, out);
    total += out.count;
  }
  EXPECT_EQ(allocations.count(), 0u);
  EXPECT_GT(total, 0);
}

// ---------------------------------------------------------------------------------------------
// The project's terrain files

TEST(TerrainFiles, FlatAndSlope) {
  const Terrain flat = load_terrain_file(config_path("terrain_flat.yaml"));
  ASSERT_EQ(flat.size(), 1);
  EXPECT_TRUE(flat.surface(0).n_W.isApprox(Eigen::Vector3d::UnitZ()));

  const Terrain slope = load_terrain_file(config_path("terrain_slope30.yaml"));
  ASSERT_EQ(slope.size(), 1);
  EXPECT_NEAR(std::acos(slope.surface(0).n_W.z()), 30.0 * kDeg, 1e-12);
  EXPECT_LT(slope.surface(0).n_W.x(), 0.0) << "rises towards +x";
  EXPECT_DOUBLE_EQ(slope.surface(0).mu, 0.7);
  EXPECT_DOUBLE_EQ(load_terrain_file(config_path("terrain_slope30_mu03.yaml")).surface(0).mu, 0.3);
}

TEST(TerrainFiles, HyqNominalStanceFeetStandOnTheGrooveWalls) {
  const Terrain groove = load_terrain_file(config_path("terrain_vgroove50.yaml"));
  ASSERT_EQ(groove.size(), 3);
  const double angle = 50.0 * kDeg;
  EXPECT_NEAR(std::acos(groove.surface(groove.find("groove.left")).n_W.z()), angle, 1e-12);
  EXPECT_NEAR(std::acos(groove.surface(groove.find("groove.right")).n_W.z()), angle, 1e-12);
  // Foot centres of HyQ's standing pose (FACTS §5.1): x ±0.3674, y ±0.3233, resting on the walls.
  for (const double x : {0.3674, -0.3674}) {
    for (const double side : {1.0, -1.0}) {
      const int wall = groove.find(side > 0 ? "groove.left" : "groove.right");
      Eigen::Vector3d c = on_left_wall(0.3233, 0.30, angle);
      c.x() = x;
      c.y() *= side;
      c -= 0.002 * groove.surface(wall).n_W;  // loaded: 2 mm into the wall
      SphereContacts out;
      groove.contacts(c, kFootRadius, out);
      ASSERT_EQ(out.count, 1) << "x " << x << " side " << side;
      EXPECT_EQ(out.contacts[0].surface, wall) << "on its wall, not on the bottom";
      EXPECT_DOUBLE_EQ(out.contacts[0].mu, 0.7);
      EXPECT_GT(out.contacts[0].p_WP.z(), 0.2) << "well up the wall";
    }
  }
}

TEST(TerrainYaml, WallOverridesChangeEveryWallAndNothingElse) {
  const Terrain groove = load_terrain_file(config_path("terrain_vgroove50.yaml"), {40.0, 0.35});
  ASSERT_EQ(groove.size(), 3);
  for (const char* wall : {"groove.left", "groove.right"}) {
    const Surface& s = groove.surface(groove.find(wall));
    EXPECT_NEAR(std::acos(s.n_W.z()), 40.0 * kDeg, 1e-12) << wall;
    EXPECT_DOUBLE_EQ(s.mu, 0.35) << wall;
  }
  EXPECT_DOUBLE_EQ(groove.surface(groove.find("groove.bottom")).mu, 0.7) << "the bottom is not a wall";
  const Terrain as_file = load_terrain_file(config_path("terrain_vgroove50.yaml"), {0.0, 0.0});
  EXPECT_NEAR(std::acos(as_file.surface(as_file.find("groove.left")).n_W.z()), 50.0 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(as_file.surface(as_file.find("groove.left")).mu, 0.7);
  EXPECT_DOUBLE_EQ(load_terrain_file(config_path("terrain_flat.yaml"), {40.0, 0.35}).surface(0).mu, 0.8)
      << "no groove, nothing to override";
  EXPECT_THROW(load_terrain_file(config_path("terrain_vgroove50.yaml"), {90.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(load_terrain_file(config_path("terrain_vgroove50.yaml"), {0.0, -0.1}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Malformed files: the message names the file, the key path and the value

void expect_error(const std::string& yaml, const std::string& key, const std::string& value) {
  try {
    parse_terrain_yaml(yaml, "bad.yaml");
    FAIL() << "accepted:\n" << yaml;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find(key), std::string::npos) << what;
    EXPECT_NE(what.find(value), std::string::npos) << what;
  }
}

TEST(TerrainYaml, ErrorsNameFileKeyAndValue) {
  expect_error("surfaces:\n  - {type: flat, mu: -0.2}\n", "surfaces[0].mu", "-0.2");
  expect_error("surfaces:\n  - {type: flat}\n", "surfaces[0].mu", "missing");
  expect_error("surfaces:\n  - {type: flat, mu: 0.5}\n  - {type: slab, mu: 0.5}\n",
               "surfaces[1].type", "slab");
  expect_error("surfaces:\n  - {type: incline, angle_deg: 95, mu: 0.5}\n", "surfaces[0].angle_deg",
               "95");
  expect_error("surfaces:\n  - {type: flat, mu: abc}\n", "surfaces[0].mu", "abc");
  expect_error("surfaces:\n  - {type: flat, mu: 0.5, hieght: 1}\n", "surfaces[0].hieght",
               "unknown key");
  expect_error("surfaces:\n  - {type: plane, point: [0, 0], normal: [0, 0, 1], mu: 0.5}\n",
               "surfaces[0].point", "[0, 0]");
  expect_error("surfaces:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 0], mu: 0.5}\n",
               "surfaces[0].normal", "[0, 0, 0]");
  expect_error("surfaces:\n  - {type: flat, mu: 0.5, bounds: {x: [2, 1]}}\n",
               "surfaces[0].bounds.x", "[2, 1]");
  expect_error("surfaces:\n  - {type: flat, name: a, mu: 0.5}\n  - {type: flat, name: a, mu: 0.5}\n",
               "surfaces[1].name", "'a'");
  expect_error(
      "surfaces:\n  - type: vgroove\n    length: 2.5\n    bottom_width: 0.3\n    bottom_mu: 0.7\n"
      "    wall_height: 0.6\n    left_wall: {angle_deg: 90, mu: 0.7}\n"
      "    right_wall: {angle_deg: 50, mu: 0.7}\n",
      "surfaces[0].left_wall.angle_deg", "90");
  expect_error(
      "surfaces:\n  - type: vgroove\n    length: 2.5\n    bottom_width: 0.3\n"
      "    wall_height: 0.6\n    left_wall: {angle_deg: 50, mu: 0.7}\n"
      "    right_wall: {angle_deg: 50, mu: 0.7}\n",
      "surfaces[0].bottom_mu", "missing");
  expect_error("ground: flat\n", "key 'ground'", "unknown key");
  expect_error("surfaces: []\n", "surfaces", "non-empty");
  expect_error("surfaces: [ {type: flat, mu: 0.5 }\n", "YAML syntax error", "");
}

TEST(TerrainYaml, ErrorsHaveTheFormatOfEveryGrooveFile) {
  try {
    parse_terrain_yaml("surfaces:\n  - {type: flat, mu: -0.2}\n", "bad.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "bad.yaml:2: key 'surfaces[0].mu': value -0.2 is outside [0, inf]");
  }
}

TEST(TerrainYaml, ErrorsGiveTheLine) {
  try {
    parse_terrain_yaml("surfaces:\n  - type: flat\n    mu: 0.5\n  - type: flat\n    mu: -1\n",
                       "lines.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("lines.yaml:5:"), std::string::npos) << e.what();
  }
}

TEST(TerrainYaml, MissingFileIsNamed) {
  try {
    load_terrain_file("/nonexistent/terrain.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/terrain.yaml"), std::string::npos);
  }
}

TEST(TerrainYaml, CompositionBoundsAndDefaults) {
  const Terrain t = parse_terrain_yaml(
      "surfaces:\n"
      "  - {type: flat, mu: 0.8}\n"
      "  - {type: incline, name: ramp, angle_deg: 20, point: [1, 0, 0], mu: 0.6,\n"
      "     bounds: {x: [1, 3]}}\n"
      "  - {type: plane, point: [0, 0, 0], normal: [0, 0, 2], mu: 0.4}\n",
      "composed.yaml");
  ASSERT_EQ(t.size(), 3);
  EXPECT_EQ(t.surface(0).name, "flat_0");
  EXPECT_EQ(t.surface(1).name, "ramp");
  EXPECT_EQ(t.surface(2).name, "plane_2");
  EXPECT_DOUBLE_EQ(t.surface(1).bounds_W.min().x(), 1.0);
  EXPECT_DOUBLE_EQ(t.surface(1).bounds_W.max().x(), 3.0);
  EXPECT_TRUE(std::isinf(t.surface(1).bounds_W.max().y()));
  EXPECT_TRUE(t.surface(2).n_W.isApprox(Eigen::Vector3d::UnitZ()));
}

}  // namespace
}  // namespace groove::terrain
