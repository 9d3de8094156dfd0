// The debug-build checks of groove::qp (groove/types/check.hpp). The solvers' own input checks
// are statuses (non-finite data, mismatched sizes: QpStatus::kIllPosed; bad contact frames:
// GrfBuildStatus), part of their contract and tested as such; the debug checks catch what has no
// status to report, e.g. to_dense() given a foot with more rows than GrfFoot holds. Compiled out
// with NDEBUG (the default Release build).
#include "groove/qp/grf_problem.hpp"

#include <gtest/gtest.h>

namespace groove::qp {
namespace {

#ifndef NDEBUG

TEST(DebugCheckDeathTest, ToDenseWithMoreRowsThanAFootHoldsAborts) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  GrfTask task;
  task.stance = {true, true, true, true};
  GrfProblem problem;
  ASSERT_EQ(build_grf_problem(task, problem), GrfBuildStatus::kOk);
  GrfDenseProblem dense;
  to_dense(problem, dense);  // a valid problem passes
  EXPECT_EQ(dense.num_vars(), 12);
  problem.feet[2].num_rows = kMaxRowsPerFoot + 1;
  EXPECT_DEATH(to_dense(problem, dense), "groove: to_dense: GrfFoot::num_rows within \\[0, kMaxRowsPerFoot\\]");
  // A swing foot's rows are not read.
  problem.stance[2] = false;
  to_dense(problem, dense);
  EXPECT_EQ(dense.num_vars(), 9);
}

#else

TEST(DebugCheck, CompiledOutWithNDEBUG) {
  GTEST_SKIP() << "NDEBUG is defined: the debug-build checks and their death tests are compiled out "
                  "(build-debugchecks runs them)";
}

#endif

}  // namespace
}  // namespace groove::qp
