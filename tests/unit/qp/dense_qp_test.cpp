// DenseQp on random strictly convex QPs, judged by KKT conditions computed from the problem data
// alone, and on the corner cases: infeasible, dependent, duplicate and zero rows, warm starts,
// iteration limit, ill-posed input, and no heap allocation.

#include "groove/qp/dense_qp.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "groove/testing/allocation_counter.hpp"
#include "kkt_check.hpp"

namespace groove::qp {
namespace {

using Qp = DenseQp<12, 32>;
constexpr double kInf = std::numeric_limits<double>::infinity();

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// H = BᵀB + 0.1 I, rows of every kind around a known feasible point, g large enough that many
// rows end up active.
Qp::Problem random_problem(std::mt19937& rng, int n, int m, int num_equalities) {
  Qp::Problem p;
  p.resize(n, m);
  Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return uniform(rng, -1, 1); });
  p.H = B.transpose() * B;
  p.H.diagonal().array() += 0.1;
  for (int i = 0; i < n; ++i) p.g[i] = uniform(rng, -10, 10);
  Eigen::VectorXd x_feasible(n);
  for (int i = 0; i < n; ++i) x_feasible[i] = uniform(rng, -1, 1);
  for (int r = 0; r < m; ++r) {
    for (int j = 0; j < n; ++j) p.C(r, j) = uniform(rng, -1, 1);
    const double v = p.C.row(r).dot(x_feasible);
    if (r < num_equalities) {
      p.lb[r] = p.ub[r] = v;
      continue;
    }
    switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
      case 0: p.lb[r] = v - uniform(rng, 0, 1); break;
      case 1: p.ub[r] = v + uniform(rng, 0, 1); break;
      case 2:
        p.lb[r] = v - uniform(rng, 0, 1);
        p.ub[r] = v + uniform(rng, 0, 1);
        break;
      default: break;  // free row
    }
  }
  return p;
}

void expect_kkt(const Qp::Problem& p, const Qp::Solution& s) {
  const testing::KktResiduals k = testing::kkt_residuals(p, s.x, s.y);
  const long double y_scale = 1 + (s.y.size() > 0 ? s.y.cwiseAbs().maxCoeff() : 0.0);
  EXPECT_LE(k.stationarity, 1e-11L * std::max<long double>(1, k.stationarity_scale));
  EXPECT_LE(k.primal, 1e-9L);
  EXPECT_LE(k.sign, 1e-9L * y_scale);
  EXPECT_LE(k.complementarity, 1e-9L * y_scale);
}

TEST(DenseQp, RandomProblemsSatisfyKktConditions) {
  std::mt19937 rng(11);
  Qp qp;
  Qp::Solution s;
  int with_active_rows = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = std::uniform_int_distribution<int>(1, 12)(rng);
    const int m = std::uniform_int_distribution<int>(0, 32)(rng);
    const int num_eq = std::uniform_int_distribution<int>(0, std::min(n, m) / 2)(rng);
    const Qp::Problem p = random_problem(rng, n, m, num_eq);
    ASSERT_EQ(qp.solve(p, s), QpStatus::kOptimal) << "trial " << trial;
    expect_kkt(p, s);
    for (int r = 0; r < num_eq; ++r) EXPECT_EQ(s.active[r], RowActivity::kEquality);
    with_active_rows += m > 0 && s.y.cwiseAbs().maxCoeff() > 0.0;
  }
  EXPECT_GT(with_active_rows, 2000);  // the problems exercise the active set, not just the optimum
}

TEST(DenseQp, InactiveRowsGiveTheUnconstrainedOptimum) {
  std::mt19937 rng(3);
  Qp::Problem p = random_problem(rng, 12, 8, 0);
  p.lb.setConstant(-1e6);
  p.ub.setConstant(1e6);
  Qp qp;
  Qp::Solution s;
  ASSERT_EQ(qp.solve(p, s), QpStatus::kOptimal);
  const Eigen::MatrixXd H = p.H;
  const Eigen::VectorXd x = H.llt().solve(-Eigen::VectorXd(p.g));
  EXPECT_LE((s.x - x).cwiseAbs().maxCoeff(), 1e-10 * (1 + x.cwiseAbs().maxCoeff()));
  EXPECT_EQ(s.y.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(s.iterations, 0);
}

TEST(DenseQp, BoundOnOneVariable) {
  // min ½ (x0² + x1²) − 3 x0 − x1  s.t.  x0 <= 1: x = (1, 1), y = 2 (upper bound, y >= 0).
  Qp::Problem p;
  p.resize(2, 1);
  p.H.setIdentity();
  p.g << -3, -1;
  p.C << 1, 0;
  p.ub << 1;
  Qp qp;
  Qp::Solution s;
  ASSERT_EQ(qp.solve(p, s), QpStatus::kOptimal);
  EXPECT_NEAR(s.x[0], 1.0, 1e-14);
  EXPECT_NEAR(s.x[1], 1.0, 1e-14);
  EXPECT_NEAR(s.y[0], 2.0, 1e-14);
  EXPECT_EQ(s.active[0], RowActivity::kUpper);
  // The same row as a lower bound −x0 >= −1 has the opposite multiplier sign.
  p.C << -1, 0;
  p.lb << -1;
  p.ub << kInf;
  ASSERT_EQ(qp.solve(p, s), QpStatus::kOptimal);
  EXPECT_NEAR(s.x[0], 1.0, 1e-14);
  EXPECT_NEAR(s.y[0], -2.0, 1e-14);
  EXPECT_EQ(s.active[0], RowActivity::kLower);
}

TEST(DenseQp, ContradictoryRowsAreInfeasible) {
  Qp::Problem p;
  p.resize(2, 2);
  p.H.setIdentity();
  p.C << 1, 1, 2, 2;
  p.ub[0] = 1.0;  // x0 + x1 <= 1
  p.lb[1] = 3.0;  // 2 (x0 + x1) >= 3
  Qp qp;
  Qp::Solution s;
  EXPECT_EQ(qp.solve(p, s), QpStatus::kInfeasible);
  EXPECT_TRUE(s.x.allFinite());
  EXPECT_TRUE(s.y.allFinite());
}

TEST(DenseQp, LowerAboveUpperIsInfeasible) {
  Qp::Problem p;
  p.resize(3, 1);
  p.H.setIdentity();
  p.C << 0, 0, 1;
  p.lb << 2.0;
  p.ub << 1.0;
  Qp qp;
  Qp::Solution s;
  EXPECT_EQ(qp.solve(p, s), QpStatus::kInfeasible);
  EXPECT_TRUE(s.x.allFinite());
}

TEST(DenseQp, DependentEqualities) {
  Qp::Problem p;
  p.resize(3, 2);
  p.H.setIdentity();
  p.g << 1, 2, 3;
  p.C << 1, 1, 0, 2, 2, 0;
  p.lb << 1, 2;  // x0 + x1 = 1 and 2 x0 + 2 x1 = 2: the second is implied
  p.ub = p.lb;
  Qp qp;
  Qp::Solution s;
  ASSERT_EQ(qp.solve(p, s), QpStatus::kOptimal);
  EXPECT_NEAR(s.x[0] + s.x[1], 1.0, 1e-14);
  expect_kkt(p, s);
  p.lb[1] = p.ub[1] = 3.0;  // now they contradict
  EXPECT_EQ(qp.solve(p, s), QpStatus::kInfeasible);
  EXPECT_TRUE(s.x.allFinite());
}

TEST(DenseQp, DuplicateZeroAndDegenerateRows) {
  // Minimum of ½|x − (2, 2)|² over the unit box corner region, with every row of the active
  // vertex (1, 1) given twice, a scaled copy, and rows with zero coefficients.
  Qp::Problem p;
  p.resize(2, 7);
  p.H.setIdentity();
  p.g << -2, -2;
  p.C << 1, 0,  //
      1, 0,     // duplicate
      0, 1,     //
      0, 2,     // scaled copy
      1, 1,     // passes through the vertex too: degenerate
      0, 0,     // zero row, satisfiable
      0, 0;     // zero row, satisfiable
  p.ub << 1, 1, 1, 2, 2, kInf, 1;
  p.lb << -kInf, -kInf, -kInf, -kInf, -kInf, -1, -kInf;
  Qp qp;
  Qp::Solution s;
  ASSERT_EQ(qp.solve(p, s), QpStatus::kOptimal);
  EXPECT_NEAR(s.x[0], 1.0, 1e-14);
  EXPECT_NEAR(s.x[1], 1.0, 1e-14);
  expect_kkt(p, s);
  p.lb[5] = 0.5;  // 0 >= 0.5 can never hold
  EXPECT_EQ(qp.solve(p, s), QpStatus::kInfeasible);
}

TEST(DenseQp, WarmStartReproducesTheColdSolution) {
  std::mt19937 rng(5);
  Qp qp;
  Qp::Solution cold, warm, garbage_start;
  int cold_iterations = 0;
  int warm_iterations = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Qp::Problem p = random_problem(rng, 12, 24, 2);
    Qp::Problem q = p;  // a nearby problem, as from one control tick to the next
    q.g += 1e-3 * Eigen::VectorXd::NullaryExpr(12, [&] { return uniform(rng, -1, 1); });
    ASSERT_EQ(qp.solve(p, cold), QpStatus::kOptimal);
    const Qp::Active previous = cold.active;
    ASSERT_EQ(qp.solve(q, cold), QpStatus::kOptimal);
    ASSERT_EQ(qp.solve(q, previous, warm), QpStatus::kOptimal);
    EXPECT_LE((warm.x - cold.x).cwiseAbs().maxCoeff(), 1e-9);
    expect_kkt(q, warm);
    cold_iterations += cold.iterations;
    warm_iterations += warm.iterations;
    Qp::Active all_upper;
    all_upper.fill(RowActivity::kUpper);
    ASSERT_EQ(qp.solve(q, all_upper, garbage_start), QpStatus::kOptimal);
    EXPECT_LE((garbage_start.x - cold.x).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_LT(warm_iterations, cold_iterations / 4);
  // Warm start from the solution's own active set, passed in the same object: no change at all.
  const Qp::Problem p = random_problem(rng, 12, 24, 0);
  ASSERT_EQ(qp.solve(p, cold), QpStatus::kOptimal);
  warm = cold;
  ASSERT_EQ(qp.solve(p, warm.active, warm), QpStatus::kOptimal);
  EXPECT_EQ(warm.iterations, 0);
  EXPECT_LE((warm.x - cold.x).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(DenseQp, IterationLimitIsReported) {
  std::mt19937 rng(8);
  Qp::Settings settings;
  settings.max_iterations = 1;
  Qp limited(settings);
  Qp full;
  Qp::Solution s;
  for (int trial = 0; trial < 50; ++trial) {
    const Qp::Problem p = random_problem(rng, 12, 32, 0);
    ASSERT_EQ(full.solve(p, s), QpStatus::kOptimal);
    if (s.iterations < 2) continue;
    EXPECT_EQ(limited.solve(p, s), QpStatus::kIterationLimit);
    EXPECT_EQ(s.iterations, 1);
    EXPECT_TRUE(s.x.allFinite());
    return;
  }
  FAIL() << "no problem needed two iterations";
}

TEST(DenseQp, IllPosedInputIsRejected) {
  Qp qp;
  Qp::Solution s;
  Qp::Problem p;
  p.resize(2, 1);
  p.H << 1, 0, 0, -1;  // indefinite
  p.C << 1, 1;
  p.ub << 1;
  EXPECT_EQ(qp.solve(p, s), QpStatus::kIllPosed);
  EXPECT_TRUE(s.x.allFinite());
  p.H.setIdentity();
  p.g << std::numeric_limits<double>::quiet_NaN(), 0;
  EXPECT_EQ(qp.solve(p, s), QpStatus::kIllPosed);
  EXPECT_TRUE(s.x.allFinite());
  p.g.setZero();
  p.lb << std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(qp.solve(p, s), QpStatus::kIllPosed);
  Qp::Problem empty;
  EXPECT_EQ(qp.solve(empty, s), QpStatus::kIllPosed);
}

TEST(DenseQp, SolveDoesNotAllocate) {
  std::mt19937 rng(2);
  const Qp::Problem p = random_problem(rng, 12, 32, 3);
  Qp qp;
  Qp::Solution s;
  qp.solve(p, s);
  const Qp::Active previous = s.active;
  const groove::testing::AllocationCounter counter;
  qp.solve(p, s);
  qp.solve(p, previous, s);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace groove::qp
