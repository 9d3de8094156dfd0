// The GRF problem builder: pyramid rows in each foot's tangent frame, the dense form checked
// against the objective's definition, and the reporting helpers.

#include "groove/qp/grf_problem.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "groove/testing/allocation_counter.hpp"
#include "random_grf.hpp"

namespace groove::qp {
namespace {

GrfTask one_foot_task(const Eigen::Vector3d& n, const Eigen::Vector3d& t1, double mu) {
  GrfTask task;
  task.stance = {true, false, false, false};
  task.feet[0].p_CF_W = Eigen::Vector3d(0.3, 0.2, -0.55);
  task.feet[0].n_W = n;
  task.feet[0].t1_W = t1;
  task.feet[0].mu = mu;
  task.feet[0].f_min_N = 10.0;
  task.feet[0].f_max_N = 900.0;
  return task;
}

TEST(GrfProblem, PyramidRowsAreTheFootFrameExpressions) {
  const double wall = 50.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d n(0.0, -std::sin(wall), std::cos(wall));
  const Eigen::Vector3d t1 = tangent_about_normal(n, 0.7);
  const double mu = 0.45;
  GrfProblem problem;
  ASSERT_EQ(build_grf_problem(one_foot_task(n, t1, mu), problem), GrfBuildStatus::kOk);
  const GrfFoot& foot = problem.feet[0];
  ASSERT_EQ(foot.num_rows, kPyramidRowsPerFoot);
  const Eigen::Vector3d t2 = n.cross(t1);
  EXPECT_EQ(foot.rows[0].c, (t1 - mu * n).eval());
  EXPECT_EQ(foot.rows[1].c, (-t1 - mu * n).eval());
  EXPECT_EQ(foot.rows[2].c, (t2 - mu * n).eval());
  EXPECT_EQ(foot.rows[3].c, (-t2 - mu * n).eval());
  EXPECT_EQ(foot.rows[4].c, n);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(foot.rows[k].hi, 0.0);
    EXPECT_LE(foot.rows[k].lo, -kInfiniteBound);
  }
  EXPECT_EQ(foot.rows[4].lo, 10.0);
  EXPECT_EQ(foot.rows[4].hi, 900.0);
  EXPECT_EQ(problem.feet[1].num_rows, 0);
}

TEST(GrfProblem, PyramidContainsExactlyTheForcesWithinFrictionOfTheNormal) {
  // A force with normal part f_n and tangential part along the pyramid's own axes satisfies the
  // rows iff |t1·f| <= μ f_n and |t2·f| <= μ f_n, whatever the wall tilt and pyramid yaw.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d n = Eigen::Vector3d(0.4 * u(rng), 0.4 * u(rng), 1.0).normalized();
    const Eigen::Vector3d t1 = tangent_about_normal(n, 3.2 * u(rng));
    const double mu = 0.5 + 0.2 * u(rng);
    GrfProblem problem;
    ASSERT_EQ(build_grf_problem(one_foot_task(n, t1, mu), problem), GrfBuildStatus::kOk);
    const Eigen::Vector3d t2 = n.cross(t1);
    const double f_n = 300.0;
    const double a = mu * f_n * u(rng);
    const double b = mu * f_n * u(rng);
    const Eigen::Vector3d inside = f_n * n + a * t1 + b * t2;
    const Eigen::Vector3d outside = f_n * n + 1.01 * mu * f_n * (u(rng) > 0 ? t1 : -t2);
    double worst_inside = -INFINITY;
    double worst_outside = -INFINITY;
    for (int k = 0; k < 4; ++k) {
      worst_inside = std::max(worst_inside, problem.feet[0].rows[k].c.dot(inside));
      worst_outside = std::max(worst_outside, problem.feet[0].rows[k].c.dot(outside));
    }
    EXPECT_LE(worst_inside, 1e-9);
    EXPECT_GT(worst_outside, 0.0);
    FootContact contact = one_foot_task(n, t1, mu).feet[0];
    EXPECT_NEAR(friction_margin_N(contact, inside), mu * f_n - std::max(std::abs(a), std::abs(b)), 1e-9);
    EXPECT_LT(friction_margin_N(contact, outside), 0.0);
  }
}

TEST(GrfProblem, TangentAboutNormalIsAUnitTangentRotatingAboutTheNormal) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Vector3d n(u(rng), u(rng), u(rng));
    if (trial == 0) n = Eigen::Vector3d::UnitX();  // the reference axis itself
    n.normalize();
    const double angle = 3.0 * u(rng);
    const Eigen::Vector3d t = tangent_about_normal(n, angle);
    EXPECT_NEAR(t.norm(), 1.0, 1e-12);
    EXPECT_NEAR(t.dot(n), 0.0, 1e-12);
    const Eigen::Vector3d quarter = tangent_about_normal(n, angle + std::numbers::pi / 2);
    EXPECT_LE((quarter - n.cross(t)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(GrfProblem, InvalidContactsAreReported) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  GrfProblem problem;
  EXPECT_EQ(build_grf_problem(one_foot_task(1.1 * z, x, 0.5), problem), GrfBuildStatus::kBadNormal);
  EXPECT_EQ(build_grf_problem(one_foot_task(z, (x + 0.1 * z).normalized(), 0.5), problem),
            GrfBuildStatus::kBadTangent);
  EXPECT_EQ(build_grf_problem(one_foot_task(z, 2.0 * x, 0.5), problem), GrfBuildStatus::kBadTangent);
  EXPECT_EQ(build_grf_problem(one_foot_task(z, x, -0.1), problem), GrfBuildStatus::kBadFriction);
  EXPECT_EQ(build_grf_problem(one_foot_task(z, x, NAN), problem), GrfBuildStatus::kBadFriction);
  GrfTask task = one_foot_task(z, x, 0.5);
  task.feet[0].num_extra_rows = kMaxExtraRowsPerFoot + 1;
  EXPECT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kTooManyRows);
  // A swing leg's data is not looked at.
  task = one_foot_task(z, x, 0.5);
  task.feet[2].n_W = Eigen::Vector3d::Zero();
  EXPECT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
}

TEST(GrfProblem, ExtraRowsFollowThePyramid) {
  GrfTask task = one_foot_task(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), 0.5);
  task.feet[0].num_extra_rows = 2;
  task.feet[0].extra_rows[0] = {Eigen::Vector3d(1, 2, 3), -5.0, 7.0};
  task.feet[0].extra_rows[1] = {Eigen::Vector3d(0, 1, 0), 2.0, 2.0};
  GrfProblem problem;
  ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
  ASSERT_EQ(problem.feet[0].num_rows, kPyramidRowsPerFoot + 2);
  EXPECT_EQ(problem.feet[0].rows[5].c, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(problem.feet[0].rows[5].lo, -5.0);
  EXPECT_EQ(problem.feet[0].rows[6].hi, 2.0);
}

TEST(GrfProblem, DenseFormIsTheObjectiveOfEquationSeven) {
  // ½ fᵀH f + gᵀf + bᵀS b must equal (A f − b)ᵀ S (A f − b) + α fᵀ W f for any f, with A f taken
  // from achieved_wrench (Σ f_i, Σ p_i × f_i) rather than from a matrix.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-300.0, 300.0);
  for (int trial = 0; trial < 200; ++trial) {
    testing::RandomGrfOptions options;
    options.groove = trial % 2 == 1;
    options.num_feet = trial % 3 == 0 ? 3 : 4;
    options.extra_rows = trial % 5 == 0;
    const GrfTask task = testing::random_grf_task(rng, options);
    GrfProblem problem;
    ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
    GrfDenseProblem dense;
    to_dense(problem, dense);
    const int n = 3 * num_stance_feet(task.stance);
    ASSERT_EQ(dense.num_vars(), n);
    FootForces f{};
    Eigen::VectorXd x(n);
    double regulariser = 0.0;
    int col = 0;
    int rows = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!task.stance[leg]) continue;
      f[leg] = Eigen::Vector3d(u(rng), u(rng), u(rng));
      x.segment<3>(col) = f[leg];
      regulariser += task.alpha * f[leg].cwiseProduct(task.feet[leg].w_diag).dot(f[leg]);
      // Rows of this foot touch only its own three columns.
      for (int k = 0; k < problem.feet[leg].num_rows; ++k, ++rows) {
        Eigen::RowVectorXd row = dense.C.row(rows);
        EXPECT_EQ(row.segment<3>(col).transpose(), problem.feet[leg].rows[k].c);
        row.segment<3>(col).setZero();
        EXPECT_EQ(row.cwiseAbs().maxCoeff(), 0.0);
      }
      col += 3;
    }
    EXPECT_EQ(dense.num_rows(), rows);
    const Vector6d residual = achieved_wrench(problem, f) - task.wrench_des;
    const double expected = residual.dot(task.s_diag.cwiseProduct(residual)) + regulariser;
    const double quadratic = 0.5 * x.dot(Eigen::MatrixXd(dense.H) * x) + dense.g.dot(x) +
                             task.wrench_des.dot(task.s_diag.cwiseProduct(task.wrench_des));
    EXPECT_NEAR(quadratic, expected, 1e-9 * (1.0 + expected));
    EXPECT_EQ(Eigen::MatrixXd(dense.H), Eigen::MatrixXd(dense.H).transpose());
  }
}

TEST(GrfProblem, AchievedWrenchIsForceAndMomentAboutTheCom) {
  GrfProblem problem;
  problem.stance = {true, true, false, false};
  problem.feet[0].p_CF_W = Eigen::Vector3d(0.4, 0.2, -0.5);
  problem.feet[1].p_CF_W = Eigen::Vector3d(0.4, -0.2, -0.5);
  problem.feet[2].p_CF_W = Eigen::Vector3d(9, 9, 9);  // swing: ignored
  FootForces f{};
  f[0] = Eigen::Vector3d(0, 0, 100);
  f[1] = Eigen::Vector3d(0, 0, 100);
  f[2] = Eigen::Vector3d(1, 1, 1);
  const Vector6d w = achieved_wrench(problem, f);
  // Equal vertical forces ahead of the CoM pitch it nose up: moment −y, and no roll.
  EXPECT_NEAR(w[2], 200.0, 1e-12);
  EXPECT_NEAR(w[3], 0.0, 1e-12);
  EXPECT_NEAR(w[4], -80.0, 1e-12);
  EXPECT_NEAR(w[5], 0.0, 1e-12);
}

TEST(GrfProblem, BuildingDoesNotAllocate) {
  std::mt19937 rng(1);
  testing::RandomGrfOptions options;
  options.extra_rows = true;
  const GrfTask task = testing::random_grf_task(rng, options);
  GrfProblem problem;
  GrfDenseProblem dense;
  const groove::testing::AllocationCounter counter;
  build_grf_problem(task, problem);
  to_dense(problem, dense);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace groove::qp
