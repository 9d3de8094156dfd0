// The contact model on its own (the pair law) and inside an integrator on a point mass: resting
// force, true static friction on a slope, Coulomb sliding, pushes, a V-groove corner.
#include "groove/sim/contact_model.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "groove/sim/cvode_integrator.hpp"
#include "groove/sim/sphere_on_terrain.hpp"
#include "groove/testing/allocation_counter.hpp"

namespace groove::sim {
namespace {

constexpr double kG = 9.81;
constexpr double kMass = 85.0 / 4.0;   // one HyQ foot's share of the robot, kg
constexpr double kRadius = 0.02175;    // HyQ foot sphere, m
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTick = 0.001;        // HAL period, s

// A point mass with a foot sphere on `terrain`, advanced tick by tick by CVODE like the plant.
class PointMass {
 public:
  explicit PointMass(Terrain terrain, const ContactParameters& params = {})
      : system_(TerrainContactModel(std::move(terrain), params, {kRadius}), kMass),
        integrator_(system_, CvodeConfig{}) {}

  void start(const Eigen::Vector3d& p, const Eigen::Vector3d& v = Eigen::Vector3d::Zero()) {
    integrator_.initialize(0.0, system_.make_state(p, v), force_);
  }
  void push(const Eigen::Vector3d& f_W) { force_ = {f_W.x(), f_W.y(), f_W.z()}; }
  void run_until(double t_end) {
    while (integrator_.time() < t_end - 0.5 * kTick) {
      ASSERT_EQ(integrator_.advance_to(integrator_.time() + kTick, force_), IntegratorStatus::kOk)
          << integrator_.last_error();
    }
  }
  Eigen::Vector3d position() const { return vec(SphereOnTerrain::kPosition); }
  Eigen::Vector3d velocity() const { return vec(SphereOnTerrain::kVelocity); }
  // Contact results at the current state (re-evaluated, so they belong to it exactly).
  const TerrainContactModel::Results& contact() {
    std::vector<double> xdot(static_cast<std::size_t>(system_.state_size()));
    system_.derivatives(integrator_.time(), integrator_.state(), force_, xdot);
    return system_.contact_results();
  }
  const CvodeIntegrator& integrator() const { return integrator_; }

 private:
  Eigen::Vector3d vec(int offset) const {
    const auto x = integrator_.state();
    return {x[static_cast<std::size_t>(offset)], x[static_cast<std::size_t>(offset + 1)],
            x[static_cast<std::size_t>(offset + 2)]};
  }
  SphereOnTerrain system_;
  CvodeIntegrator integrator_;
  std::array<double, 3> force_{0.0, 0.0, 0.0};
};

double rest_depth(double load_N, const ContactParameters& p = {}) {
  return std::pow(load_N / p.stiffness, 1.0 / p.exponent);
}

// Centre of a sphere resting on `s` at (x, y) of the plane's own tangent coordinates through its
// point, pressed in by `depth`.
Eigen::Vector3d on_surface(const Surface& s, double depth) {
  return s.p_WS + (kRadius - depth) * s.n_W;
}

// ---------------------------------------------------------------------------------------------
// The pair law

TEST(ContactPair, NeverPulls) {
  const ContactParameters p;
  const PairForce f = evaluate_pair(p, 0.7, 0.002, -5.0, Eigen::Vector2d(0.3, 0.0),
                                    Eigen::Vector2d(1e-4, 0.0));
  EXPECT_EQ(f.f_n_N, 0.0) << "separating faster than 1/α: clamped, not negative";
  EXPECT_TRUE(f.f_t_N.isZero(0.0));
  EXPECT_EQ(f.phase, ContactPhase::kSeparated);
  EXPECT_TRUE(f.z_dot_m_s.isApprox(-Eigen::Vector2d(1e-4, 0.0) / p.relaxation_time_s))
      << "a released anchor relaxes";
}

TEST(ContactPair, HuntCrossleyNormalForce) {
  const ContactParameters p;
  const double depth = 0.002;
  const double rate = 0.05;
  const PairForce f = evaluate_pair(p, 0.7, depth, rate, Eigen::Vector2d::Zero(),
                                    Eigen::Vector2d::Zero());
  EXPECT_NEAR(f.f_n_N, p.stiffness * std::pow(depth, p.exponent) * (1.0 + p.dissipation_s_m * rate),
              1e-9);
  // Zero and continuous at first touch.
  EXPECT_LT(evaluate_pair(p, 0.7, 1e-9, 1.0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()).f_n_N,
            1e-6);
  // A few mm for one HyQ foot's share of its weight.
  EXPECT_GT(rest_depth(kMass * kG), 0.001);
  EXPECT_LT(rest_depth(kMass * kG), 0.004);
}

TEST(ContactPair, StickIsASpringDamperToTheAnchor) {
  const ContactParameters p;
  const Eigen::Vector2d z(1e-4, -5e-5);
  const Eigen::Vector2d v(0.01, 0.02);
  const PairForce f = evaluate_pair(p, 0.7, 0.002, 0.0, v, z);
  ASSERT_EQ(f.phase, ContactPhase::kStick);
  EXPECT_TRUE(f.z_dot_m_s.isApprox(v)) << "the anchor does not move";
  EXPECT_TRUE(f.f_t_N.isApprox(-p.tangential_stiffness_N_m * z - p.tangential_damping_N_s_m * v));
}

TEST(ContactPair, SlipIsCoulombOnTheConeOpposingTheStretch) {
  const ContactParameters p;
  const double mu = 0.5;
  const double depth = 0.002;
  const double f_n = p.stiffness * std::pow(depth, p.exponent);
  const double z_max = mu * f_n / p.tangential_stiffness_N_m;
  const Eigen::Vector2d dir = Eigen::Vector2d(3.0, 4.0).normalized();
  const PairForce f = evaluate_pair(p, mu, depth, 0.0, 0.2 * dir, z_max * dir);
  ASSERT_EQ(f.phase, ContactPhase::kSlip);
  EXPECT_NEAR(f.f_t_N.norm(), mu * f_n, 1e-9 * f_n);
  EXPECT_TRUE(f.f_t_N.normalized().isApprox(-dir));
  EXPECT_NEAR(f.z_dot_m_s.dot(dir), 0.0, 1e-12) << "the stretch stays on the cone";
}

TEST(ContactPair, TangentialForceNeverLeavesTheCone) {
  const ContactParameters p;
  int checked = 0;
  for (double mu : {0.0, 0.3, 1.2}) {
    for (double depth : {1e-5, 1e-3, 5e-3}) {
      for (double rate : {-0.1, 0.0, 0.5}) {
        for (double zx : {-3e-3, 0.0, 1e-5, 2e-3}) {
          for (double vx : {-1.0, 0.0, 1e-3, 2.0}) {
            const PairForce f = evaluate_pair(p, mu, depth, rate, Eigen::Vector2d(vx, 0.5 * vx),
                                              Eigen::Vector2d(zx, -zx));
            EXPECT_GE(f.f_n_N, 0.0);
            EXPECT_LE(f.f_t_N.norm(), mu * f.f_n_N * (1.0 + 1e-12) + 1e-15);
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 432);
}

TEST(ContactPair, ValidatesParameters) {
  ContactParameters p;
  p.stick_fraction = 1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = ContactParameters{};
  p.exponent = 0.5;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_THROW(TerrainContactModel(Terrain({make_flat("g", 0, 0.5)}), ContactParameters{}, {0.0}),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// A point mass in an integrator

TEST(ContactPointMass, RestsOnFlatGroundWithItsWeight) {
  PointMass mass(Terrain({make_flat("ground", 0.0, 0.8)}));
  mass.start(Eigen::Vector3d(0.0, 0.0, kRadius + 0.005));  // dropped from 5 mm
  mass.run_until(3.0);
  const auto& c = mass.contact();
  EXPECT_NEAR(c.spheres[0].f_W.z(), kMass * kG, 1e-4 * kMass * kG);
  EXPECT_NEAR(c.spheres[0].f_W.head<2>().norm(), 0.0, 1e-6);
  EXPECT_TRUE(c.spheres[0].in_contact);
  EXPECT_NEAR(c.pairs[0].depth_m, rest_depth(kMass * kG), 1e-7);
  EXPECT_NEAR(mass.velocity().norm(), 0.0, 1e-6);
}

TEST(ContactPointMass, DropLosesEnergyAndNeverSticksToTheGround) {
  PointMass mass(Terrain({make_flat("ground", 0.0, 0.8)}));
  const double drop = 0.05;
  mass.start(Eigen::Vector3d(0.0, 0.0, kRadius + drop));
  double highest_after_impact = 0.0;
  bool touched = false;
  double min_force = 0.0;
  while (mass.integrator().time() < 0.6) {
    mass.run_until(mass.integrator().time() + kTick);
    const double f_z = mass.contact().spheres[0].f_W.z();
    min_force = std::min(min_force, f_z);
    touched = touched || f_z > 0.0;
    if (touched) highest_after_impact = std::max(highest_after_impact, mass.position().z() - kRadius);
  }
  EXPECT_TRUE(touched);
  EXPECT_GE(min_force, 0.0) << "the ground never pulls";
  EXPECT_LT(highest_after_impact, 0.5 * drop) << "Hunt–Crossley dissipates on impact";
}

struct SlopeCase {
  double mu;
  Eigen::Vector3d down_slope_W;
  Surface surface;
};

SlopeCase slope30(double mu) {
  const double theta = 30.0 * kDeg;
  return {mu, Eigen::Vector3d(-std::cos(theta), 0.0, -std::sin(theta)),
          make_incline("slope", theta, 0.0, Eigen::Vector3d::Zero(), mu)};
}

TEST(ContactPointMass, StaysPutOnA30DegreeSlopeWithMu07) {
  const SlopeCase s = slope30(0.7);
  const double theta = 30.0 * kDeg;
  PointMass mass(Terrain({s.surface}));
  const Eigen::Vector3d start = on_surface(s.surface, rest_depth(kMass * kG * std::cos(theta)));
  mass.start(start);
  mass.run_until(1.0);
  const Eigen::Vector3d settled = mass.position();
  mass.run_until(11.0);
  const Eigen::Vector3d end = mass.position();
  // Released with an unstretched anchor, the mass first settles onto the stick spring (0.52 mm
  // static deflection, plus a little slip while the step load overshoots); then it stays.
  EXPECT_LT((settled - start).norm(), 2e-3);
  EXPECT_LT((end - settled).norm(), 1e-6) << "no creep over 10 s of static friction";
  const auto& c = mass.contact();
  EXPECT_EQ(c.pairs[0].force.phase, ContactPhase::kStick);
  // The contact carries the weight: normal m g cos θ, tangential m g sin θ up the slope.
  EXPECT_NEAR(c.spheres[0].f_W.z(), kMass * kG, 1e-6 * kMass * kG);
  EXPECT_NEAR(c.pairs[0].force.f_n_N, kMass * kG * std::cos(theta), 1e-5 * kMass * kG);
  EXPECT_NEAR(c.pairs[0].force.f_t_N.norm(), kMass * kG * std::sin(theta), 1e-5 * kMass * kG);
}

TEST(ContactPointMass, SlidesDownA30DegreeSlopeWithMu03AtTheCoulombRate) {
  const SlopeCase s = slope30(0.3);
  const double theta = 30.0 * kDeg;
  PointMass mass(Terrain({s.surface}));
  mass.start(on_surface(s.surface, rest_depth(kMass * kG * std::cos(theta))));
  mass.run_until(0.5);
  const double v0 = mass.velocity().dot(s.down_slope_W);
  const auto& c0 = mass.contact();
  EXPECT_EQ(c0.pairs[0].force.phase, ContactPhase::kSlip);
  EXPECT_TRUE(c0.spheres[0].v_slip_W.isApprox(mass.velocity(), 1e-6))
      << "ground truth slip velocity is the sliding velocity";
  mass.run_until(1.5);
  const double v1 = mass.velocity().dot(s.down_slope_W);
  const double expected = kG * (std::sin(theta) - 0.3 * std::cos(theta));
  EXPECT_NEAR((v1 - v0) / 1.0, expected, 0.01 * expected);
  EXPECT_NEAR(mass.velocity().cross(s.down_slope_W).norm(), 0.0, 1e-9) << "straight down";
}

TEST(ContactPointMass, SlidingOnFlatGroundStopsAfterTheCoulombDistanceAndStays) {
  const double mu = 0.5;
  PointMass mass(Terrain({make_flat("ground", 0.0, mu)}));
  const double v0 = 1.0;
  mass.start(Eigen::Vector3d(0.0, 0.0, kRadius - rest_depth(kMass * kG)),
             Eigen::Vector3d(v0, 0.0, 0.0));
  mass.run_until(1.0);
  const double stop_distance = v0 * v0 / (2.0 * mu * kG);
  EXPECT_NEAR(mass.position().x(), stop_distance, 0.02 * stop_distance);
  const Eigen::Vector3d stopped = mass.position();
  mass.run_until(3.0);
  EXPECT_LT((mass.position() - stopped).norm(), 1e-6);
  EXPECT_EQ(mass.contact().pairs[0].force.phase, ContactPhase::kStick);
}

TEST(ContactPointMass, APushInsideTheConeHoldsAndOneOutsideSlides) {
  const double mu = 0.6;
  const double weight = kMass * kG;
  {
    // Ramped in over 0.3 s: a step push would overshoot the stick spring past the cone.
    PointMass mass(Terrain({make_flat("ground", 0.0, mu)}));
    mass.start(Eigen::Vector3d(0.0, 0.0, kRadius - rest_depth(weight)));
    for (int k = 1; k <= 300; ++k) {
      mass.push(Eigen::Vector3d(0.0, 0.8 * mu * weight * k / 300.0, 0.0));
      mass.run_until(k * kTick);
    }
    mass.run_until(0.5);
    const Eigen::Vector3d held = mass.position();
    mass.run_until(5.0);
    EXPECT_LT((mass.position() - held).norm(), 1e-6);
    EXPECT_NEAR(held.y(), 0.8 * mu * weight / ContactParameters{}.tangential_stiffness_N_m, 1e-6)
        << "only the stick spring's elastic deflection";
  }
  {
    PointMass mass(Terrain({make_flat("ground", 0.0, mu)}));
    mass.start(Eigen::Vector3d(0.0, 0.0, kRadius - rest_depth(weight)));
    mass.push(Eigen::Vector3d(0.0, 1.5 * mu * weight, 0.0));
    mass.run_until(0.3);
    const double v0 = mass.velocity().y();
    mass.run_until(1.3);
    const double expected = 0.5 * mu * kG;  // (1.5 μ m g − μ m g) / m
    EXPECT_NEAR(mass.velocity().y() - v0, expected, 0.01 * expected);
  }
}

TEST(ContactPointMass, RestsInAVGrooveCornerOnBothWalls) {
  VGrooveSpec g;
  g.name = "v";
  g.start_x_m = -1.0;
  g.length_m = 2.0;
  g.bottom_width_m = 0.0;  // a sharp V
  g.wall_height_m = 0.5;
  g.left = {.angle_rad = 50.0 * kDeg, .mu = 0.7};
  g.right = {.angle_rad = 50.0 * kDeg, .mu = 0.7};
  PointMass mass(Terrain(make_vgroove(g)));
  mass.start(Eigen::Vector3d(0.0, 0.0, kRadius / std::cos(50.0 * kDeg) + 0.01));
  mass.run_until(2.0);
  const Eigen::Vector3d settled = mass.position();
  mass.run_until(4.0);
  EXPECT_LT((mass.position() - settled).norm(), 1e-6);
  const auto& c = mass.contact();
  EXPECT_NEAR(c.spheres[0].f_W.z(), kMass * kG, 1e-5 * kMass * kG);
  EXPECT_NEAR(c.spheres[0].f_W.y(), 0.0, 1e-5 * kMass * kG);
  EXPECT_GT(c.pairs[0].force.f_n_N, 0.0);
  EXPECT_GT(c.pairs[1].force.f_n_N, 0.0);
  EXPECT_NEAR(c.pairs[0].force.f_n_N, c.pairs[1].force.f_n_N, 1e-4 * kMass * kG) << "symmetric";
}

TEST(ContactModel, MomentAboutTheCentreAndEvaluationWithoutAllocation) {
  const TerrainContactModel model(Terrain({make_flat("ground", 0.0, 0.8)}), ContactParameters{},
                                  {kRadius, kRadius});
  auto results = model.make_results();
  ASSERT_EQ(model.state_size(), 4);
  const std::array<SphereMotion, 2> spheres{
      SphereMotion{.p_WC = Eigen::Vector3d(0, 0, kRadius - 0.002),
                   .v_WC = Eigen::Vector3d(0.01, 0, 0),
                   .w_W = Eigen::Vector3d(0, 0.5, 0)},
      SphereMotion{.p_WC = Eigen::Vector3d(1, 0, 0.5)}};
  const std::array<double, 4> z{1e-5, 0.0, 0.0, 0.0};
  std::array<double, 4> z_dot{};
  {
    const groove::testing::AllocationCounter allocations;
    model.evaluate(spheres, z, z_dot, results);
    EXPECT_EQ(allocations.count(), 0u);
  }
  const SphereResult& a = results.spheres[0];
  EXPECT_TRUE(a.in_contact);
  EXPECT_FALSE(results.spheres[1].in_contact);
  EXPECT_TRUE(results.spheres[1].f_W.isZero(0.0));
  // The force acts at the contact point (r − δ) below the centre.
  const Eigen::Vector3d r_CP(0, 0, -(kRadius - 0.002));
  EXPECT_TRUE(a.m_W.isApprox(r_CP.cross(a.f_W)));
  // The contact point moves at v + ω × r_CP = 0.01 − 0.5 · 0.01975 along x (rolling forward).
  EXPECT_NEAR(a.v_slip_W.x(), 0.01 - 0.5 * (kRadius - 0.002), 1e-12);
  EXPECT_NEAR(z_dot[0], a.v_slip_W.x(), 1e-12) << "stick: the stretch follows the contact point";
}

}  // namespace
}  // namespace groove::sim
