#pragma once
// Random GRF tasks of the shape the controller produces, drawn from wider ranges than the shared
// benchmark files (which use μ = 0.5, 50° walls, f_min = 0 and world-aligned pyramids), so the
// solvers are also checked on problems nobody tuned them on.

#include <random>

#include "groove/qp/grf_problem.hpp"

namespace groove::qp::testing {

struct RandomGrfOptions {
  bool groove = false;           // V-groove along x with walls at a random 30–60° tilt, else flat
  int num_feet = 4;              // 3: one random leg swings
  bool extra_rows = false;       // up to 3 more rows per foot (torque-limit-like), all satisfiable
  double max_accel_m_s2 = 2.0;   // |desired CoM acceleration|
};

// HyQ-like stance (hips at ±0.3735, ±0.207 m, base 0.55–0.60 m high, CoM ±5 cm, feet ±10 cm),
// μ per foot in [0.3, 0.7], f_min in [5, 40] N, f_max in [600, 1500] N, pyramid yaw about the
// normal uniform in [0, 2π), W per component in [0.5, 2], α log-uniform in [1e-3, 1e-2],
// S = diag(1,1,1,10,10,10) scaled by [0.5, 2], desired wrench m (a + g) and a random moment.
// Every foot's constraint set contains a point, so the QP is feasible.
GrfTask random_grf_task(std::mt19937& rng, const RandomGrfOptions& options);

}  // namespace groove::qp::testing
