#include "groove/qp/grf_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "groove/types/check.hpp"

namespace groove::qp {
namespace {

// Tolerance on |n| = 1, |t1| = 1 and n ⊥ t1 of the contact frames the planner sends.
constexpr double kFrameTol = 1e-9;

}  // namespace

int num_stance_feet(const FootFlags& stance) {
  return static_cast<int>(std::count(stance.begin(), stance.end(), true));
}

GrfBuildStatus build_grf_problem(const GrfTask& task, GrfProblem& out) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  out.stance = task.stance;
  out.wrench_des = task.wrench_des;
  out.s_diag = task.s_diag;
  out.alpha = task.alpha;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    GrfFoot& foot = out.feet[leg];
    foot.num_rows = 0;
    if (!task.stance[leg]) continue;
    const FootContact& contact = task.feet[leg];
    const Eigen::Vector3d& n = contact.n_W;
    const Eigen::Vector3d& t1 = contact.t1_W;
    if (!n.allFinite() || std::abs(n.norm() - 1.0) > kFrameTol) return GrfBuildStatus::kBadNormal;
    if (!t1.allFinite() || std::abs(t1.norm() - 1.0) > kFrameTol || std::abs(n.dot(t1)) > kFrameTol) {
      return GrfBuildStatus::kBadTangent;
    }
    if (!std::isfinite(contact.mu) || contact.mu < 0.0) return GrfBuildStatus::kBadFriction;
    if (contact.num_extra_rows < 0 || contact.num_extra_rows > kMaxExtraRowsPerFoot) {
      return GrfBuildStatus::kTooManyRows;
    }
    const Eigen::Vector3d t2 = n.cross(t1);
    const Eigen::Vector3d mu_n = contact.mu * n;
    foot.p_CF_W = contact.p_CF_W;
    foot.w_diag = contact.w_diag;
    foot.rows[0] = {t1 - mu_n, -kInf, 0.0};
    foot.rows[1] = {-t1 - mu_n, -kInf, 0.0};
    foot.rows[2] = {t2 - mu_n, -kInf, 0.0};
    foot.rows[3] = {-t2 - mu_n, -kInf, 0.0};
    foot.rows[4] = {n, contact.f_min_N, contact.f_max_N};
    for (int k = 0; k < contact.num_extra_rows; ++k) {
      foot.rows[kPyramidRowsPerFoot + k] = contact.extra_rows[k];
    }
    foot.num_rows = kPyramidRowsPerFoot + contact.num_extra_rows;
  }
  return GrfBuildStatus::kOk;
}

Eigen::Vector3d tangent_about_normal(const Eigen::Vector3d& n_W, double angle_rad) {
  Eigen::Vector3d reference = Eigen::Vector3d::UnitX() - n_W.x() * n_W;
  if (reference.norm() < 1e-6) reference = Eigen::Vector3d::UnitY() - n_W.y() * n_W;
  reference.normalize();
  return std::cos(angle_rad) * reference + std::sin(angle_rad) * n_W.cross(reference);
}

double friction_margin_N(const FootContact& contact, const Eigen::Vector3d& f_W) {
  const Eigen::Vector3d t2 = contact.n_W.cross(contact.t1_W);
  return contact.mu * contact.n_W.dot(f_W) -
         std::max(std::abs(contact.t1_W.dot(f_W)), std::abs(t2.dot(f_W)));
}

Vector6d achieved_wrench(const GrfProblem& problem, const FootForces& f_W) {
  Vector6d wrench = Vector6d::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!problem.stance[leg]) continue;
    wrench.head<3>() += f_W[leg];
    wrench.tail<3>() += problem.feet[leg].p_CF_W.cross(f_W[leg]);
  }
  return wrench;
}

void to_dense(const GrfProblem& problem, GrfDenseProblem& out) {
  int num_rows = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!problem.stance[leg]) continue;
    // Rows past kMaxRowsPerFoot would be read beyond GrfFoot::rows (GrfQp reports kIllPosed for
    // them; this copy has no status to report).
    GROOVE_CHECK_ARGUMENT(problem.feet[leg].num_rows >= 0 && problem.feet[leg].num_rows <= kMaxRowsPerFoot,
                          "GrfFoot::num_rows within [0, kMaxRowsPerFoot]");
    num_rows += problem.feet[leg].num_rows;
  }
  const int n = 3 * num_stance_feet(problem.stance);
  out.resize(n, num_rows);
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kGrfMaxVars> A(6, n);
  Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kGrfMaxVars, 1> w_alpha(n);
  int col = 0;
  int row = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!problem.stance[leg]) continue;
    const GrfFoot& foot = problem.feet[leg];
    const Eigen::Vector3d& p = foot.p_CF_W;
    A.block<3, 3>(0, col).setIdentity();
    A.block<3, 3>(3, col) << 0.0, -p.z(), p.y(), p.z(), 0.0, -p.x(), -p.y(), p.x(), 0.0;
    w_alpha.segment<3>(col) = problem.alpha * foot.w_diag;
    for (int k = 0; k < foot.num_rows; ++k, ++row) {
      out.C.block<1, 3>(row, col) = foot.rows[k].c.transpose();
      out.lb[row] = foot.rows[k].lo;
      out.ub[row] = foot.rows[k].hi;
    }
    col += 3;
  }
  out.H.noalias() = 2.0 * A.transpose() * problem.s_diag.asDiagonal() * A;
  out.H.diagonal() += 2.0 * w_alpha;
  // The product's rounding need not be symmetric; mirror the lower triangle the solvers read.
  out.H.triangularView<Eigen::StrictlyUpper>() = out.H.transpose();
  out.g.noalias() = -2.0 * A.transpose() * problem.s_diag.cwiseProduct(problem.wrench_des);
}

}  // namespace groove::qp
