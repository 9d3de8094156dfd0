#pragma once
// General dense strictly convex QP with fixed capacity:
//
//     min_x  ½ xᵀ H x + gᵀ x    subject to   lb <= C x <= ub   (row-wise; lb == ub is an equality)
//
// Method: Goldfarb–Idnani dual active set. H = L Lᵀ once; the solver keeps J = L⁻ᵀ Q and the upper
// triangular R with L⁻¹ N = Q [R; 0] (N = normals of the active rows) and updates both with Givens
// rotations when a row enters or leaves, O(n²) per change. It starts from the unconstrained optimum
// (or from a warm active set), keeps the multipliers sign-feasible and adds the most violated row
// until none is violated by more than Settings::feasibility_tol.
//
// Multipliers follow OSQP's convention: H x + g + Cᵀ y = 0, y_r >= 0 when row r is at its upper
// bound, y_r <= 0 at its lower bound, y_r = 0 when inactive.
//
// Capacity is compile time (MaxVars variables, MaxRows rows), sizes are run time. solve() does not
// allocate, does not throw and stops after Settings::max_iterations active-set changes.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "groove/qp/qp_types.hpp"

namespace groove::qp {

template <int MaxVars, int MaxRows>
struct DenseQpProblem {
  static_assert(MaxVars >= 1 && MaxRows >= 1, "capacity must be positive");
  using Hessian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, MaxVars, MaxVars>;
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, MaxRows, MaxVars>;
  using VarVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxVars, 1>;
  using RowVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxRows, 1>;

  Hessian H;     // n × n, symmetric positive definite (only the lower triangle is read)
  VarVector g;   // n
  RowMatrix C;   // m × n
  RowVector lb;  // m, -inf (or <= -kInfiniteBound) for none
  RowVector ub;  // m, +inf (or >= kInfiniteBound) for none

  // Sizes every member for n variables and m rows (no allocation): zero H, g, C, unbounded rows.
  void resize(int num_vars, int num_rows) {
    H.setZero(num_vars, num_vars);
    g.setZero(num_vars);
    C.setZero(num_rows, num_vars);
    lb.setConstant(num_rows, -std::numeric_limits<double>::infinity());
    ub.setConstant(num_rows, std::numeric_limits<double>::infinity());
  }
  int num_vars() const { return static_cast<int>(g.size()); }
  int num_rows() const { return static_cast<int>(lb.size()); }
};

template <int MaxRows>
using ActiveSet = std::array<RowActivity, MaxRows>;

template <int MaxVars, int MaxRows>
struct DenseQpSolution {
  QpStatus status = QpStatus::kIllPosed;
  int iterations = 0;  // active-set changes (additions and removals)
  typename DenseQpProblem<MaxVars, MaxRows>::VarVector x;  // n
  typename DenseQpProblem<MaxVars, MaxRows>::RowVector y;  // m, OSQP sign convention (see above)
  ActiveSet<MaxRows> active{};                             // first m entries used
};

template <int MaxVars, int MaxRows>
class DenseQp {
 public:
  using Problem = DenseQpProblem<MaxVars, MaxRows>;
  using Solution = DenseQpSolution<MaxVars, MaxRows>;
  using Active = ActiveSet<MaxRows>;

  struct Settings {
    int max_iterations = 4 * (MaxVars + MaxRows);  // active-set changes before kIterationLimit
    double feasibility_tol = 1e-10;                // accepted row violation, in the rows' units
  };

  DenseQp() = default;
  explicit DenseQp(const Settings& settings) : settings_(settings) {}

  // Cold start from the unconstrained optimum.
  QpStatus solve(const Problem& problem, Solution& out) { return run(problem, false, out); }

  // Warm start from an active set (e.g. the previous solution's `active`; may alias out.active).
  // Rows whose multipliers come out with the wrong sign are released first, so any set is safe.
  QpStatus solve(const Problem& problem, const Active& warm, Solution& out) {
    warm_ = warm;
    return run(problem, true, out);
  }

 private:
  using Hessian = typename Problem::Hessian;
  using VarVector = typename Problem::VarVector;
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  QpStatus run(const Problem& p, bool warm, Solution& out);
  bool valid(const Problem& p) const;
  bool factor_hessian(const Problem& p);
  // One dual step of Goldfarb–Idnani: d = Jᵀn, primal direction z = J₂d₂, dual direction r = R⁻¹d₁.
  // Returns |d₂|² (n's component outside the span of the active normals, H⁻¹ metric).
  double directions(const VarVector& n, bool want_z);
  void append(int row, double sigma, double b0, double u);  // uses d_ from directions()
  void drop(int pos);
  // Multipliers and x of the equality-constrained problem on the current active set, from scratch.
  void solve_on_active(const Problem& p);
  int most_violated(const Problem& p, double& sigma, double& b0) const;
  QpStatus finish(const Problem& p, QpStatus status, Solution& out) const;

  Settings settings_;
  Active warm_{};
  int n_ = 0;
  int q_ = 0;
  int iterations_ = 0;
  Hessian J_;  // L⁻ᵀ Q
  Hessian R_;  // upper triangular, first q_ columns
  VarVector x0_, x_, d_, z_, np_;
  std::array<int, MaxVars> act_row_{};
  std::array<double, MaxVars> act_sigma_{};  // +1: c x >= lb (or equality), -1: -c x >= -ub
  std::array<double, MaxVars> act_b0_{};
  std::array<double, MaxVars> u_{};          // multipliers of sigma c x >= b0, >= 0 for inequalities
  std::array<double, MaxVars> r_{};
  std::array<RowActivity, MaxRows> state_{};
};

// ---------------------------------------------------------------------------------------------

template <int MaxVars, int MaxRows>
bool DenseQp<MaxVars, MaxRows>::valid(const Problem& p) const {
  const int n = p.num_vars();
  const int m = p.num_rows();
  if (n < 1 || p.H.rows() != n || p.H.cols() != n || p.ub.size() != m || p.C.rows() != m ||
      (m > 0 && p.C.cols() != n)) {
    return false;
  }
  if (!p.H.allFinite() || !p.g.allFinite() || !p.C.allFinite()) return false;
  for (int r = 0; r < m; ++r) {
    if (std::isnan(p.lb[r]) || std::isnan(p.ub[r])) return false;
  }
  return true;
}

template <int MaxVars, int MaxRows>
bool DenseQp<MaxVars, MaxRows>::factor_hessian(const Problem& p) {
  // H = L Lᵀ with L in the lower triangle of R_ (free until the first row enters), then
  // J = L⁻ᵀ: row j of J is column j of L⁻¹, found by forward substitution on e_j.
  const int n = n_;
  Hessian& L = R_;
  L.setZero(n, n);
  for (int j = 0; j < n; ++j) {
    double diag = p.H(j, j);
    for (int k = 0; k < j; ++k) diag -= L(j, k) * L(j, k);
    if (!(diag > 0.0)) return false;
    L(j, j) = std::sqrt(diag);
    for (int i = j + 1; i < n; ++i) {
      double s = p.H(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s / L(j, j);
    }
  }
  J_.setZero(n, n);
  for (int j = 0; j < n; ++j) {
    J_(j, j) = 1.0 / L(j, j);
    for (int i = j + 1; i < n; ++i) {
      double s = 0.0;
      for (int k = j; k < i; ++k) s -= L(i, k) * J_(j, k);
      J_(j, i) = s / L(i, i);
    }
  }
  R_.setZero(n, n);
  return true;
}

template <int MaxVars, int MaxRows>
double DenseQp<MaxVars, MaxRows>::directions(const VarVector& n, bool want_z) {
  const int nv = n_;
  d_.noalias() = J_.transpose() * n;
  double d2 = 0.0;
  for (int i = q_; i < nv; ++i) d2 += d_[i] * d_[i];
  if (want_z) {
    z_.setZero(nv);
    for (int i = q_; i < nv; ++i) z_ += d_[i] * J_.col(i);
  }
  for (int i = q_ - 1; i >= 0; --i) {
    double s = d_[i];
    for (int k = i + 1; k < q_; ++k) s -= R_(i, k) * r_[k];
    r_[i] = s / R_(i, i);
  }
  return d2;
}

template <int MaxVars, int MaxRows>
void DenseQp<MaxVars, MaxRows>::append(int row, double sigma, double b0, double u) {
  // Rotate d₂ onto its first entry; the same rotations applied to J's columns keep d = Jᵀ n.
  for (int j = n_ - 1; j > q_; --j) {
    const double a = d_[j - 1];
    const double b = d_[j];
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h;
    const double s = b / h;
    d_[j - 1] = h;
    d_[j] = 0.0;
    for (int i = 0; i < n_; ++i) {
      const double ji = J_(i, j - 1);
      const double jj = J_(i, j);
      J_(i, j - 1) = c * ji + s * jj;
      J_(i, j) = -s * ji + c * jj;
    }
  }
  for (int i = 0; i <= q_; ++i) R_(i, q_) = d_[i];
  act_row_[q_] = row;
  act_sigma_[q_] = sigma;
  act_b0_[q_] = b0;
  u_[q_] = u;
  ++q_;
}

template <int MaxVars, int MaxRows>
void DenseQp<MaxVars, MaxRows>::drop(int pos) {
  state_[act_row_[pos]] = RowActivity::kInactive;
  for (int k = pos; k + 1 < q_; ++k) {
    act_row_[k] = act_row_[k + 1];
    act_sigma_[k] = act_sigma_[k + 1];
    act_b0_[k] = act_b0_[k + 1];
    u_[k] = u_[k + 1];
    for (int i = 0; i <= k + 1; ++i) R_(i, k) = R_(i, k + 1);
  }
  --q_;
  // R is now upper Hessenberg from column pos on: zero each subdiagonal entry with a rotation of
  // rows (k, k+1), mirrored on J's columns so that J R keeps representing H⁻¹ N.
  for (int k = pos; k < q_; ++k) {
    const double a = R_(k, k);
    const double b = R_(k + 1, k);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h;
    const double s = b / h;
    for (int col = k; col < q_; ++col) {
      const double rk = R_(k, col);
      const double rk1 = R_(k + 1, col);
      R_(k, col) = c * rk + s * rk1;
      R_(k + 1, col) = -s * rk + c * rk1;
    }
    R_(k + 1, k) = 0.0;
    for (int i = 0; i < n_; ++i) {
      const double jk = J_(i, k);
      const double jk1 = J_(i, k + 1);
      J_(i, k) = c * jk + s * jk1;
      J_(i, k + 1) = -s * jk + c * jk1;
    }
  }
}

template <int MaxVars, int MaxRows>
void DenseQp<MaxVars, MaxRows>::solve_on_active(const Problem& p) {
  // With NᵀH⁻¹N = RᵀR and H⁻¹N = J₁R:  a = R⁻ᵀ(b0 − Nᵀx0),  u = R⁻¹a,  x = x0 + J₁a.
  for (int i = 0; i < q_; ++i) {
    double s = act_b0_[i] - act_sigma_[i] * p.C.row(act_row_[i]).dot(x0_);
    for (int k = 0; k < i; ++k) s -= R_(k, i) * r_[k];
    r_[i] = s / R_(i, i);
  }
  x_ = x0_;
  for (int i = 0; i < q_; ++i) x_ += r_[i] * J_.col(i);
  for (int i = q_ - 1; i >= 0; --i) {
    double s = r_[i];
    for (int k = i + 1; k < q_; ++k) s -= R_(i, k) * u_[k];
    u_[i] = s / R_(i, i);
  }
}

template <int MaxVars, int MaxRows>
int DenseQp<MaxVars, MaxRows>::most_violated(const Problem& p, double& sigma, double& b0) const {
  int best = -1;
  double worst = settings_.feasibility_tol;
  for (int r = 0; r < p.num_rows(); ++r) {
    if (state_[r] != RowActivity::kInactive) continue;
    const double value = p.C.row(r).dot(x_);
    if (p.lb[r] > -kInfiniteBound && p.lb[r] - value > worst) {
      worst = p.lb[r] - value;
      best = r;
      sigma = 1.0;
      b0 = p.lb[r];
    }
    if (p.ub[r] < kInfiniteBound && value - p.ub[r] > worst) {
      worst = value - p.ub[r];
      best = r;
      sigma = -1.0;
      b0 = -p.ub[r];
    }
  }
  return best;
}

template <int MaxVars, int MaxRows>
QpStatus DenseQp<MaxVars, MaxRows>::finish(const Problem& p, QpStatus status, Solution& out) const {
  const int m = p.num_rows();
  out.status = status;
  out.iterations = iterations_;
  out.x = x_;
  out.y.setZero(m);
  for (int r = 0; r < m; ++r) out.active[r] = state_[r];
  for (int i = 0; i < q_; ++i) out.y[act_row_[i]] = -act_sigma_[i] * u_[i];
  return status;
}

template <int MaxVars, int MaxRows>
QpStatus DenseQp<MaxVars, MaxRows>::run(const Problem& p, bool warm, Solution& out) {
  n_ = p.num_vars();
  q_ = 0;
  iterations_ = 0;
  const int m = p.num_rows();
  state_.fill(RowActivity::kInactive);
  x_.setZero(n_);
  if (!valid(p) || !factor_hessian(p)) return finish(p, QpStatus::kIllPosed, out);
  x0_.noalias() = J_.transpose() * p.g;
  x0_ = -(J_ * x0_);
  x_ = x0_;
  for (int r = 0; r < m; ++r) {
    if (p.lb[r] > p.ub[r]) return finish(p, QpStatus::kInfeasible, out);
  }

  // Equality rows first, each with a full step; they never leave the active set.
  for (int r = 0; r < m; ++r) {
    if (!(p.lb[r] == p.ub[r]) || std::abs(p.lb[r]) >= kInfiniteBound) continue;
    np_ = p.C.row(r).transpose();
    const double s = np_.dot(x_) - p.lb[r];
    const double d2 = directions(np_, true);
    if (q_ == n_ || d2 <= kDependenceTol * d_.squaredNorm()) {
      if (std::abs(s) <= settings_.feasibility_tol) continue;  // implied by the others
      return finish(p, QpStatus::kInfeasible, out);
    }
    const double t = -s / d2;
    x_ += t * z_;
    for (int i = 0; i < q_; ++i) u_[i] -= t * r_[i];
    append(r, 1.0, p.lb[r], t);
    state_[r] = RowActivity::kEquality;
  }

  bool fresh = false;  // x_ and u_ recomputed from the factors since the last change
  if (warm) {
    for (int r = 0; r < m; ++r) {
      if (state_[r] != RowActivity::kInactive || q_ == n_) continue;
      double sigma = 0.0;
      if (warm_[r] == RowActivity::kLower && p.lb[r] > -kInfiniteBound) sigma = 1.0;
      if (warm_[r] == RowActivity::kUpper && p.ub[r] < kInfiniteBound) sigma = -1.0;
      if (sigma == 0.0) continue;
      np_ = sigma * p.C.row(r).transpose();
      const double d2 = directions(np_, false);
      if (d2 <= kDependenceTol * d_.squaredNorm()) continue;
      append(r, sigma, sigma > 0.0 ? p.lb[r] : -p.ub[r], 0.0);
      state_[r] = sigma > 0.0 ? RowActivity::kLower : RowActivity::kUpper;
    }
    solve_on_active(p);
    for (;;) {
      int worst = -1;
      for (int i = 0; i < q_; ++i) {
        if (state_[act_row_[i]] != RowActivity::kEquality && u_[i] < 0.0 &&
            (worst < 0 || u_[i] < u_[worst])) {
          worst = i;
        }
      }
      if (worst < 0) break;
      drop(worst);
      ++iterations_;
      solve_on_active(p);
    }
    fresh = true;
  }

  for (;;) {
    double sigma = 0.0;
    double b0 = 0.0;
    const int row = most_violated(p, sigma, b0);
    if (row < 0) {
      if (fresh || q_ == 0) return finish(p, QpStatus::kOptimal, out);
      solve_on_active(p);  // remove the drift of the incremental steps, then check again
      fresh = true;
      continue;
    }
    np_ = sigma * p.C.row(row).transpose();
    double s = np_.dot(x_) - b0;
    double u_new = 0.0;
    for (;;) {
      if (iterations_ >= settings_.max_iterations) {
        return finish(p, QpStatus::kIterationLimit, out);
      }
      const double d2 = directions(np_, true);
      const bool dependent = q_ == n_ || d2 <= kDependenceTol * d_.squaredNorm();
      double t1 = kInf;
      int blocking = -1;
      for (int i = 0; i < q_; ++i) {
        if (r_[i] > 0.0 && state_[act_row_[i]] != RowActivity::kEquality && u_[i] / r_[i] < t1) {
          t1 = u_[i] / r_[i];
          blocking = i;
        }
      }
      const double t2 = dependent ? kInf : std::max(-s, 0.0) / d2;
      if (blocking < 0 && dependent) return finish(p, QpStatus::kInfeasible, out);
      ++iterations_;
      fresh = false;
      const double t = std::min(t1, t2);
      if (!dependent) x_ += t * z_;
      for (int i = 0; i < q_; ++i) u_[i] -= t * r_[i];
      u_new += t;
      if (t2 <= t1) {
        append(row, sigma, b0, u_new);
        state_[row] = sigma > 0.0 ? RowActivity::kLower : RowActivity::kUpper;
        break;
      }
      drop(blocking);
      s = np_.dot(x_) - b0;
    }
  }
}

}  // namespace groove::qp
