// Every instance of the grf_qp v1 files (tests/data/grf_qp, copies of the shared benchmark set): GrfQp cold, seq4 also
// warm tick after tick, and DenseQp, against the reference optima and by KKT conditions on a dense
// problem built here straight from the file's A, b, S, α, W and C (not through to_dense).

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "grf_qp_file.hpp"
#include "groove/qp/dense_qp.hpp"
#include "groove/qp/grf_problem.hpp"
#include "groove/qp/grf_qp.hpp"
#include "kkt_check.hpp"

namespace groove::qp {
namespace {

using bench::GrfQpInstance;

const std::string kDir = std::string(GROOVE_TEST_DATA_DIR) + "/grf_qp/";

GrfDenseProblem dense_from_file(const GrfQpInstance& inst) {
  const int n = inst.num_vars();
  GrfDenseProblem p;
  p.resize(n, inst.num_rows);
  const Eigen::MatrixXd A = inst.A.leftCols(n);
  const Eigen::MatrixXd H = 2.0 * (A.transpose() * inst.S.asDiagonal() * A);
  p.H = H;
  p.H.diagonal() += 2.0 * inst.alpha * inst.W.head(n);
  p.g = -2.0 * A.transpose() * inst.S.cwiseProduct(inst.b);
  for (int r = 0; r < inst.num_rows; ++r) {
    p.C.block<1, 3>(r, 3 * inst.row_foot[r]) = inst.row_c[r].transpose();
    p.lb[r] = inst.dlo[r];
    p.ub[r] = inst.dhi[r];
  }
  return p;
}

struct Checked {
  double max_err_N = 0.0;
  double max_violation_N = 0.0;
  int count = 0;
};

void check(const GrfQpInstance& inst, const GrfSolution& s, Checked& totals) {
  ASSERT_EQ(s.status, QpStatus::kOptimal) << inst.family << " " << inst.id;
  const int n = inst.num_vars();
  Eigen::VectorXd f(n);
  for (int i = 0; i < inst.num_feet; ++i) f.segment<3>(3 * i) = s.f_W[index(inst.legs[i])];
  Eigen::VectorXd y(inst.num_rows);
  std::array<int, kNumLegs> next{};
  for (int r = 0; r < inst.num_rows; ++r) {
    const int leg = index(inst.legs[inst.row_foot[r]]);
    y[r] = s.y[leg][next[leg]++];
  }
  const GrfDenseProblem dense = dense_from_file(inst);
  const testing::KktResiduals k = testing::kkt_residuals(dense, f, y);
  const long double y_scale = 1 + y.cwiseAbs().maxCoeff();
  EXPECT_LE(k.stationarity, 1e-12L * k.stationarity_scale) << inst.family << " " << inst.id;
  EXPECT_LE(k.sign, 1e-9L * y_scale) << inst.family << " " << inst.id;
  EXPECT_LE(k.complementarity, 1e-8L * y_scale) << inst.family << " " << inst.id;
  totals.max_err_N = std::max(totals.max_err_N, (f - inst.fref.head(n)).cwiseAbs().maxCoeff());
  totals.max_violation_N = std::max(totals.max_violation_N, static_cast<double>(k.primal));
  ++totals.count;
}

class SharedFile : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedFile, GrfQpMatchesTheReferenceOptima) {
  const std::vector<GrfQpInstance> instances = bench::read_grf_qp_file(kDir + GetParam());
  ASSERT_EQ(instances.size(), 2000u);
  GrfQp qp;
  GrfSolution cold, warm;
  Checked cold_totals, warm_totals;
  bool first = true;
  for (const GrfQpInstance& inst : instances) {
    const GrfProblem problem = bench::to_grf_problem(inst);
    qp.solve(problem, cold);
    check(inst, cold, cold_totals);
    if (inst.family == "seq4") {
      // Tick after tick, each warm-started from the previous tick's active set.
      if (first) warm = cold;
      qp.solve(problem, warm.active, warm);
      check(inst, warm, warm_totals);
      first = false;
    }
  }
  EXPECT_EQ(cold_totals.count, 2000);
  EXPECT_LE(cold_totals.max_err_N, 1e-8);
  EXPECT_LE(cold_totals.max_violation_N, 1e-9);
  EXPECT_LE(warm_totals.max_err_N, 1e-8);
  EXPECT_LE(warm_totals.max_violation_N, 1e-9);
}

TEST_P(SharedFile, DenseQpMatchesTheReferenceOptima) {
  const std::vector<GrfQpInstance> instances = bench::read_grf_qp_file(kDir + GetParam());
  DenseQp<kGrfMaxVars, kGrfMaxRows> qp;
  DenseQp<kGrfMaxVars, kGrfMaxRows>::Solution s;
  double max_err = 0.0;
  for (const GrfQpInstance& inst : instances) {
    const GrfDenseProblem dense = dense_from_file(inst);
    ASSERT_EQ(qp.solve(dense, s), QpStatus::kOptimal) << inst.family << " " << inst.id;
    const int n = inst.num_vars();
    max_err = std::max(max_err, (s.x - inst.fref.head(n)).cwiseAbs().maxCoeff());
    const testing::KktResiduals k = testing::kkt_residuals(dense, s.x, s.y);
    EXPECT_LE(k.primal, 1e-9L);
  }
  EXPECT_LE(max_err, 1e-8);
}

TEST_P(SharedFile, BuilderReproducesTheStoredRowsFromTheFootGeometry) {
  // The files store C as computed from the foot lines; the builder must give the same doubles.
  const std::vector<GrfQpInstance> instances = bench::read_grf_qp_file(kDir + GetParam());
  for (const GrfQpInstance& inst : instances) {
    GrfTask task;
    task.wrench_des = inst.b;
    task.s_diag = inst.S;
    task.alpha = inst.alpha;
    for (int i = 0; i < inst.num_feet; ++i) {
      const int leg = index(inst.legs[i]);
      task.stance[leg] = true;
      FootContact& c = task.feet[leg];
      c.p_CF_W = inst.feet[i].p_CF_W;
      c.n_W = inst.feet[i].n_W;
      c.t1_W = inst.feet[i].t1_W;
      c.mu = inst.mu;
      c.f_min_N = inst.f_min_N;
      c.f_max_N = inst.f_max_N;
      c.w_diag = inst.W.segment<3>(3 * i);
      ASSERT_EQ(c.n_W.cross(c.t1_W), inst.feet[i].t2_W);
    }
    GrfProblem built;
    ASSERT_EQ(build_grf_problem(task, built), GrfBuildStatus::kOk);
    const GrfProblem read = bench::to_grf_problem(inst);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      ASSERT_EQ(built.stance[leg], read.stance[leg]);
      if (!read.stance[leg]) continue;
      EXPECT_EQ(built.feet[leg].p_CF_W, read.feet[leg].p_CF_W);  // A agrees with the foot lines
      ASSERT_EQ(built.feet[leg].num_rows, read.feet[leg].num_rows);
      for (int k = 0; k < read.feet[leg].num_rows; ++k) {
        EXPECT_EQ(built.feet[leg].rows[k].c, read.feet[leg].rows[k].c) << inst.id << " row " << k;
        const bool lower_infinite = read.feet[leg].rows[k].lo <= -kInfiniteBound;
        EXPECT_EQ(built.feet[leg].rows[k].lo <= -kInfiniteBound, lower_infinite);
        if (!lower_infinite) {
          EXPECT_EQ(built.feet[leg].rows[k].lo, read.feet[leg].rows[k].lo);
        }
        EXPECT_EQ(built.feet[leg].rows[k].hi, read.feet[leg].rows[k].hi);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(GrfQpV1, SharedFile,
                         ::testing::Values("instances_flat4.txt", "instances_flat3.txt",
                                           "instances_groove.txt", "sequence.txt"));

}  // namespace
}  // namespace groove::qp
