#pragma once
// Structured solver for the GRF QP (grf_problem.hpp): Goldfarb–Idnani dual active set in range-space
// form, exploiting that the Hessian is diagonal plus rank 6 and that every row touches one foot.
//
// With M = H/2 = Ŵ + ĀᵀĀ (Ŵ = αW diagonal, Ā = S^½A, 6 × 3c), Woodbury gives
//     M⁻¹ = Ŵ⁻¹ − Ŵ⁻¹Āᵀ K⁻¹ ĀŴ⁻¹,   K = I₆ + ĀŴ⁻¹Āᵀ = L Lᵀ,
// so one 6 × 6 Cholesky replaces the 12 × 12 one, the unconstrained optimum is
// f₀ = Ŵ⁻¹ĀᵀK⁻¹S^½b, and for a row r (foot i, coefficients c_r) with e_r = Ŵ_i⁻¹c_r and
// v_r = L⁻¹Ā_i e_r:   c_rᵀM⁻¹c_s = [same foot] c_rᵀe_s − v_rᵀv_s.
// The solver keeps the Cholesky factor of G = NᵀM⁻¹N over the active rows N (k × k, k <= 12),
// appends a row in O(k²), recomputes the trailing rows after a removal, and rebuilds f from the
// multipliers: f = f₀ + M⁻¹N u in O(6k). H and its factor are never formed. The Woodbury form
// loses digits to cancellation (M⁻¹ is small on the range of Aᵀ, Ŵ⁻¹ is large), so the final
// active set gets one step of iterative refinement with residuals of M itself.
//
// Multipliers follow OSQP's convention for the QP ½fᵀHf + gᵀf (H = 2(AᵀSA + αW), g = −2AᵀSb):
// H f + g + Cᵀy = 0, y >= 0 at an upper bound, y <= 0 at a lower bound.
//
// solve() does not allocate, does not throw, and stops after Settings::max_iterations changes.

#include <array>

#include <Eigen/Core>

#include "groove/qp/grf_problem.hpp"
#include "groove/qp/qp_types.hpp"
#include "groove/types/robot.hpp"

namespace groove::qp {

// Per leg, per row (GrfFoot::rows order): the role of the row at the solution.
using GrfActiveSet = std::array<std::array<RowActivity, kMaxRowsPerFoot>, kNumLegs>;

struct GrfSolution {
  QpStatus status = QpStatus::kIllPosed;
  int iterations = 0;  // active-set changes (additions and removals)
  FootForces f_W{};    // ground force on the robot per leg, world, N; zero for legs not in stance
  std::array<std::array<double, kMaxRowsPerFoot>, kNumLegs> y{};  // row multipliers, OSQP sign
  GrfActiveSet active{};
};

class GrfQp {
 public:
  struct Settings {
    // Active-set changes before kIterationLimit. The most seen over 200 000 random problems of the
    // tests' generator (3–4 feet, walls, extra rows, |a| <= 6 m/s²) was 34.
    int max_iterations = 100;
    double feasibility_tol_N = 1e-10;  // accepted row violation
  };

  GrfQp() = default;
  explicit GrfQp(const Settings& settings) : settings_(settings) {}

  // Cold start from the unconstrained optimum.
  QpStatus solve(const GrfProblem& problem, GrfSolution& out);
  // Warm start from an active set (the previous tick's `active`; may alias out.active). Rows whose
  // multipliers come out with the wrong sign are released first, so any set is safe.
  QpStatus solve(const GrfProblem& problem, const GrfActiveSet& warm, GrfSolution& out);

 private:
  // The kernels work on plain arrays: the 3- and 6-vectors are written entry by entry by the
  // triangular solves, and Eigen's 2-wide packet loads of freshly stored entries stall on
  // store-to-load forwarding (the top stalls in the profile of an Eigen-vector version). The rows,
  // read as whole packets by the scan, are Eigen arrays, one padded block of kMaxRowsPerFoot per foot.
  using V3 = std::array<double, 3>;
  using V6 = std::array<double, 6>;
  using FootV3 = std::array<V3, kNumLegs>;
  using ActiveArray = std::array<double, kGrfMaxVars>;
  using RowBlock = Eigen::Array<double, kMaxRowsPerFoot, 1>;
  using FootRows = std::array<RowBlock, kNumLegs>;

  // Row r of the packed problem is row k = r % kMaxRowsPerFoot of stance slot r / kMaxRowsPerFoot.
  static int slot_of(int row) { return static_cast<int>(static_cast<unsigned>(row) / kRowsPerSlot); }
  static int index_in_foot(int row) { return static_cast<int>(static_cast<unsigned>(row) % kRowsPerSlot); }
  static constexpr unsigned kRowsPerSlot = kMaxRowsPerFoot;  // unsigned: a shift and a mask

  QpStatus run(const GrfProblem& problem, bool warm, GrfSolution& out);
  bool load(const GrfProblem& problem);
  void factor_wrench(const GrfProblem& problem);
  // v = L⁻¹ a and v = L⁻ᵀ v with the block factor of K (its force-force block is diagonal).
  V6 solve_lower(const V6& a) const;
  V6 solve_lower_transposed(const V6& v) const;
  // f_s −= Ŵ_s⁻¹ A_sᵀ S^½ L⁻ᵀ v for every stance foot s.
  void subtract_range_part(const V6& v, FootV3& f) const;
  V3 row_c(int row) const;
  double row_dot(int row, const V3& f) const;
  // e, v and G_pp of a candidate row with normal sigma·c, and its G column against the active rows.
  void prepare(int row, double sigma);
  double schur();         // l = Lg⁻¹ gcol; returns the Schur complement δ = G_pp − |l|²
  void dual_direction();  // r = Lg⁻ᵀ l
  // x = Lg⁻¹ b and x = Lg⁻ᵀ b over the active rows (x may be b).
  void solve_lg(const ActiveArray& b, ActiveArray& x) const;
  void solve_lg_transposed(const ActiveArray& b, ActiveArray& x) const;
  // Whether the candidate row's normal is (numerically) a combination of the active normals.
  // Every row touches one foot, so it is iff its c lies in the span of the active rows' c at the
  // same foot, an exact test in R³; the Schur complement δ guards the rest of the arithmetic.
  bool dependent(int row, double delta) const;
  void append(int row, double sigma, double b0, double u, double delta, RowActivity role);
  void drop(int pos);
  void solve_multipliers();  // u = G⁻¹ (b0 − Nᵀ f₀)
  void update_forces();      // f = f₀ + M⁻¹ N u
  // f += M⁻¹ N w for weights w of the active rows, with the Woodbury form, less the range part
  // of v0 (Ŵ⁻¹ĀᵀL⁻ᵀ v0; zero for the plain product).
  void add_minv_n(const ActiveArray& w, const V6& v0, FootV3& f) const;
  // One step of iterative refinement of (f, u) on the active set: the KKT residuals are formed
  // from M = Ŵ + AᵀSA itself, so the rounding of the Woodbury form does not limit the accuracy.
  // Returns max |δf|.
  double refine(const GrfProblem& problem);
  // The inactive row with the largest violation above the tolerance, or -1; `worst` gets the
  // largest violation of any inactive row (negative: the smallest margin).
  int most_violated(double& worst) const;
  QpStatus finish(QpStatus status, GrfSolution& out) const;

  Settings settings_;
  GrfActiveSet warm_{};

  // Stance feet, packed ("slots"), and their rows.
  int nf_ = 0;
  std::array<int, kNumLegs> leg_of_slot_{}, slot_of_leg_{}, num_rows_{};
  FootV3 p_{}, w_alpha_{}, winv_{}, f0_{}, f_{};
  FootRows cx_{}, cy_{}, cz_{}, lo_{}, hi_{};  // padding rows: c = 0, unbounded
  FootRows scan_lo_{}, scan_hi_{};  // bounds the scan tests: ±inf for active and padding rows
  std::array<RowActivity, kGrfMaxRows> state_{};
  bool infeasible_rows_ = false;  // some row has lo > hi (or an infinite equality)
  bool has_equality_ = false;
  double c_l1_max_ = 0.0;  // max over rows of |c|₁: bounds how far a force change moves a row

  // K = L Lᵀ with L = [diag(1/d1_inv); L21 L22] in 3 × 3 blocks, L22 lower triangular; sh = S^½.
  V6 sh_{};
  V3 d1_inv_{};
  std::array<V3, 3> l21_{};
  double l22_10_ = 0.0, l22_20_ = 0.0, l22_21_ = 0.0;
  V3 l22_inv_diag_{};

  // Active rows (independent, so at most 12) and the Cholesky factor Lg of their G.
  int q_ = 0;
  int iterations_ = 0;
  std::array<int, kGrfMaxVars> act_row_{};
  ActiveArray act_sigma_{}, act_b0_{}, u_{}, r_{}, l_{}, gcol_{}, du_{}, lg_inv_diag_{};
  std::array<V3, kGrfMaxVars> act_e_{};
  std::array<V6, kGrfMaxVars> act_v_{};
  std::array<ActiveArray, kGrfMaxVars> G_{}, Lg_{};  // row-major, leading q × q block used

  // Candidate row being added.
  V3 cand_e_{};
  V6 cand_v_{};
  double cand_gpp_ = 0.0;
};

}  // namespace groove::qp
