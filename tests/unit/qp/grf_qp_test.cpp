// GrfQp, the structured solver, against the general DenseQp on the formed problem (an independent
// algorithm: Goldfarb–Idnani with J, R factors of the full Hessian) and against KKT conditions
// computed from the data, on random problems of wider ranges than the shared files.

#include "groove/qp/grf_qp.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "groove/qp/dense_qp.hpp"
#include "groove/testing/allocation_counter.hpp"
#include "kkt_check.hpp"
#include "random_grf.hpp"

namespace groove::qp {
namespace {

using Dense = DenseQp<kGrfMaxVars, kGrfMaxRows>;

// f and y of a GrfSolution in the dense problem's order (stance legs, rows foot by foot).
void stack(const GrfProblem& problem, const GrfSolution& s, Eigen::VectorXd& f, Eigen::VectorXd& y) {
  int n = 0;
  int m = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (problem.stance[leg]) {
      ++n;
      m += problem.feet[leg].num_rows;
    }
  }
  f.resize(3 * n);
  y.resize(m);
  int col = 0;
  int row = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!problem.stance[leg]) {
      EXPECT_EQ(s.f_W[leg], Eigen::Vector3d::Zero());
      continue;
    }
    f.segment<3>(col) = s.f_W[leg];
    col += 3;
    for (int k = 0; k < problem.feet[leg].num_rows; ++k) y[row++] = s.y[leg][k];
  }
}

struct Comparison {
  double max_diff_N = 0.0;       // |f_GrfQp − x_DenseQp|
  double max_violation_N = 0.0;  // of GrfQp's forces
  int active_rows = 0;
};

// Solves with both solvers, checks GrfQp's (f, y) by KKT on the dense form.
Comparison solve_and_check(const GrfProblem& problem, GrfQp& qp, GrfSolution& s) {
  GrfDenseProblem dense;
  to_dense(problem, dense);
  Dense dense_qp;
  Dense::Solution ds;
  Comparison c;
  EXPECT_EQ(qp.solve(problem, s), QpStatus::kOptimal);
  EXPECT_EQ(dense_qp.solve(dense, ds), QpStatus::kOptimal);
  Eigen::VectorXd f, y;
  stack(problem, s, f, y);
  const testing::KktResiduals k = testing::kkt_residuals(dense, f, y);
  const long double y_scale = 1 + (y.size() > 0 ? y.cwiseAbs().maxCoeff() : 0.0);
  EXPECT_LE(k.stationarity, 1e-12L * k.stationarity_scale);
  EXPECT_LE(k.sign, 1e-9L * y_scale);
  EXPECT_LE(k.complementarity, 1e-8L * y_scale);
  c.max_violation_N = static_cast<double>(k.primal);
  c.max_diff_N = (f - ds.x).cwiseAbs().maxCoeff();
  for (const auto& leg : s.active) {
    for (RowActivity a : leg) c.active_rows += a != RowActivity::kInactive;
  }
  return c;
}

struct Variant {
  bool groove;
  int num_feet;
  bool extra_rows;
};

class GrfQpUnseen : public ::testing::TestWithParam<Variant> {};

TEST_P(GrfQpUnseen, AgreesWithDenseQpAndSatisfiesKkt) {
  const Variant v = GetParam();
  std::mt19937 rng(1000 + 4 * v.groove + 2 * (v.num_feet == 3) + v.extra_rows);
  testing::RandomGrfOptions options;
  options.groove = v.groove;
  options.num_feet = v.num_feet;
  options.extra_rows = v.extra_rows;
  options.max_accel_m_s2 = 4.0;
  GrfQp qp;
  GrfSolution s;
  double worst_diff = 0.0;
  double worst_violation = 0.0;
  int active = 0;
  for (int trial = 0; trial < 400; ++trial) {
    GrfProblem problem;
    ASSERT_EQ(build_grf_problem(testing::random_grf_task(rng, options), problem), GrfBuildStatus::kOk);
    const Comparison c = solve_and_check(problem, qp, s);
    worst_diff = std::max(worst_diff, c.max_diff_N);
    worst_violation = std::max(worst_violation, c.max_violation_N);
    active += c.active_rows;
  }
  EXPECT_LE(worst_diff, 1e-8);
  EXPECT_LE(worst_violation, 1e-9);
  EXPECT_GT(active, 400);  // the constraints are active, on average more than one per problem
}

INSTANTIATE_TEST_SUITE_P(Terrains, GrfQpUnseen,
                         ::testing::Values(Variant{false, 4, false}, Variant{true, 4, false},
                                           Variant{false, 3, false}, Variant{true, 3, false},
                                           Variant{false, 4, true}, Variant{true, 4, true},
                                           Variant{false, 3, true}, Variant{true, 3, true}));

GrfTask standing_task() {
  GrfTask task;
  task.stance = {true, true, true, true};
  const double x[] = {0.37, 0.37, -0.37, -0.37};
  const double y[] = {0.21, -0.21, 0.21, -0.21};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    task.feet[leg].p_CF_W = Eigen::Vector3d(x[leg], y[leg], -0.58);
    task.feet[leg].f_min_N = 0.0;
  }
  task.wrench_des << 0, 0, 75 * 9.81, 0, 0, 0;
  task.s_diag << 1, 1, 1, 10, 10, 10;
  task.alpha = 1e-3;
  return task;
}

TEST(GrfQp, StandingStillSharesTheWeightEqually) {
  GrfProblem problem;
  ASSERT_EQ(build_grf_problem(standing_task(), problem), GrfBuildStatus::kOk);
  GrfQp qp;
  GrfSolution s;
  ASSERT_EQ(qp.solve(problem, s), QpStatus::kOptimal);
  EXPECT_EQ(s.iterations, 0);
  const double weight = 75 * 9.81;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // Symmetric stance, vertical load: a quarter each (less the α-regularisation's shrinkage).
    EXPECT_NEAR(s.f_W[leg].z(), weight / 4, 0.05);
    EXPECT_NEAR(s.f_W[leg].x(), 0.0, 1e-9);
    EXPECT_NEAR(s.f_W[leg].y(), 0.0, 1e-9);
  }
  const Vector6d wrench = achieved_wrench(problem, s.f_W);
  EXPECT_NEAR(wrench[2], weight, 0.2);
  EXPECT_LE(wrench.tail<3>().cwiseAbs().maxCoeff(), 1e-9);
}

TEST(GrfQp, InteriorOptimumIsTheRegularisedLeastSquaresSolution) {
  // With every row inactive the QP is (AᵀSA + αW) f = AᵀS b, solved here by a 12 × 12 Cholesky
  // factorisation of the formed matrix in long double (its condition number reaches 4e7 at
  // α = 1e-6). As α → 0 the wrench is tracked exactly (A has full rank).
  using Matrix12 = Eigen::Matrix<long double, 12, 12>;
  using Vector12 = Eigen::Matrix<long double, 12, 1>;
  GrfTask task = standing_task();
  task.wrench_des << 20, -15, 760, 3, -4, 2;
  for (double alpha : {1e-2, 1e-3, 1e-6}) {
    task.alpha = alpha;
    GrfProblem problem;
    ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
    GrfQp qp;
    GrfSolution s;
    ASSERT_EQ(qp.solve(problem, s), QpStatus::kOptimal);
    ASSERT_EQ(s.iterations, 0);
    Eigen::Matrix<long double, 6, 12> A;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Eigen::Vector3d& p = task.feet[leg].p_CF_W;
      A.block<3, 3>(0, 3 * leg).setIdentity();
      A.block<3, 3>(3, 3 * leg) << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
    }
    const Eigen::Matrix<long double, 6, 1> S = task.s_diag.cast<long double>();
    const Matrix12 normal = A.transpose() * S.asDiagonal() * A + alpha * Matrix12::Identity();
    const Vector12 f = normal.llt().solve(A.transpose() * S.cwiseProduct(task.wrench_des.cast<long double>()));
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double err = static_cast<double>(
          (s.f_W[leg].cast<long double>() - f.segment<3>(3 * leg)).cwiseAbs().maxCoeff());
      EXPECT_LE(err, 1e-9) << "alpha " << alpha;
    }
    if (alpha == 1e-6) {
      EXPECT_LE((achieved_wrench(problem, s.f_W) - task.wrench_des).cwiseAbs().maxCoeff(), 1e-3);
    }
  }
}

void expect_finite(const GrfSolution& s) {
  for (const Eigen::Vector3d& f : s.f_W) EXPECT_TRUE(f.allFinite());
  for (const auto& leg : s.y) {
    for (double y : leg) EXPECT_TRUE(std::isfinite(y));
  }
}

TEST(GrfQp, NormalForceBoundsBelowTheirMinimumAreInfeasible) {
  GrfTask task = standing_task();
  task.feet[2].f_min_N = 200.0;
  task.feet[2].f_max_N = 100.0;
  GrfProblem problem;
  ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
  GrfQp qp;
  GrfSolution s;
  EXPECT_EQ(qp.solve(problem, s), QpStatus::kInfeasible);
  expect_finite(s);
}

TEST(GrfQp, ContradictoryRowsAreInfeasible) {
  GrfTask task = standing_task();
  // Two torque-limit-like rows on one leg that no force satisfies together, and, on another leg,
  // a row that asks for a pulling normal force against f_min >= 0.
  task.feet[1].num_extra_rows = 2;
  task.feet[1].extra_rows[0] = {Eigen::Vector3d(1, 0, 0.2), -INFINITY, -50.0};
  task.feet[1].extra_rows[1] = {Eigen::Vector3d(1, 0, 0.2), 50.0, INFINITY};
  GrfProblem problem;
  ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
  GrfQp qp;
  GrfSolution s;
  EXPECT_EQ(qp.solve(problem, s), QpStatus::kInfeasible);
  expect_finite(s);

  task = standing_task();
  task.feet[3].num_extra_rows = 1;
  task.feet[3].extra_rows[0] = {Eigen::Vector3d(0, 0, 1), -INFINITY, -10.0};
  ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
  EXPECT_EQ(qp.solve(problem, s), QpStatus::kInfeasible);
  expect_finite(s);
}

TEST(GrfQp, EqualityRowsHoldAndAgreeWithDenseQp) {
  std::mt19937 rng(21);
  GrfQp qp;
  GrfSolution s;
  for (int trial = 0; trial < 100; ++trial) {
    testing::RandomGrfOptions options;
    options.groove = trial % 2 == 0;
    GrfTask task = testing::random_grf_task(rng, options);
    // Pin the friction force of one foot along its first tangent: t1·f = 5 N (feasible, since
    // f_min >= 5 N leaves room up to μ f_n).
    const int leg = trial % kNumLegs;
    task.feet[leg].num_extra_rows = 1;
    task.feet[leg].extra_rows[0] = {task.feet[leg].t1_W, 5.0, 5.0};
    GrfProblem problem;
    ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
    const Comparison c = solve_and_check(problem, qp, s);
    EXPECT_LE(c.max_diff_N, 1e-8);
    EXPECT_NEAR(task.feet[leg].t1_W.dot(s.f_W[leg]), 5.0, 1e-10);
    EXPECT_EQ(s.active[leg][kPyramidRowsPerFoot], RowActivity::kEquality);
  }
}

TEST(GrfQp, UnloadedFootSitsOnThePyramidApex) {
  // A roll moment larger than the stance can make with all four feet pushing: the optimum lifts
  // the weight off one side, leaving feet at f = 0, where all five rows of the foot meet
  // (degenerate: more active rows than the foot's three variables need).
  GrfTask task = standing_task();
  task.wrench_des[3] = 250.0;
  GrfProblem problem;
  ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
  GrfQp qp;
  GrfSolution s;
  const Comparison c = solve_and_check(problem, qp, s);
  EXPECT_LE(c.max_diff_N, 1e-8);
  EXPECT_LE(c.max_violation_N, 1e-9);
  int unloaded = 0;
  for (const Eigen::Vector3d& f : s.f_W) unloaded += f.norm() < 1e-9;
  EXPECT_GE(unloaded, 1);
}

TEST(GrfQp, DegenerateVerticesAtSmallRegularisation) {
  // Unloaded feet (f = 0, all five rows of the foot active) with α down to 1e-4, where the
  // Woodbury form cancels the most digits: dependence must still be recognised.
  std::mt19937 rng(29);
  GrfQp qp;
  GrfSolution s;
  int unloaded = 0;
  for (int trial = 0; trial < 400; ++trial) {
    testing::RandomGrfOptions options;
    options.groove = trial % 2 == 0;
    options.num_feet = trial % 4 == 0 ? 3 : 4;
    GrfTask task = testing::random_grf_task(rng, options);
    task.alpha = trial % 3 == 0 ? 1e-4 : 1e-3;
    task.wrench_des[3] = (trial % 5 < 2 ? 1 : -1) * 250.0;  // more roll than the stance can make
    for (FootContact& foot : task.feet) foot.f_min_N = 0.0;
    GrfProblem problem;
    ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
    const Comparison c = solve_and_check(problem, qp, s);
    EXPECT_LE(c.max_diff_N, 1e-8) << "trial " << trial;
    EXPECT_LE(c.max_violation_N, 1e-9) << "trial " << trial;
    for (int leg = 0; leg < kNumLegs; ++leg) unloaded += task.stance[leg] && s.f_W[leg].norm() < 1e-9;
  }
  EXPECT_GT(unloaded, 100);
}

TEST(GrfQp, DuplicateRowsChangeNothing) {
  std::mt19937 rng(31);
  GrfQp qp;
  GrfSolution plain, duplicated;
  for (int trial = 0; trial < 100; ++trial) {
    testing::RandomGrfOptions options;
    options.groove = true;
    options.max_accel_m_s2 = 4.0;
    GrfTask task = testing::random_grf_task(rng, options);
    GrfProblem problem;
    ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
    ASSERT_EQ(qp.solve(problem, plain), QpStatus::kOptimal);
    // Every foot gets its first two pyramid faces again, and a zero row.
    for (int leg = 0; leg < kNumLegs; ++leg) {
      task.feet[leg].num_extra_rows = 3;
      task.feet[leg].extra_rows[0] = problem.feet[leg].rows[0];
      task.feet[leg].extra_rows[1] = problem.feet[leg].rows[1];
      task.feet[leg].extra_rows[2] = {Eigen::Vector3d::Zero(), -1.0, 1.0};
    }
    ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
    const Comparison c = solve_and_check(problem, qp, duplicated);
    EXPECT_LE(c.max_diff_N, 1e-8);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_LE((plain.f_W[leg] - duplicated.f_W[leg]).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
}

TEST(GrfQp, WarmStartAlongATrajectoryMatchesColdSolves) {
  // A slowly varying task, as from one 1 kHz tick to the next, with a leg lifting off midway.
  std::mt19937 rng(41);
  testing::RandomGrfOptions options;
  options.groove = true;
  options.max_accel_m_s2 = 4.0;
  const GrfTask start = testing::random_grf_task(rng, options);
  const GrfTask end = testing::random_grf_task(rng, options);
  GrfQp qp;
  GrfSolution cold, warm;
  GrfActiveSet previous{};
  int cold_iterations = 0;
  int warm_iterations = 0;
  for (int tick = 0; tick <= 400; ++tick) {
    const double a = tick / 400.0;
    GrfTask task = start;
    task.wrench_des = (1 - a) * start.wrench_des + a * end.wrench_des;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      task.feet[leg].p_CF_W = (1 - a) * start.feet[leg].p_CF_W + a * end.feet[leg].p_CF_W;
    }
    task.stance[3] = tick < 150 || tick > 250;
    GrfProblem problem;
    ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
    ASSERT_EQ(qp.solve(problem, cold), QpStatus::kOptimal);
    ASSERT_EQ(qp.solve(problem, previous, warm), QpStatus::kOptimal);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_LE((warm.f_W[leg] - cold.f_W[leg]).cwiseAbs().maxCoeff(), 1e-9) << "tick " << tick;
    }
    previous = warm.active;
    cold_iterations += cold.iterations;
    warm_iterations += warm.iterations;
  }
  EXPECT_GT(cold_iterations, 400);
  EXPECT_LT(warm_iterations, cold_iterations / 10);
}

TEST(GrfQp, WarmStartFromAnyActiveSetIsSafe) {
  std::mt19937 rng(51);
  GrfQp qp;
  GrfSolution cold, warm;
  for (int trial = 0; trial < 200; ++trial) {
    testing::RandomGrfOptions options;
    options.groove = trial % 2 == 0;
    options.extra_rows = trial % 3 == 0;
    GrfProblem problem;
    ASSERT_EQ(build_grf_problem(testing::random_grf_task(rng, options), problem), GrfBuildStatus::kOk);
    ASSERT_EQ(qp.solve(problem, cold), QpStatus::kOptimal);
    GrfActiveSet garbage;
    for (auto& leg : garbage) {
      for (RowActivity& a : leg) a = static_cast<RowActivity>(std::uniform_int_distribution<int>(0, 3)(rng));
    }
    ASSERT_EQ(qp.solve(problem, garbage, warm), QpStatus::kOptimal);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_LE((warm.f_W[leg] - cold.f_W[leg]).cwiseAbs().maxCoeff(), 1e-8);
    }
    // Its own solution as the warm start, passed in the same object: nothing to do.
    warm = cold;
    ASSERT_EQ(qp.solve(problem, warm.active, warm), QpStatus::kOptimal);
    EXPECT_EQ(warm.iterations, 0);
  }
}

TEST(GrfQp, IterationLimitIsReported) {
  std::mt19937 rng(61);
  GrfQp::Settings settings;
  settings.max_iterations = 1;
  GrfQp limited(settings);
  GrfQp full;
  GrfSolution s;
  testing::RandomGrfOptions options;
  options.groove = true;
  for (int trial = 0; trial < 50; ++trial) {
    GrfProblem problem;
    ASSERT_EQ(build_grf_problem(testing::random_grf_task(rng, options), problem), GrfBuildStatus::kOk);
    ASSERT_EQ(full.solve(problem, s), QpStatus::kOptimal);
    if (s.iterations < 2) continue;
    EXPECT_EQ(limited.solve(problem, s), QpStatus::kIterationLimit);
    EXPECT_EQ(s.iterations, 1);
    expect_finite(s);
    return;
  }
  FAIL() << "no problem needed two iterations";
}

TEST(GrfQp, IllPosedInputIsRejectedWithoutNaN) {
  GrfProblem good;
  ASSERT_EQ(build_grf_problem(standing_task(), good), GrfBuildStatus::kOk);
  GrfQp qp;
  GrfSolution s;
  const auto expect_rejected = [&](const GrfProblem& problem) {
    EXPECT_EQ(qp.solve(problem, s), QpStatus::kIllPosed);
    for (const Eigen::Vector3d& f : s.f_W) EXPECT_EQ(f, Eigen::Vector3d::Zero());
  };
  GrfProblem p = good;
  p.alpha = 0.0;
  expect_rejected(p);
  p = good;
  p.wrench_des[2] = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(p);
  p = good;
  p.feet[1].w_diag.x() = 0.0;
  expect_rejected(p);
  p = good;
  p.feet[2].rows[1].lo = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(p);
  p = good;
  p.feet[0].p_CF_W.y() = std::numeric_limits<double>::infinity();
  expect_rejected(p);
  p = good;
  p.s_diag[4] = -1.0;
  expect_rejected(p);
  p = good;
  p.feet[3].num_rows = kMaxRowsPerFoot + 1;
  expect_rejected(p);
}

TEST(GrfQp, NoStanceFootIsAnEmptyProblem) {
  GrfTask task = standing_task();
  task.stance = {false, false, false, false};
  GrfProblem problem;
  ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
  GrfQp qp;
  GrfSolution s;
  EXPECT_EQ(qp.solve(problem, s), QpStatus::kOptimal);
  for (const Eigen::Vector3d& f : s.f_W) EXPECT_EQ(f, Eigen::Vector3d::Zero());
}

TEST(GrfQp, SolveDoesNotAllocate) {
  std::mt19937 rng(71);
  testing::RandomGrfOptions options;
  options.groove = true;
  options.extra_rows = true;
  GrfProblem problem;
  ASSERT_EQ(build_grf_problem(testing::random_grf_task(rng, options), problem), GrfBuildStatus::kOk);
  GrfQp qp;
  GrfSolution s;
  qp.solve(problem, s);
  const GrfActiveSet previous = s.active;
  const groove::testing::AllocationCounter counter;
  qp.solve(problem, s);
  qp.solve(problem, previous, s);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace groove::qp
