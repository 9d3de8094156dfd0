#pragma once
// Vocabulary shared by groove's QP solvers: the outcome of a solve, the role of a row in an active
// set, and what counts as an infinite bound.

#include <cstdint>
#include <string_view>

namespace groove::qp {

// Outcome of a solve. The solvers never throw; every path ends in one of these.
enum class QpStatus : std::uint8_t {
  kOptimal = 0,         // the KKT conditions hold to the solver's tolerances
  kInfeasible = 1,      // no point satisfies every row (lb > ub, or contradictory rows)
  kIterationLimit = 2,  // Settings::max_iterations reached; the result is the last iterate
  kIllPosed = 3,        // non-finite data, Hessian not positive definite, sizes beyond capacity
};

constexpr std::string_view to_string(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kIterationLimit: return "iteration_limit";
    case QpStatus::kIllPosed: return "ill_posed";
  }
  return "unknown";
}

// Which bound of a row `lb <= c x <= ub` holds with equality at the solution. A solution's active
// set, fed back to the next solve, is its warm start.
enum class RowActivity : std::int8_t {
  kInactive = 0,
  kLower = 1,     // c x = lb, multiplier y <= 0
  kUpper = 2,     // c x = ub, multiplier y >= 0
  kEquality = 3,  // lb == ub, multiplier of either sign
};

// A bound with |value| >= kInfiniteBound is ±infinity (qpOASES' INFTY; OSQP writes 1e30).
inline constexpr double kInfiniteBound = 1e20;

// A candidate row whose normal n has Schur complement delta <= kDependenceTol * (nᵀH⁻¹n) against
// the active rows (delta / nᵀH⁻¹n is the squared sine of its angle to their span, in the H⁻¹
// metric) is treated as dependent on them: a step along it would divide by rounding. GrfQp, whose
// rows touch one foot each, also decides dependence exactly, foot by foot.
inline constexpr double kDependenceTol = 1e-10;

}  // namespace groove::qp
