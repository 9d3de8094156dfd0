// The integrators against analytic solutions and against each other; held inputs and restarts;
// failure reporting; determinism; no allocation per tick.
#include "groove/sim/integrator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "groove/sim/cvode_integrator.hpp"
#include "groove/sim/sphere_on_terrain.hpp"
#include "groove/testing/allocation_counter.hpp"

namespace groove::sim {
namespace {

// ẍ = −ω² x: energy ½(ẋ² + ω² x²) is conserved, x(t) = cos ωt from (1, 0).
class Oscillator final : public ContinuousSystem {
 public:
  explicit Oscillator(double omega) : omega_(omega) {}
  int state_size() const override { return 2; }
  int input_size() const override { return 0; }
  bool derivatives(double, std::span<const double> x, std::span<const double>,
                   std::span<double> xdot) override {
    xdot[0] = x[1];
    xdot[1] = -omega_ * omega_ * x[0];
    return true;
  }
  double energy(std::span<const double> x) const {
    return 0.5 * (x[1] * x[1] + omega_ * omega_ * x[0] * x[0]);
  }

 private:
  double omega_;
};

// ẋ = −a x + u with u held: x(t) = u/a + (x0 − u/a) e^{−a (t − t0)} on each segment.
class FirstOrderLag final : public ContinuousSystem {
 public:
  explicit FirstOrderLag(double a) : a_(a) {}
  int state_size() const override { return 1; }
  int input_size() const override { return 1; }
  bool derivatives(double, std::span<const double> x, std::span<const double> u,
                   std::span<double> xdot) override {
    xdot[0] = -a_ * x[0] + u[0];
    return true;
  }
  double a() const { return a_; }

 private:
  double a_;
};

// Fails whenever x leaves (−1, 1).
class Failing final : public ContinuousSystem {
 public:
  int state_size() const override { return 1; }
  int input_size() const override { return 0; }
  bool derivatives(double, std::span<const double> x, std::span<const double>,
                   std::span<double> xdot) override {
    xdot[0] = 10.0;
    return std::abs(x[0]) < 1.0;
  }
};

CvodeConfig tight(CvodeConfig::Method method, CvodeConfig::Iteration iteration) {
  CvodeConfig c;
  c.method = method;
  c.iteration = iteration;
  c.rel_tol = 1e-10;
  c.abs_tol = 1e-12;
  return c;
}

struct MethodCase {
  const char* name;
  CvodeConfig::Method method;
  CvodeConfig::Iteration iteration;
};
const MethodCase kMethods[] = {
    {"BDF+dense", CvodeConfig::Method::kBdf, CvodeConfig::Iteration::kNewtonDense},
    {"Adams+fixed-point", CvodeConfig::Method::kAdams, CvodeConfig::Iteration::kFixedPoint},
    {"Adams+dense", CvodeConfig::Method::kAdams, CvodeConfig::Iteration::kNewtonDense},
};

TEST(Integrators, HarmonicOscillatorKeepsItsEnergyAndPhase) {
  const double omega = 2.0 * std::numbers::pi;  // 1 Hz
  Oscillator osc(omega);
  const std::array<double, 2> x0{1.0, 0.0};
  for (const MethodCase& m : kMethods) {
    CvodeIntegrator cvode(osc, tight(m.method, m.iteration));
    cvode.initialize(0.0, x0, {});
    for (int k = 1; k <= 10000; ++k) {  // 10 periods at 1 kHz ticks
      ASSERT_EQ(cvode.advance_to(k * 1e-3, {}), IntegratorStatus::kOk) << m.name;
    }
    EXPECT_DOUBLE_EQ(cvode.time(), 10.0) << m.name << ": tick times are hit exactly";
    EXPECT_NEAR(osc.energy(cvode.state()) / osc.energy(x0), 1.0, 1e-7) << m.name;
    EXPECT_NEAR(cvode.state()[0], 1.0, 1e-7) << m.name;
    EXPECT_NEAR(cvode.state()[1], 0.0, 1e-6) << m.name;
    EXPECT_EQ(cvode.stats().restarts, 0u) << m.name << ": no input change, no restart";
  }
  Rk4Integrator rk4(osc, 1e-3);
  rk4.initialize(0.0, x0, {});
  ASSERT_EQ(rk4.advance_to(10.0, {}), IntegratorStatus::kOk);
  EXPECT_EQ(rk4.stats().steps, 10000u);
  EXPECT_EQ(rk4.stats().rhs_evals, 40000u);
  // RK4's global error for ωh = 2π·1e-3 over 10 periods: ~ (ωh)^4 ωT / 120 ≈ 8e-10.
  EXPECT_NEAR(rk4.state()[0], 1.0, 1e-8);
  EXPECT_NEAR(osc.energy(rk4.state()) / osc.energy(x0), 1.0, 1e-8);
}

TEST(Integrators, HeldInputChangingEveryTickMatchesThePiecewiseAnalyticSolution) {
  FirstOrderLag lag(30.0);
  CvodeConfig cfg;
  cfg.rel_tol = 1e-9;
  cfg.abs_tol = 1e-12;
  CvodeIntegrator cvode(lag, cfg);
  Rk4Integrator rk4(lag, 1e-4);
  const std::array<double, 1> x0{0.5};
  std::array<double, 1> u{0.0};
  cvode.initialize(0.0, x0, u);
  rk4.initialize(0.0, x0, u);
  double exact = x0[0];
  double t = 0.0;
  for (int k = 0; k < 300; ++k) {
    u[0] = std::sin(0.1 * k) * 20.0 + (k % 17 == 0 ? 50.0 : 0.0);  // jumps every tick
    const double t_next = t + 1e-3;
    ASSERT_EQ(cvode.advance_to(t_next, u), IntegratorStatus::kOk);
    ASSERT_EQ(rk4.advance_to(t_next, u), IntegratorStatus::kOk);
    const double target = u[0] / lag.a();
    exact = target + (exact - target) * std::exp(-lag.a() * (t_next - t));
    t = t_next;
    ASSERT_NEAR(cvode.state()[0], exact, 1e-7) << "tick " << k;
    ASSERT_NEAR(rk4.state()[0], exact, 1e-10) << "tick " << k;
  }
  EXPECT_EQ(cvode.stats().restarts, 300u) << "the input changed at every tick";
}

TEST(Integrators, WithoutRestartsALargeInputJumpFallsBackToARestart) {
  FirstOrderLag lag(30.0);
  CvodeConfig cfg;
  cfg.rel_tol = 1e-9;
  cfg.abs_tol = 1e-12;
  cfg.restart_on_input_change = false;
  CvodeIntegrator cvode(lag, cfg);
  const std::array<double, 1> x0{0.0};
  std::array<double, 1> u{0.0};
  cvode.initialize(0.0, x0, u);
  ASSERT_EQ(cvode.advance_to(0.1, u), IntegratorStatus::kOk);
  u[0] = 30.0;
  ASSERT_EQ(cvode.advance_to(0.2, u), IntegratorStatus::kOk) << cvode.last_error();
  EXPECT_NEAR(cvode.state()[0], 1.0 - std::exp(-3.0), 1e-7);
  EXPECT_EQ(cvode.stats().restarts, 1u) << "the history across a jump of 30/s failed, once";
  // Small changes (a smooth controller's torques) pass without restarting.
  for (int k = 1; k <= 100; ++k) {
    u[0] = 30.0 + 1e-3 * k;
    ASSERT_EQ(cvode.advance_to(0.2 + k * 1e-3, u), IntegratorStatus::kOk);
  }
  EXPECT_EQ(cvode.stats().restarts, 1u);
}

TEST(Integrators, CvodeAgreesWithTheRk4OracleOnAContactDrop) {
  const Terrain ground({make_flat("ground", 0.0, 0.8)});
  SphereOnTerrain a(TerrainContactModel(ground, ContactParameters{}, {0.02175}), 21.25);
  SphereOnTerrain b(TerrainContactModel(ground, ContactParameters{}, {0.02175}), 21.25);
  CvodeConfig cfg;
  cfg.rel_tol = 1e-8;
  cfg.abs_tol = 1e-10;
  CvodeIntegrator cvode(a, cfg);
  Rk4Integrator rk4(b, 1e-5);
  // Dropped from 2 cm with a sideways velocity and a sideways push: impact, slip, then stick.
  const std::vector<double> x0 = a.make_state(Eigen::Vector3d(0, 0, 0.04175), Eigen::Vector3d(0.3, 0, 0));
  const std::array<double, 3> push{5.0, -3.0, 0.0};
  cvode.initialize(0.0, x0, push);
  rk4.initialize(0.0, x0, push);
  for (int k = 1; k <= 500; ++k) {
    ASSERT_EQ(cvode.advance_to(k * 1e-3, push), IntegratorStatus::kOk) << cvode.last_error();
    ASSERT_EQ(rk4.advance_to(k * 1e-3, push), IntegratorStatus::kOk);
  }
  for (int i = 0; i < 6; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    EXPECT_NEAR(cvode.state()[idx], rk4.state()[idx], i < 3 ? 2e-6 : 2e-5) << "component " << i;
  }
  EXPECT_GT(rk4.state()[0], 0.01) << "it did slide";
}

TEST(Integrators, RepeatedRunsAreBitIdentical) {
  const auto run = [](CvodeConfig::Method method, CvodeConfig::Iteration iteration) {
    const Terrain slope({make_incline("slope", 0.5, 0.3, Eigen::Vector3d::Zero(), 0.3)});
    SphereOnTerrain sys(TerrainContactModel(slope, ContactParameters{}, {0.02175}), 21.25);
    CvodeConfig cfg;
    cfg.method = method;
    cfg.iteration = iteration;
    CvodeIntegrator cvode(sys, cfg);
    std::array<double, 3> u{0.0, 0.0, 0.0};
    cvode.initialize(0.0, sys.make_state(Eigen::Vector3d(0, 0, 0.03)), u);
    for (int k = 1; k <= 400; ++k) {
      u[1] = 20.0 * std::sin(0.05 * k);
      if (cvode.advance_to(k * 1e-3, u) != IntegratorStatus::kOk) break;
    }
    return std::vector<double>(cvode.state().begin(), cvode.state().end());
  };
  for (const MethodCase& m : kMethods) {
    const std::vector<double> first = run(m.method, m.iteration);
    const std::vector<double> second = run(m.method, m.iteration);
    ASSERT_EQ(first.size(), second.size());
    EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(double)), 0) << m.name;
  }
}

TEST(Integrators, ResetStateRestartsFromTheNewState) {
  Oscillator osc(1.0);
  CvodeIntegrator cvode(osc, CvodeConfig{});
  Rk4Integrator rk4(osc, 1e-3);
  for (OdeIntegrator* integrator : std::initializer_list<OdeIntegrator*>{&cvode, &rk4}) {
    integrator->initialize(0.0, std::array<double, 2>{1.0, 0.0}, {});
    ASSERT_EQ(integrator->advance_to(0.3, {}), IntegratorStatus::kOk);
    ASSERT_EQ(integrator->reset_state(std::array<double, 2>{0.0, 2.0}), IntegratorStatus::kOk);
    ASSERT_EQ(integrator->advance_to(0.3 + std::numbers::pi / 2, {}), IntegratorStatus::kOk);
    EXPECT_NEAR(integrator->state()[0], 2.0, 1e-5);  // 2 sin(t − 0.3) at a quarter period
    EXPECT_EQ(integrator->reset_state(std::array<double, 1>{0.0}), IntegratorStatus::kInvalidArgument);
  }
  EXPECT_EQ(cvode.stats().restarts, 1u);
}

TEST(Integrators, FailuresAreStatusesWithText) {
  Oscillator osc(1.0);
  CvodeIntegrator cvode(osc, CvodeConfig{});
  cvode.initialize(1.0, std::array<double, 2>{1.0, 0.0}, {});
  EXPECT_EQ(cvode.advance_to(0.5, {}), IntegratorStatus::kInvalidArgument);
  EXPECT_EQ(cvode.advance_to(1.0, {}), IntegratorStatus::kOk) << "zero-length advance";

  CvodeConfig few;
  few.max_steps = 10;
  few.max_step_s = 1e-3;
  CvodeIntegrator limited(osc, few);
  limited.initialize(0.0, std::array<double, 2>{1.0, 0.0}, {});
  EXPECT_EQ(limited.advance_to(1.0, {}), IntegratorStatus::kTooMuchWork);
  EXPECT_FALSE(limited.last_error().empty());
  EXPECT_GT(limited.time(), 0.0);
  EXPECT_LT(limited.time(), 1.0);

  Failing failing;
  CvodeIntegrator cvode_f(failing, CvodeConfig{});
  cvode_f.initialize(0.0, std::array<double, 1>{0.0}, {});
  EXPECT_EQ(cvode_f.advance_to(1.0, {}), IntegratorStatus::kRhsFailure);
  Rk4Integrator rk4_f(failing, 1e-3);
  rk4_f.initialize(0.0, std::array<double, 1>{0.0}, {});
  EXPECT_EQ(rk4_f.advance_to(1.0, {}), IntegratorStatus::kRhsFailure);
  EXPECT_LT(rk4_f.time(), 0.11);
}

TEST(Integrators, ConfigurationIsValidated) {
  Oscillator osc(1.0);
  CvodeConfig c;
  c.rel_tol = 0.0;
  EXPECT_THROW(CvodeIntegrator(osc, c), std::invalid_argument);
  c = CvodeConfig{};
  c.abs_tols = {1e-8};
  EXPECT_THROW(CvodeIntegrator(osc, c), std::invalid_argument);
  c = CvodeConfig{};
  c.max_order = 6;
  EXPECT_THROW(CvodeIntegrator(osc, c), std::invalid_argument);
  EXPECT_THROW(Rk4Integrator(osc, 0.0), std::invalid_argument);
  CvodeIntegrator ok(osc, CvodeConfig{});
  EXPECT_THROW(ok.initialize(0.0, std::array<double, 3>{}, {}), std::invalid_argument);
}

TEST(Integrators, PerComponentToleranceAndStatistics) {
  const Terrain ground({make_flat("ground", 0.0, 0.8)});
  SphereOnTerrain sys(TerrainContactModel(ground, ContactParameters{}, {0.02175}), 21.25);
  CvodeConfig cfg;
  cfg.abs_tols.assign(static_cast<std::size_t>(sys.state_size()), 1e-8);
  cfg.abs_tols[SphereOnTerrain::kAnchors] = 1e-10;
  cfg.abs_tols[SphereOnTerrain::kAnchors + 1] = 1e-10;
  CvodeIntegrator cvode(sys, cfg);
  std::array<double, 3> u{0.0, 0.0, 0.0};
  cvode.initialize(0.0, sys.make_state(Eigen::Vector3d(0, 0, 0.03)), u);
  for (int k = 1; k <= 200; ++k) {
    u[0] = k < 100 ? 0.0 : 50.0;  // one input change at tick 100
    ASSERT_EQ(cvode.advance_to(k * 1e-3, u), IntegratorStatus::kOk);
  }
  const IntegratorStats s = cvode.stats();
  EXPECT_EQ(s.restarts, 1u);
  EXPECT_GT(s.steps, 0u);
  EXPECT_GT(s.rhs_evals, s.steps);
  EXPECT_GT(s.jacobian_evals, 0u);
  EXPECT_GT(s.linear_solver_setups, 0u);
  EXPECT_GE(s.nonlinear_iterations, s.steps);
}

TEST(Integrators, AdvancingDoesNotAllocate) {
  const Terrain ground({make_flat("ground", 0.0, 0.8)});
  SphereOnTerrain sys(TerrainContactModel(ground, ContactParameters{}, {0.02175}), 21.25);
  for (const MethodCase& m : kMethods) {
    CvodeConfig cfg;
    cfg.method = m.method;
    cfg.iteration = m.iteration;
    CvodeIntegrator cvode(sys, cfg);
    Rk4Integrator rk4(sys, 2e-4);
    std::array<double, 3> u{0.0, 0.0, 0.0};
    const std::vector<double> x0 = sys.make_state(Eigen::Vector3d(0, 0, 0.03));
    cvode.initialize(0.0, x0, u);
    rk4.initialize(0.0, x0, u);
    ASSERT_EQ(cvode.advance_to(1e-3, u), IntegratorStatus::kOk);  // first step out of the way
    std::vector<double> renormalised = x0;
    const groove::testing::AllocationCounter allocations;
    for (int k = 2; k <= 300; ++k) {
      u[1] = 0.1 * k;
      ASSERT_EQ(cvode.advance_to(k * 1e-3, u), IntegratorStatus::kOk);
      ASSERT_EQ(rk4.advance_to(k * 1e-3, u), IntegratorStatus::kOk);
      if (k % 50 == 0) {  // the plant's quaternion renormalisation, say
        std::copy(cvode.state().begin(), cvode.state().end(), renormalised.begin());
        ASSERT_EQ(cvode.reset_state(renormalised), IntegratorStatus::kOk);
      }
    }
    EXPECT_EQ(allocations.count(), 0u) << m.name;
  }
}

}  // namespace
}  // namespace groove::sim
