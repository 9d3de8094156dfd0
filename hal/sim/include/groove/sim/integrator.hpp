#pragma once
// Continuous-state systems and the integrators that advance them from one HAL tick to the next.
//
// A ContinuousSystem is ẋ = f(t, x, u) with u held constant between ticks (zero-order hold of the
// joint torques). An OdeIntegrator advances it to exactly the next tick time; when u changes the
// right-hand side jumps, so by default the integrator restarts there (a multistep method's
// history is invalid across the jump). Implementations: CvodeIntegrator (cvode_integrator.hpp)
// and Rk4Integrator (a fixed-step test oracle, below).
//
// Real-time contract: advance_to() and reset_state() neither allocate nor throw; every buffer is
// sized when the integrator is constructed.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace groove::sim {

class ContinuousSystem {
 public:
  virtual ~ContinuousSystem() = default;

  virtual int state_size() const = 0;
  virtual int input_size() const = 0;

  // Writes ẋ = f(t, x, u) to xdot (state_size()). Must not allocate or throw. Returns false if ẋ
  // cannot be evaluated at this x (a non-finite value, say): the integrator then retries with a
  // smaller step where it can, and fails the step otherwise.
  virtual bool derivatives(double t, std::span<const double> x, std::span<const double> u,
                           std::span<double> xdot) = 0;
};

enum class IntegratorStatus : std::uint8_t {
  kOk = 0,
  kInvalidArgument,    // t_next before the current time, or a span of the wrong size
  kTooMuchWork,        // max_steps reached before t_next
  kAccuracyFailure,    // the error test failed repeatedly or the step size underflowed
  kConvergenceFailure, // the nonlinear (corrector) iteration failed repeatedly
  kRhsFailure,         // ContinuousSystem::derivatives() returned false and could not recover
  kSolverFailure,      // any other failure of the underlying solver (see last_error())
};
std::string_view to_string(IntegratorStatus status);

// Cumulative work since construction (not reset by restarts).
struct IntegratorStats {
  std::uint64_t steps = 0;
  std::uint64_t rhs_evals = 0;          // every call of derivatives(), finite-difference Jacobians included
  std::uint64_t jacobian_evals = 0;
  std::uint64_t linear_solver_setups = 0;
  std::uint64_t nonlinear_iterations = 0;
  std::uint64_t nonlinear_convergence_failures = 0;
  std::uint64_t error_test_failures = 0;
  std::uint64_t restarts = 0;           // re-initialisations at an input change or a reset_state()
};

class OdeIntegrator {
 public:
  virtual ~OdeIntegrator() = default;

  // Starts at time t0 from state x0 with input u0 held. Configure time: may throw
  // std::invalid_argument for sizes that do not match the system.
  virtual void initialize(double t0, std::span<const double> x0, std::span<const double> u0) = 0;

  // Advances to exactly t_next (≥ time()) holding input u over [time(), t_next]. A u different
  // from the held one (bitwise) is a discontinuity: see each implementation's restart policy.
  // On failure the state and time are those the solver reached.
  virtual IntegratorStatus advance_to(double t_next, std::span<const double> u) noexcept = 0;

  // Replaces the state at the current time (e.g. a renormalised quaternion); the next
  // advance_to() restarts from it. kInvalidArgument (and no change) for a span of the wrong size.
  virtual IntegratorStatus reset_state(std::span<const double> x) noexcept = 0;

  virtual double time() const = 0;
  virtual std::span<const double> state() const = 0;
  virtual IntegratorStats stats() const = 0;
  // Description of the last failure, empty if none.
  virtual std::string_view last_error() const = 0;
};

// Classic fixed-step fourth-order Runge–Kutta. advance_to() splits [t, t_next] into the fewest
// equal steps no longer than step_s, so tick times are hit exactly. Use: a test oracle for the
// adaptive integrators (with a small step it is accurate and has no tolerance logic to share bugs
// with them), not the production plant integrator.
class Rk4Integrator final : public OdeIntegrator {
 public:
  // Throws std::invalid_argument if step_s is not finite and > 0.
  Rk4Integrator(ContinuousSystem& system, double step_s);

  void initialize(double t0, std::span<const double> x0, std::span<const double> u0) override;
  IntegratorStatus advance_to(double t_next, std::span<const double> u) noexcept override;
  IntegratorStatus reset_state(std::span<const double> x) noexcept override;
  double time() const override { return t_; }
  std::span<const double> state() const override { return x_; }
  IntegratorStats stats() const override { return stats_; }
  std::string_view last_error() const override { return error_; }

 private:
  bool rhs(double t, std::span<const double> x, std::span<double> xdot) noexcept;

  ContinuousSystem& system_;
  double step_s_;
  double t_ = 0.0;
  std::vector<double> x_, u_, k1_, k2_, k3_, k4_, tmp_;
  IntegratorStats stats_;
  std::string_view error_;
};

}  // namespace groove::sim
