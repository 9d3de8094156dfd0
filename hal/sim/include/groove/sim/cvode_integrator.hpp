#pragma once
// OdeIntegrator on SUNDIALS CVODE (6.x): variable-order, variable-step BDF or Adams–Moulton with
// error control, for the plant between HAL ticks.
//
// Held input and restarts. Each advance_to(t_next, u) sets CVODE's stop time to t_next and
// integrates in CV_NORMAL mode, so the solver never steps past the tick and returns the state at
// exactly t_next (not an interpolation beyond it). If u differs from the input held so far, the
// right-hand side is discontinuous at the current time; with restart_on_input_change (default)
// the integrator re-initialises there (CVodeReInit: order 1, a fresh step-size estimate), which
// is the textbook treatment. Without it CVODE carries its multistep history across the jump and
// relies on its error test to cut the step. reset_state() always restarts.
//
// Choices (see hal/sim/README.md for the measurements behind the defaults):
//   method     kBdf (stiff: contacts make the plant stiff) or kAdams (non-stiff)
//   iteration  kNewtonDense (Newton with a dense direct solver and a finite-difference Jacobian;
//              what BDF needs on stiff problems) or kFixedPoint (functional iteration: no
//              Jacobian, cheap per step, only for non-stiff problems, the usual Adams pairing)
//   rel_tol, abs_tol / abs_tols (per component, e.g. tighter on contact anchor states)
//   max_steps  per advance_to(); CVODE's default of 500 is raised
//   max_step_s, max_order
//
// No SUNDIALS type appears in this header; the solver lives behind a pointer to an
// implementation struct.

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "groove/sim/integrator.hpp"

namespace groove::sim {

struct CvodeConfig {
  enum class Method : std::uint8_t { kBdf, kAdams };
  enum class Iteration : std::uint8_t { kNewtonDense, kFixedPoint };

  Method method = Method::kBdf;
  Iteration iteration = Iteration::kNewtonDense;
  double rel_tol = 1e-6;
  double abs_tol = 1e-8;            // every component, unless abs_tols is given
  std::vector<double> abs_tols;     // per component (state_size values), optional
  long max_steps = 100000;          // per advance_to()
  double max_step_s = 0.0;          // 0: no limit
  int max_order = 0;                // 0: the method's maximum (BDF 5, Adams 12)
  // Newton iteration only: the most steps between Jacobian evaluations (CVodeSetJacEvalFrequency)
  // and between linear-solver setups (CVodeSetLSetupFrequency); 0 keeps CVODE's 51 and 20.
  // CVODE re-evaluates earlier when the Newton iteration fails to converge.
  long jacobian_max_age_steps = 0;
  long lsetup_max_age_steps = 0;
  // Newton iteration only: the relative change of γ = h β₀ (step size times the method's
  // coefficient) beyond which the iteration matrix I − γJ is re-formed and re-factored
  // (CVodeSetDeltaGammaMaxLSetup); 0 keeps CVODE's 0.3.
  double lsetup_max_gamma_change = 0.0;
  bool restart_on_input_change = true;

  // Throws std::invalid_argument naming the field and value.
  void validate(int state_size) const;
};

class CvodeIntegrator final : public OdeIntegrator {
 public:
  // Creates the solver for `system` (which must outlive it). Throws std::invalid_argument for a
  // bad config and std::runtime_error if SUNDIALS fails to allocate.
  CvodeIntegrator(ContinuousSystem& system, const CvodeConfig& config);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void initialize(double t0, std::span<const double> x0, std::span<const double> u0) override;
  IntegratorStatus advance_to(double t_next, std::span<const double> u) noexcept override;
  IntegratorStatus reset_state(std::span<const double> x) noexcept override;
  double time() const override;
  std::span<const double> state() const override;
  IntegratorStats stats() const override;
  std::string_view last_error() const override;

  // The step size CVODE would try next and the order it used last (diagnostics).
  double current_step_s() const;
  int last_order() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace groove::sim
