#include "groove/qp/grf_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace groove::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A row whose c makes an angle below this (its sine) with the span of the active rows of its foot
// is dependent on them. Rounding leaves about 1e-16 of an exactly dependent row; the angles between
// pyramid faces are tenths of a radian.
constexpr double kSpanSineTol = 1e-9;

using V3 = std::array<double, 3>;

inline double dot3(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline V3 cross3(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline V3 to_v3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

QpStatus GrfQp::solve(const GrfProblem& problem, GrfSolution& out) { return run(problem, false, out); }

QpStatus GrfQp::solve(const GrfProblem& problem, const GrfActiveSet& warm, GrfSolution& out) {
  warm_ = warm;
  return run(problem, true, out);
}

bool GrfQp::load(const GrfProblem& pb) {
  int nf = 0;
  double c_l1_max = 0.0;
  bool infeasible = false;
  bool has_equality = false;
  bool nan_bound = false;
  // Non-finite data shows up as a non-finite sum; bounds may be infinite but not NaN.
  double sum = pb.alpha + pb.wrench_des.sum() + pb.s_diag.sum();
  bool ok = pb.alpha > 0.0 && pb.s_diag.minCoeff() >= 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    slot_of_leg_[leg] = -1;
    if (!pb.stance[leg]) continue;
    const GrfFoot& foot = pb.feet[leg];
    const int n = foot.num_rows;
    ok = ok && foot.w_diag.minCoeff() > 0.0 && n >= 0 && n <= kMaxRowsPerFoot;
    if (!ok) return false;
    const int slot = nf++;
    leg_of_slot_[slot] = leg;
    slot_of_leg_[leg] = slot;
    num_rows_[slot] = n;
    p_[slot] = to_v3(foot.p_CF_W);
    for (int k = 0; k < 3; ++k) {
      w_alpha_[slot][k] = pb.alpha * foot.w_diag[k];
      winv_[slot][k] = 1.0 / w_alpha_[slot][k];
      sum += p_[slot][k] + winv_[slot][k];
    }
    RowBlock& cx = cx_[slot];
    RowBlock& cy = cy_[slot];
    RowBlock& cz = cz_[slot];
    RowBlock& lo = lo_[slot];
    RowBlock& hi = hi_[slot];
    // All kMaxRowsPerFoot entries, padding rows (k >= n) as c = 0 and unbounded: a fixed trip count
    // and no branches, since this runs for every row of every solve.
    for (int k = 0; k < kMaxRowsPerFoot; ++k) {
      const FootRow& row = foot.rows[k];
      const bool real = k < n;
      const double x = real ? row.c.x() : 0.0;
      const double y = real ? row.c.y() : 0.0;
      const double z = real ? row.c.z() : 0.0;
      const double l = real ? row.lo : -kInf;
      const double h = real ? row.hi : kInf;
      cx[k] = x;
      cy[k] = y;
      cz[k] = z;
      lo[k] = l;
      hi[k] = h;
      sum += x + y + z;
      nan_bound |= std::isnan(l) | std::isnan(h);
      infeasible |= (l > h) | (l >= kInfiniteBound) | (h <= -kInfiniteBound);
      has_equality |= l == h;
      c_l1_max = std::max(c_l1_max, std::abs(x) + std::abs(y) + std::abs(z));
    }
    scan_lo_[slot] = lo;
    scan_hi_[slot] = hi;
  }
  nf_ = nf;
  c_l1_max_ = c_l1_max;
  infeasible_rows_ = infeasible;
  has_equality_ = has_equality;
  return ok && !nan_bound && std::isfinite(sum);
}

inline GrfQp::V6 GrfQp::solve_lower(const V6& a) const {
  const double y0 = a[0] * d1_inv_[0];
  const double y1 = a[1] * d1_inv_[1];
  const double y2 = a[2] * d1_inv_[2];
  const double t0 = a[3] - (l21_[0][0] * y0 + l21_[0][1] * y1 + l21_[0][2] * y2);
  const double t1 = a[4] - (l21_[1][0] * y0 + l21_[1][1] * y1 + l21_[1][2] * y2);
  const double t2 = a[5] - (l21_[2][0] * y0 + l21_[2][1] * y1 + l21_[2][2] * y2);
  const double m0 = t0 * l22_inv_diag_[0];
  const double m1 = (t1 - l22_10_ * m0) * l22_inv_diag_[1];
  const double m2 = (t2 - l22_20_ * m0 - l22_21_ * m1) * l22_inv_diag_[2];
  return {y0, y1, y2, m0, m1, m2};
}

inline GrfQp::V6 GrfQp::solve_lower_transposed(const V6& v) const {
  const double z2 = v[5] * l22_inv_diag_[2];
  const double z1 = (v[4] - l22_21_ * z2) * l22_inv_diag_[1];
  const double z0 = (v[3] - l22_10_ * z1 - l22_20_ * z2) * l22_inv_diag_[0];
  return {(v[0] - (l21_[0][0] * z0 + l21_[1][0] * z1 + l21_[2][0] * z2)) * d1_inv_[0],
          (v[1] - (l21_[0][1] * z0 + l21_[1][1] * z1 + l21_[2][1] * z2)) * d1_inv_[1],
          (v[2] - (l21_[0][2] * z0 + l21_[1][2] * z1 + l21_[2][2] * z2)) * d1_inv_[2],
          z0,
          z1,
          z2};
}

inline void GrfQp::subtract_range_part(const V6& v, FootV3& f) const {
  const V6 z = solve_lower_transposed(v);
  const V3 z_f{z[0] * sh_[0], z[1] * sh_[1], z[2] * sh_[2]};
  const V3 z_m{z[3] * sh_[3], z[4] * sh_[4], z[5] * sh_[5]};
  for (int s = 0; s < nf_; ++s) {
    const V3 pz = cross3(p_[s], z_m);
    for (int k = 0; k < 3; ++k) f[s][k] -= winv_[s][k] * (z_f[k] - pz[k]);
  }
}

inline GrfQp::V3 GrfQp::row_c(int row) const {
  const int s = slot_of(row);
  const int k = index_in_foot(row);
  return {cx_[s][k], cy_[s][k], cz_[s][k]};
}

inline double GrfQp::row_dot(int row, const V3& f) const { return dot3(row_c(row), f); }

void GrfQp::factor_wrench(const GrfProblem& pb) {
  // Σ_i A_i Ŵ_i⁻¹ A_iᵀ with A_i = [I; P_i], P_i = [p_i]×, a = Ŵ_i⁻¹, in 3 × 3 blocks:
  // [diag(a), diag(a) P_iᵀ; P_i diag(a), P_i diag(a) P_iᵀ]. The force-force block is diagonal and
  // the moment-force block (kmf) has a zero diagonal.
  V3 kff{};
  std::array<V3, 3> kmf{};
  std::array<V3, 3> kmm{};  // lower triangle
  for (int s = 0; s < nf_; ++s) {
    const V3& a = winv_[s];
    const double px = p_[s][0], py = p_[s][1], pz = p_[s][2];
    for (int k = 0; k < 3; ++k) kff[k] += a[k];
    kmf[0][1] -= pz * a[1];
    kmf[0][2] += py * a[2];
    kmf[1][0] += pz * a[0];
    kmf[1][2] -= px * a[2];
    kmf[2][0] -= py * a[0];
    kmf[2][1] += px * a[1];
    kmm[0][0] += pz * pz * a[1] + py * py * a[2];
    kmm[1][1] += pz * pz * a[0] + px * px * a[2];
    kmm[2][2] += py * py * a[0] + px * px * a[1];
    kmm[1][0] -= px * py * a[2];
    kmm[2][0] -= px * pz * a[1];
    kmm[2][1] -= py * pz * a[0];
  }
  // K = I + S^½ (Σ …) S^½ >= I, so none of the square roots below sees a value below 1.
  for (int k = 0; k < 6; ++k) sh_[k] = std::sqrt(pb.s_diag[k]);
  for (int k = 0; k < 3; ++k) d1_inv_[k] = 1.0 / std::sqrt(1.0 + sh_[k] * sh_[k] * kff[k]);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) l21_[i][j] = sh_[3 + i] * kmf[i][j] * sh_[j] * d1_inv_[j];
  }
  std::array<V3, 3> schur{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j <= i; ++j) {
      schur[i][j] = (i == j ? 1.0 : 0.0) + sh_[3 + i] * sh_[3 + j] * kmm[i][j] -
                    (l21_[i][0] * l21_[j][0] + l21_[i][1] * l21_[j][1] + l21_[i][2] * l21_[j][2]);
    }
  }
  const double l00 = std::sqrt(schur[0][0]);
  l22_inv_diag_[0] = 1.0 / l00;
  l22_10_ = schur[1][0] * l22_inv_diag_[0];
  l22_20_ = schur[2][0] * l22_inv_diag_[0];
  const double l11 = std::sqrt(schur[1][1] - l22_10_ * l22_10_);
  l22_inv_diag_[1] = 1.0 / l11;
  l22_21_ = (schur[2][1] - l22_20_ * l22_10_) * l22_inv_diag_[1];
  l22_inv_diag_[2] = 1.0 / std::sqrt(schur[2][2] - l22_20_ * l22_20_ - l22_21_ * l22_21_);

  // f₀ = Ŵ⁻¹ Āᵀ K⁻¹ S^½ b = −(the range part of L⁻¹ S^½ b), since A_iᵀ z = z_f − p_i × z_m.
  V6 a{};
  for (int k = 0; k < 6; ++k) a[k] = sh_[k] * pb.wrench_des[k];
  for (int s = 0; s < nf_; ++s) f0_[s] = {0.0, 0.0, 0.0};
  subtract_range_part(solve_lower(a), f0_);
  for (int s = 0; s < nf_; ++s) {
    for (int k = 0; k < 3; ++k) f0_[s][k] = -f0_[s][k];
  }
}

void GrfQp::prepare(int row, double sigma) {
  const int slot = slot_of(row);
  const V3 c = row_c(row);
  const V3& wi = winv_[slot];
  cand_e_ = {wi[0] * c[0], wi[1] * c[1], wi[2] * c[2]};
  const V3 pe = cross3(p_[slot], cand_e_);
  cand_v_ = solve_lower({sh_[0] * cand_e_[0], sh_[1] * cand_e_[1], sh_[2] * cand_e_[2],
                         sh_[3] * pe[0], sh_[4] * pe[1], sh_[5] * pe[2]});
  double vv = 0.0;
  for (int k = 0; k < 6; ++k) vv += cand_v_[k] * cand_v_[k];
  cand_gpp_ = dot3(c, cand_e_) - vv;
  for (int j = 0; j < q_; ++j) {
    const V6& vj = act_v_[j];
    double g = -(vj[0] * cand_v_[0] + vj[1] * cand_v_[1] + vj[2] * cand_v_[2] + vj[3] * cand_v_[3] +
                 vj[4] * cand_v_[4] + vj[5] * cand_v_[5]);
    if (slot_of(act_row_[j]) == slot) g += dot3(act_e_[j], c);
    gcol_[j] = sigma * act_sigma_[j] * g;
  }
}

inline void GrfQp::solve_lg(const ActiveArray& b, ActiveArray& x) const {
  for (int i = 0; i < q_; ++i) {
    double s = b[i];
    for (int k = 0; k < i; ++k) s -= Lg_[i][k] * x[k];
    x[i] = s * lg_inv_diag_[i];
  }
}

inline void GrfQp::solve_lg_transposed(const ActiveArray& b, ActiveArray& x) const {
  for (int i = q_ - 1; i >= 0; --i) {
    double s = b[i];
    for (int k = i + 1; k < q_; ++k) s -= Lg_[k][i] * x[k];
    x[i] = s * lg_inv_diag_[i];
  }
}

inline double GrfQp::schur() {
  solve_lg(gcol_, l_);
  double delta = cand_gpp_;
  for (int i = 0; i < q_; ++i) delta -= l_[i] * l_[i];
  return delta;
}

inline void GrfQp::dual_direction() { solve_lg_transposed(l_, r_); }

bool GrfQp::dependent(int row, double delta) const {
  if (q_ == 3 * nf_ || !(delta > kDependenceTol * cand_gpp_)) return true;
  const int slot = slot_of(row);
  const V3 c = row_c(row);
  std::array<V3, 3> span{};
  int k = 0;
  for (int j = 0; j < q_; ++j) {
    if (slot_of(act_row_[j]) != slot) continue;
    if (k == 3) return true;  // three independent rows span the foot's R³
    span[k++] = row_c(act_row_[j]);
  }
  // Squared sines against the squared tolerance.
  constexpr double kTol2 = kSpanSineTol * kSpanSineTol;
  const double c2 = dot3(c, c);
  if (k == 0) return c2 == 0.0;
  if (k == 1) {
    const V3 x = cross3(span[0], c);
    return dot3(x, x) <= kTol2 * dot3(span[0], span[0]) * c2;
  }
  const V3 normal = cross3(span[0], span[1]);
  const double along = dot3(normal, c);
  return along * along <= kTol2 * dot3(normal, normal) * c2;
}

void GrfQp::append(int row, double sigma, double b0, double u, double delta, RowActivity role) {
  const int q = q_;
  state_[row] = role;
  scan_lo_[slot_of(row)][index_in_foot(row)] = -kInf;
  scan_hi_[slot_of(row)][index_in_foot(row)] = kInf;
  act_row_[q] = row;
  act_sigma_[q] = sigma;
  act_b0_[q] = b0;
  u_[q] = u;
  act_e_[q] = cand_e_;
  act_v_[q] = cand_v_;
  for (int j = 0; j < q; ++j) {
    G_[q][j] = gcol_[j];
    G_[j][q] = gcol_[j];
    Lg_[q][j] = l_[j];
  }
  G_[q][q] = cand_gpp_;
  const double diag = std::sqrt(delta);
  Lg_[q][q] = diag;
  lg_inv_diag_[q] = 1.0 / diag;
  ++q_;
}

void GrfQp::drop(int pos) {
  const int row = act_row_[pos];
  const int slot = slot_of(row);
  const int k = index_in_foot(row);
  state_[row] = RowActivity::kInactive;
  scan_lo_[slot][k] = lo_[slot][k];
  scan_hi_[slot][k] = hi_[slot][k];
  for (int j = pos; j + 1 < q_; ++j) {
    act_row_[j] = act_row_[j + 1];
    act_sigma_[j] = act_sigma_[j + 1];
    act_b0_[j] = act_b0_[j + 1];
    u_[j] = u_[j + 1];
    gcol_[j] = gcol_[j + 1];
    act_e_[j] = act_e_[j + 1];
    act_v_[j] = act_v_[j + 1];
  }
  --q_;
  for (int i = 0; i <= q_; ++i) {
    for (int j = pos; j < q_; ++j) G_[i][j] = G_[i][j + 1];
  }
  for (int i = pos; i < q_; ++i) G_[i] = G_[i + 1];
  // Rows above pos of the Cholesky factor only depend on G's leading block: keep them and
  // recompute the rest from G.
  for (int i = pos; i < q_; ++i) {
    for (int j = 0; j <= i; ++j) {
      double s = G_[i][j];
      for (int k = 0; k < j; ++k) s -= Lg_[i][k] * Lg_[j][k];
      if (j < i) {
        Lg_[i][j] = s * lg_inv_diag_[j];
      } else {
        Lg_[i][i] = std::sqrt(std::max(s, std::numeric_limits<double>::min()));
        lg_inv_diag_[i] = 1.0 / Lg_[i][i];
      }
    }
  }
}

void GrfQp::solve_multipliers() {
  for (int i = 0; i < q_; ++i) {
    const int row = act_row_[i];
    u_[i] = act_b0_[i] - act_sigma_[i] * row_dot(row, f0_[slot_of(row)]);
  }
  solve_lg(u_, u_);
  solve_lg_transposed(u_, u_);
}

void GrfQp::add_minv_n(const ActiveArray& w, const V6& v0, FootV3& f) const {
  // M⁻¹ N w = Ŵ⁻¹ N w − Ŵ⁻¹ Āᵀ L⁻ᵀ (Σ_j σ_j w_j v_j), since L⁻¹ Ā Ŵ⁻¹ c_j = v_j.
  V6 vs = v0;
  for (int j = 0; j < q_; ++j) {
    const double wj = act_sigma_[j] * w[j];
    for (int k = 0; k < 6; ++k) vs[k] += wj * act_v_[j][k];
    V3& fs = f[slot_of(act_row_[j])];
    for (int k = 0; k < 3; ++k) fs[k] += wj * act_e_[j][k];
  }
  subtract_range_part(vs, f);
}

void GrfQp::update_forces() {
  f_ = f0_;
  add_minv_n(u_, V6{}, f_);
}

double GrfQp::refine(const GrfProblem& pb) {
  // The residual of M f + ĝ = N u, with M f + ĝ = Ŵ f + AᵀS (A f − b), is needed only as
  // wr = Ŵ⁻¹ ρ:  wr_s = f_s + Ŵ_s⁻¹ (e_f − p_s × e_m − (N u)_s),  e = S (A f − b).
  V6 e{};
  for (int k = 0; k < 6; ++k) e[k] = -pb.wrench_des[k];
  FootV3 nu;
  for (int s = 0; s < nf_; ++s) {
    const V3 m = cross3(p_[s], f_[s]);
    for (int k = 0; k < 3; ++k) {
      e[k] += f_[s][k];
      e[3 + k] += m[k];
    }
    nu[s] = {0.0, 0.0, 0.0};
  }
  for (int k = 0; k < 6; ++k) e[k] *= pb.s_diag[k];
  for (int j = 0; j < q_; ++j) {
    const V3 c = row_c(act_row_[j]);
    const double w = act_sigma_[j] * u_[j];
    V3& ns = nu[slot_of(act_row_[j])];
    for (int k = 0; k < 3; ++k) ns[k] += w * c[k];
  }
  // t = L⁻¹ S^½ A wr, so that c_jᵀ M⁻¹ ρ = c_j · wr − v_j · t.
  const V3 e_m{e[3], e[4], e[5]};
  FootV3 wr;
  V6 a{};
  for (int s = 0; s < nf_; ++s) {
    const V3 pe = cross3(p_[s], e_m);
    for (int k = 0; k < 3; ++k) wr[s][k] = f_[s][k] + winv_[s][k] * (e[k] - pe[k] - nu[s][k]);
    const V3 pw = cross3(p_[s], wr[s]);
    for (int k = 0; k < 3; ++k) {
      a[k] += wr[s][k];
      a[3 + k] += pw[k];
    }
  }
  for (int k = 0; k < 6; ++k) a[k] *= sh_[k];
  const V6 t = solve_lower(a);
  // G δu = Nᵀ M⁻¹ ρ − (Nᵀ f − b0).
  for (int i = 0; i < q_; ++i) {
    const int r = act_row_[i];
    const int slot = slot_of(r);
    const V3 c = row_c(r);
    const V6& v = act_v_[i];
    const double minv_rho = dot3(c, wr[slot]) - (v[0] * t[0] + v[1] * t[1] + v[2] * t[2] +
                                                 v[3] * t[3] + v[4] * t[4] + v[5] * t[5]);
    du_[i] = act_sigma_[i] * (minv_rho - dot3(c, f_[slot])) + act_b0_[i];
  }
  solve_lg(du_, du_);
  solve_lg_transposed(du_, du_);
  // δf = M⁻¹ (N δu − ρ) = Ŵ⁻¹ N δu − wr − (range part of Σ_j σ_j δu_j v_j − t).
  V6 minus_t;
  for (int k = 0; k < 6; ++k) minus_t[k] = -t[k];
  for (int s = 0; s < nf_; ++s) {
    for (int k = 0; k < 3; ++k) wr[s][k] = -wr[s][k];
  }
  add_minv_n(du_, minus_t, wr);
  double step = 0.0;
  for (int s = 0; s < nf_; ++s) {
    for (int k = 0; k < 3; ++k) {
      f_[s][k] += wr[s][k];
      step = std::max(step, std::abs(wr[s][k]));
    }
  }
  for (int j = 0; j < q_; ++j) u_[j] += du_[j];
  return step;
}

int GrfQp::most_violated(double& worst) const {
  worst = -kInf;
  int worst_slot = -1;
  for (int s = 0; s < nf_; ++s) {
    const RowBlock value = cx_[s] * f_[s][0] + cy_[s] * f_[s][1] + cz_[s] * f_[s][2];
    const double m = (scan_lo_[s] - value).max(value - scan_hi_[s]).maxCoeff();
    if (m > worst) {
      worst = m;
      worst_slot = s;
    }
  }
  if (!(worst > settings_.feasibility_tol_N)) return -1;
  const int s = worst_slot;
  const RowBlock value = cx_[s] * f_[s][0] + cy_[s] * f_[s][1] + cz_[s] * f_[s][2];
  const RowBlock violation = (scan_lo_[s] - value).max(value - scan_hi_[s]);
  int k = 0;
  while (k + 1 < kMaxRowsPerFoot && violation[k] != worst) ++k;
  return s * kMaxRowsPerFoot + k;
}

QpStatus GrfQp::finish(QpStatus status, GrfSolution& out) const {
  out.status = status;
  out.iterations = iterations_;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    out.f_W[leg].setZero();
    out.y[leg].fill(0.0);
    out.active[leg].fill(RowActivity::kInactive);
  }
  for (int s = 0; s < nf_; ++s) {
    const int leg = leg_of_slot_[s];
    out.f_W[leg] = {f_[s][0], f_[s][1], f_[s][2]};
    std::copy_n(state_.begin() + s * kMaxRowsPerFoot, kMaxRowsPerFoot, out.active[leg].begin());
  }
  for (int j = 0; j < q_; ++j) {
    const int r = act_row_[j];
    out.y[leg_of_slot_[slot_of(r)]][index_in_foot(r)] = -2.0 * act_sigma_[j] * u_[j];
  }
  return status;
}

QpStatus GrfQp::run(const GrfProblem& pb, bool warm, GrfSolution& out) {
  q_ = 0;
  iterations_ = 0;
  if (!load(pb)) {
    nf_ = 0;
    return finish(QpStatus::kIllPosed, out);
  }
  std::fill_n(state_.begin(), nf_ * kMaxRowsPerFoot, RowActivity::kInactive);
  factor_wrench(pb);
  f_ = f0_;
  if (infeasible_rows_) return finish(QpStatus::kInfeasible, out);

  // Equality rows first, each with a full step; they never leave the active set.
  for (int slot = 0; has_equality_ && slot < nf_; ++slot) {
    for (int k = 0; k < num_rows_[slot]; ++k) {
      if (!(lo_[slot][k] == hi_[slot][k])) continue;
      const int r = slot * kMaxRowsPerFoot + k;
      const double s = row_dot(r, f_[slot]) - lo_[slot][k];
      prepare(r, 1.0);
      const double delta = schur();
      if (dependent(r, delta)) {
        if (std::abs(s) <= settings_.feasibility_tol_N) continue;  // implied by the others
        return finish(QpStatus::kInfeasible, out);
      }
      dual_direction();
      const double t = -s / delta;
      for (int j = 0; j < q_; ++j) u_[j] -= t * r_[j];
      append(r, 1.0, lo_[slot][k], t, delta, RowActivity::kEquality);
      update_forces();
    }
  }

  if (warm) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int slot = slot_of_leg_[leg];
      for (int k = 0; slot >= 0 && k < num_rows_[slot]; ++k) {
        const int r = slot * kMaxRowsPerFoot + k;
        if (state_[r] != RowActivity::kInactive) continue;
        double sigma = 0.0;
        if (warm_[leg][k] == RowActivity::kLower && lo_[slot][k] > -kInfiniteBound) sigma = 1.0;
        if (warm_[leg][k] == RowActivity::kUpper && hi_[slot][k] < kInfiniteBound) sigma = -1.0;
        if (sigma == 0.0) continue;
        prepare(r, sigma);
        const double delta = schur();
        if (dependent(r, delta)) continue;
        append(r, sigma, sigma > 0.0 ? lo_[slot][k] : -hi_[slot][k], 0.0, delta,
               sigma > 0.0 ? RowActivity::kLower : RowActivity::kUpper);
      }
    }
    solve_multipliers();
    for (;;) {
      int worst = -1;
      for (int j = 0; j < q_; ++j) {
        if (state_[act_row_[j]] != RowActivity::kEquality && u_[j] < 0.0 &&
            (worst < 0 || u_[j] < u_[worst])) {
          worst = j;
        }
      }
      if (worst < 0) break;
      drop(worst);
      ++iterations_;
      solve_multipliers();
    }
    update_forces();
  }

  bool refined = false;  // (f_, u_) refined since the last change of the active set
  for (;;) {
    double worst = 0.0;
    const int row = most_violated(worst);
    if (row < 0) {
      if (refined || q_ == 0) return finish(QpStatus::kOptimal, out);
      const double step = refine(pb);
      refined = true;
      // No inactive row can have moved past the tolerance: skip the second scan.
      if (worst + c_l1_max_ * step <= settings_.feasibility_tol_N) {
        return finish(QpStatus::kOptimal, out);
      }
      continue;
    }
    const int slot = slot_of(row);
    const int k = index_in_foot(row);
    const double value = row_dot(row, f_[slot]);
    const double sigma = lo_[slot][k] - value > value - hi_[slot][k] ? 1.0 : -1.0;
    const double b0 = sigma > 0.0 ? lo_[slot][k] : -hi_[slot][k];
    double s = sigma * value - b0;
    double u_new = 0.0;
    prepare(row, sigma);
    for (;;) {
      if (iterations_ >= settings_.max_iterations) return finish(QpStatus::kIterationLimit, out);
      const double delta = schur();
      const bool dep = dependent(row, delta);
      dual_direction();
      // Blocking row: smallest u_j / r_j over inequality rows with r_j > 0, compared as products.
      double best_u = 1.0;
      double best_r = 0.0;
      int blocking = -1;
      for (int j = 0; j < q_; ++j) {
        if (r_[j] > 0.0 && state_[act_row_[j]] != RowActivity::kEquality &&
            (blocking < 0 || u_[j] * best_r < best_u * r_[j])) {
          best_u = u_[j];
          best_r = r_[j];
          blocking = j;
        }
      }
      const double t1 = blocking < 0 ? kInf : best_u / best_r;
      const double t2 = dep ? kInf : std::max(-s, 0.0) / delta;
      if (blocking < 0 && dep) return finish(QpStatus::kInfeasible, out);
      ++iterations_;
      refined = false;
      const double t = std::min(t1, t2);
      for (int j = 0; j < q_; ++j) u_[j] -= t * r_[j];
      u_new += t;
      if (t2 <= t1) {
        append(row, sigma, b0, u_new, delta, sigma > 0.0 ? RowActivity::kLower : RowActivity::kUpper);
        update_forces();
        break;
      }
      // Partial step: the row's slack grows by t δ (nᵀz = δ), and the blocking row leaves.
      if (!dep) s += t * delta;
      drop(blocking);
    }
  }
}

}  // namespace groove::qp
