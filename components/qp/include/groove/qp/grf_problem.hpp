#pragma once
// The ground-reaction-force QP of Focchi et al., eq. (7), for up to four stance feet:
//
//     f* = argmin_f (A f − b)ᵀ S (A f − b) + α fᵀ W f    subject to   lo <= C f <= hi
//
// f stacks the forces of the stance feet (legs in LF RF LH RH order, swing legs skipped), each the
// force the ground exerts on the robot, world frame, N. A = [I₃ … I₃; [p₁]× … [p_c]×] maps them to
// the wrench at the CoM (force N; moment N·m about the CoM, p_i × f_i with p_i from CoM to foot),
// b is the desired wrench, S and W are diagonal weights. Every row of C touches one foot only:
// the friction pyramid (4 rows), the normal-force bounds (1 row) and up to kMaxExtraRowsPerFoot
// rows the caller adds (joint-torque limits, τ affine in that leg's f).
//
// Two descriptions:
//  - GrfTask: what the controller knows per stance foot (position, normal, tangent, μ, force
//    bounds, extra rows); build_grf_problem() turns it into
//  - GrfProblem: the QP data per foot (p_i, W_i, rows c·f_i in [lo, hi]) that GrfQp solves, and
//    that to_dense() expands into the general form ½ fᵀH f + gᵀf, lb <= C f <= ub with
//    H = 2 (AᵀSA + αW), g = −2 AᵀS b (the constant bᵀSb dropped).

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "groove/qp/dense_qp.hpp"
#include "groove/types/robot.hpp"

namespace groove::qp {

using Vector6d = Eigen::Matrix<double, 6, 1>;

inline constexpr int kPyramidRowsPerFoot = 5;   // 4 pyramid faces + normal-force bounds
inline constexpr int kMaxExtraRowsPerFoot = 3;  // e.g. one torque limit per joint of the leg
inline constexpr int kMaxRowsPerFoot = kPyramidRowsPerFoot + kMaxExtraRowsPerFoot;
inline constexpr int kGrfMaxVars = 3 * kNumLegs;                // 12
inline constexpr int kGrfMaxRows = kMaxRowsPerFoot * kNumLegs;  // 32

// One linear row on one foot's force: lo <= c · f_W <= hi (±inf, or |bound| >= kInfiniteBound,
// for none; lo == hi makes it an equality).
struct FootRow {
  Eigen::Vector3d c{Eigen::Vector3d::Zero()};
  double lo = 0.0;
  double hi = 0.0;
};

// --- GrfProblem: the solver's input --------------------------------------------------------------

struct GrfFoot {
  Eigen::Vector3d p_CF_W{Eigen::Vector3d::Zero()};  // CoM to foot, world frame, m
  Eigen::Vector3d w_diag{Eigen::Vector3d::Ones()};  // diagonal of W for f_x, f_y, f_z (> 0)
  int num_rows = 0;                                 // <= kMaxRowsPerFoot
  std::array<FootRow, kMaxRowsPerFoot> rows{};
};

struct GrfProblem {
  FootFlags stance{};                  // which legs carry a force variable
  std::array<GrfFoot, kNumLegs> feet;  // indexed by leg; swing legs ignored
  Vector6d wrench_des{Vector6d::Zero()};  // b = [force (N); moment about the CoM (N·m)], world
  Vector6d s_diag{Vector6d::Ones()};      // diagonal of S (>= 0)
  double alpha = 1e-3;                    // weight of the force regulariser (> 0)
};

// --- GrfTask: the controller's description -------------------------------------------------------

struct FootContact {
  Eigen::Vector3d p_CF_W{Eigen::Vector3d::Zero()};  // CoM to foot, world frame, m
  Eigen::Vector3d n_W{Eigen::Vector3d::UnitZ()};    // unit contact normal (out of the ground)
  Eigen::Vector3d t1_W{Eigen::Vector3d::UnitX()};   // unit tangent ⊥ n_W; t2 = n_W × t1_W
  double mu = 0.5;                                  // friction coefficient of the pyramid
  double f_min_N = 0.0;                             // bounds on the normal force n · f
  double f_max_N = 1500.0;
  Eigen::Vector3d w_diag{Eigen::Vector3d::Ones()};  // diagonal of W for this foot
  int num_extra_rows = 0;                           // <= kMaxExtraRowsPerFoot
  std::array<FootRow, kMaxExtraRowsPerFoot> extra_rows{};
};

struct GrfTask {
  FootFlags stance{};
  std::array<FootContact, kNumLegs> feet{};
  Vector6d wrench_des{Vector6d::Zero()};  // b, as in GrfProblem
  Vector6d s_diag{Vector6d::Ones()};
  double alpha = 1e-3;
};

enum class GrfBuildStatus : std::uint8_t {
  kOk = 0,
  kBadNormal,       // a stance foot's n_W is not a unit vector
  kBadTangent,      // t1_W not unit or not orthogonal to n_W
  kBadFriction,     // mu negative or not finite
  kTooManyRows,     // num_extra_rows outside [0, kMaxExtraRowsPerFoot]
};

// Rows of stance foot i, in this order (the grf_qp v1 layout):
//   (t1 − μn)·f <= 0,  (−t1 − μn)·f <= 0,  (t2 − μn)·f <= 0,  (−t2 − μn)·f <= 0,
//   f_min <= n·f <= f_max,  then the extra rows.
// Per tick: no allocation, no exception. f_min > f_max is not rejected here: the solver reports
// the problem kInfeasible.
GrfBuildStatus build_grf_problem(const GrfTask& task, GrfProblem& out);

// A unit tangent of the plane ⊥ n_W: world x projected on the plane (world y if n_W ∥ x),
// rotated by angle_rad about n_W. Any angle gives a valid pyramid; it sets the pyramid's yaw.
Eigen::Vector3d tangent_about_normal(const Eigen::Vector3d& n_W, double angle_rad);

// Distance of f_W to the nearest pyramid face, in N of tangential force:
// μ (n·f) − max(|t1·f|, |t2·f|); negative outside the pyramid.
double friction_margin_N(const FootContact& contact, const Eigen::Vector3d& f_W);

// The wrench A f the forces produce at the CoM: [Σ f_i; Σ p_i × f_i], stance legs only.
Vector6d achieved_wrench(const GrfProblem& problem, const FootForces& f_W);

// The same QP in the general form for DenseQp: variables in stance-leg order, rows foot by foot.
using GrfDenseProblem = DenseQpProblem<kGrfMaxVars, kGrfMaxRows>;
void to_dense(const GrfProblem& problem, GrfDenseProblem& out);

// Number of stance feet (force variables / 3).
int num_stance_feet(const FootFlags& stance);

}  // namespace groove::qp
