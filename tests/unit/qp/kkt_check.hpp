#pragma once
// KKT residuals of a candidate solution (x, y) of  min ½xᵀHx + gᵀx  s.t.  lb <= Cx <= ub, computed
// in long double from the problem data alone, so a test judges a solver without trusting any of
// its own bookkeeping. Sign convention (OSQP): H x + g + Cᵀy = 0, y >= 0 at an upper bound,
// y <= 0 at a lower bound.

#include <algorithm>
#include <cmath>

#include "groove/qp/dense_qp.hpp"

namespace groove::qp::testing {

struct KktResiduals {
  long double stationarity = 0;     // max_i |(H x + g + Cᵀy)_i|
  long double stationarity_scale = 0;  // max_i Σ|terms of row i|, the size rounding is relative to
  long double primal = 0;           // max_r violation of lb_r <= (Cx)_r <= ub_r
  long double sign = 0;             // max_r |y_r| on the side of a row that has no bound
  long double complementarity = 0;  // max_r |y_r| × distance of (Cx)_r to the bound y_r pushes on

  // Relative stationarity, primal ≤ primal_tol, the rest relative to the multipliers' size.
  bool holds(long double rel_tol, long double primal_tol, long double y_tol,
             long double comp_tol) const {
    return stationarity <= rel_tol * std::max<long double>(1, stationarity_scale) &&
           primal <= primal_tol && sign <= y_tol && complementarity <= comp_tol;
  }
};

template <int MaxVars, int MaxRows, class X, class Y>
KktResiduals kkt_residuals(const DenseQpProblem<MaxVars, MaxRows>& p, const X& x, const Y& y) {
  KktResiduals k;
  const int n = p.num_vars();
  const int m = p.num_rows();
  for (int i = 0; i < n; ++i) {
    long double res = p.g[i];
    long double scale = std::abs(static_cast<long double>(p.g[i]));
    for (int j = 0; j < n; ++j) {
      // H is read from its lower triangle, as the solvers do.
      const long double h = i >= j ? p.H(i, j) : p.H(j, i);
      res += h * x[j];
      scale += std::abs(h * x[j]);
    }
    for (int r = 0; r < m; ++r) {
      res += static_cast<long double>(p.C(r, i)) * y[r];
      scale += std::abs(static_cast<long double>(p.C(r, i)) * y[r]);
    }
    k.stationarity = std::max(k.stationarity, std::abs(res));
    k.stationarity_scale = std::max(k.stationarity_scale, scale);
  }
  for (int r = 0; r < m; ++r) {
    long double value = 0;
    for (int j = 0; j < n; ++j) value += static_cast<long double>(p.C(r, j)) * x[j];
    const bool has_lb = p.lb[r] > -kInfiniteBound;
    const bool has_ub = p.ub[r] < kInfiniteBound;
    if (has_lb) k.primal = std::max(k.primal, p.lb[r] - value);
    if (has_ub) k.primal = std::max(k.primal, value - p.ub[r]);
    const long double yr = y[r];
    if (yr > 0) {
      k.sign = has_ub ? k.sign : std::max(k.sign, yr);
      if (has_ub) k.complementarity = std::max(k.complementarity, yr * std::abs(p.ub[r] - value));
    } else if (yr < 0) {
      k.sign = has_lb ? k.sign : std::max(k.sign, -yr);
      if (has_lb) k.complementarity = std::max(k.complementarity, -yr * std::abs(value - p.lb[r]));
    }
  }
  return k;
}

}  // namespace groove::qp::testing
