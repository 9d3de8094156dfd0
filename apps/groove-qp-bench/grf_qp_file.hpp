#pragma once
// Reader of the `grf_qp v1` benchmark files (../shared/bench/grf_qp/README.md): GRF QP instances
// with reference optima. Every number is read with std::from_chars, so the values are exactly those
// that were solved. A file that does not follow the format is rejected with one message naming
// file, line and field.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "groove/qp/grf_problem.hpp"
#include "groove/types/robot.hpp"

namespace groove::qp::bench {

inline constexpr int kMaxFeet = kNumLegs;
inline constexpr int kMaxVars = 3 * kMaxFeet;
inline constexpr int kMaxRows = kPyramidRowsPerFoot * kMaxFeet;

struct FootGeometry {
  Eigen::Vector3d p_CF_W;  // foot minus CoM, world, m
  Eigen::Vector3d n_W, t1_W, t2_W;
};

struct GrfQpInstance {
  int line = 0;  // line of the `instance` key, for messages
  int id = 0;
  std::string family;
  int num_feet = 0;                 // c
  std::array<Leg, kMaxFeet> legs{};  // stance legs in foot order (first c)
  double mass_kg = 0.0, mu = 0.0, f_min_N = 0.0, f_max_N = 0.0;
  std::array<FootGeometry, kMaxFeet> feet{};
  Eigen::Matrix<double, 6, kMaxVars> A = Eigen::Matrix<double, 6, kMaxVars>::Zero();  // first 3c cols
  Vector6d b = Vector6d::Zero();
  Vector6d S = Vector6d::Zero();
  double alpha = 0.0;
  Eigen::Matrix<double, kMaxVars, 1> W = Eigen::Matrix<double, kMaxVars, 1>::Zero();
  int num_rows = 0;                                // nc = 5c
  std::array<int, kMaxRows> row_foot{};            // foot index k of row r
  std::array<Eigen::Vector3d, kMaxRows> row_c{};   // coefficients on columns 3k..3k+2
  std::array<double, kMaxRows> dlo{}, dhi{};
  Eigen::Matrix<double, kMaxVars, 1> fref = Eigen::Matrix<double, kMaxVars, 1>::Zero();
  double objref = 0.0;
  std::array<double, kMaxRows> yref{};

  int num_vars() const { return 3 * num_feet; }
};

// Throws std::runtime_error("<path>:<line>: field '<key>': <problem>") on a missing or malformed file.
std::vector<GrfQpInstance> read_grf_qp_file(const std::string& path);

// The structured problem of an instance: p_i from A's columns, the C rows per foot in file order
// (row r of the instance is row r − (first row of its foot) of its foot). A must be
// [I₃ …; [p_i]× …] and the rows of each foot contiguous and in foot order; to_grf_problem() throws
// std::runtime_error naming the instance otherwise. fill_grf_problem() is the same copy without
// the checks, for an instance to_grf_problem() accepted: the benchmark times it with the solve.
GrfProblem to_grf_problem(const GrfQpInstance& instance);
void fill_grf_problem(const GrfQpInstance& instance, GrfProblem& out);

// Largest violation max(dlo − C f, C f − dhi, 0) of the instance's rows (|bound| >= 1e20 is none).
double max_violation_N(const GrfQpInstance& instance, const Eigen::Matrix<double, kMaxVars, 1>& f);

}  // namespace groove::qp::bench
