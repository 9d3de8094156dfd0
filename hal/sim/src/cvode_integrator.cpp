#include "groove/sim/cvode_integrator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <Eigen/LU>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <cvode/cvode_ls.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

namespace groove::sim {

void CvodeConfig::validate(int state_size) const {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("CvodeConfig." + what);
  };
  if (!(rel_tol > 0.0) || !std::isfinite(rel_tol)) {
    fail("rel_tol = " + std::to_string(rel_tol) + ": must be finite and > 0");
  }
  if (!(abs_tol > 0.0) || !std::isfinite(abs_tol)) {
    fail("abs_tol = " + std::to_string(abs_tol) + ": must be finite and > 0");
  }
  if (!abs_tols.empty()) {
    if (abs_tols.size() != static_cast<std::size_t>(state_size)) {
      fail("abs_tols has " + std::to_string(abs_tols.size()) + " values, the system has " +
           std::to_string(state_size) + " states");
    }
    for (std::size_t i = 0; i < abs_tols.size(); ++i) {
      if (!(abs_tols[i] > 0.0) || !std::isfinite(abs_tols[i])) {
        fail("abs_tols[" + std::to_string(i) + "] = " + std::to_string(abs_tols[i]) +
             ": must be finite and > 0");
      }
    }
  }
  if (max_steps < 1) fail("max_steps = " + std::to_string(max_steps) + ": must be >= 1");
  if (!(max_step_s >= 0.0) || !std::isfinite(max_step_s)) {
    fail("max_step_s = " + std::to_string(max_step_s) + ": must be finite and >= 0 (0: no limit)");
  }
  if (jacobian_max_age_steps < 0) {
    fail("jacobian_max_age_steps = " + std::to_string(jacobian_max_age_steps) + ": must be >= 0");
  }
  if (lsetup_max_age_steps < 0) {
    fail("lsetup_max_age_steps = " + std::to_string(lsetup_max_age_steps) + ": must be >= 0");
  }
  if (!(lsetup_max_gamma_change >= 0.0) || !std::isfinite(lsetup_max_gamma_change)) {
    fail("lsetup_max_gamma_change = " + std::to_string(lsetup_max_gamma_change) + ": must be finite and >= 0");
  }
  const int order_cap = method == Method::kBdf ? 5 : 12;
  if (max_order < 0 || max_order > order_cap) {
    fail("max_order = " + std::to_string(max_order) + ": must be in [0, " +
         std::to_string(order_cap) + "] (0: the method's maximum)");
  }
}

namespace {

void check(int flag, const char* call) {
  if (flag != CV_SUCCESS) {
    throw std::runtime_error(std::string("CvodeIntegrator: ") + call + " failed with flag " +
                             std::to_string(flag));
  }
}

template <typename T>
T* check_ptr(T* p, const char* call) {
  if (p == nullptr) throw std::runtime_error(std::string("CvodeIntegrator: ") + call + " failed");
  return p;
}

IntegratorStatus map_flag(int flag) {
  switch (flag) {
    case CV_SUCCESS:
    case CV_TSTOP_RETURN: return IntegratorStatus::kOk;
    case CV_TOO_MUCH_WORK: return IntegratorStatus::kTooMuchWork;
    case CV_TOO_MUCH_ACC:
    case CV_ERR_FAILURE: return IntegratorStatus::kAccuracyFailure;
    case CV_CONV_FAILURE:
    case CV_NLS_FAIL:
    case CV_LSETUP_FAIL:
    case CV_LSOLVE_FAIL: return IntegratorStatus::kConvergenceFailure;
    case CV_RHSFUNC_FAIL:
    case CV_FIRST_RHSFUNC_ERR:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_UNREC_RHSFUNC_ERR: return IntegratorStatus::kRhsFailure;
    default: return IntegratorStatus::kSolverFailure;
  }
}

}  // namespace

struct CvodeIntegrator::Impl {
  ContinuousSystem& system;
  CvodeConfig config;
  int n = 0;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector abs_tols = nullptr;
  N_Vector error_weights = nullptr;  // scratch for the finite-difference Jacobian
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver linear_solver = nullptr;  // dense LU by Eigen (lu_setup / lu_solve below)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd lu_rhs;
  SUNNonlinearSolver nonlinear_solver = nullptr;
  void* cvode = nullptr;
  double t = 0.0;
  std::vector<double> u;
  bool needs_restart = false;
  bool ran_since_init = false;       // CVODE's counters belong to the current run
  bool last_rhs_failed = false;
  std::uint64_t jacobian_rhs_evals = 0;  // cumulative, kept by us (not reset by CVodeReInit)
  IntegratorStats harvested;         // totals of the runs before the last (re)initialisation
  std::array<char, 256> error{};
  std::size_t error_length = 0;

  Impl(ContinuousSystem& s, const CvodeConfig& c) : system(s), config(c), n(s.state_size()) {}

  ~Impl() {
    if (cvode != nullptr) CVodeFree(&cvode);
    if (linear_solver != nullptr) SUNLinSolFreeEmpty(linear_solver);
    if (jacobian != nullptr) SUNMatDestroy(jacobian);
    if (nonlinear_solver != nullptr) SUNNonlinSolFree(nonlinear_solver);
    if (abs_tols != nullptr) N_VDestroy(abs_tols);
    if (error_weights != nullptr) N_VDestroy(error_weights);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }

  std::span<double> y_span() const { return {N_VGetArrayPointer(y), static_cast<std::size_t>(n)}; }

  void set_error(const char* text) noexcept {
    error_length = std::min(std::strlen(text), error.size());
    std::memcpy(error.data(), text, error_length);
  }

  bool call_rhs(sunrealtype t, N_Vector y, double* ydot) {
    const auto size = static_cast<std::size_t>(n);
    last_rhs_failed =
        !system.derivatives(t, {N_VGetArrayPointer(y), size}, u, {ydot, size});
    return !last_rhs_failed;
  }

  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
    // > 0: recoverable, CVODE retries with a smaller step.
    return static_cast<Impl*>(user_data)->call_rhs(t, y, N_VGetArrayPointer(ydot)) ? 0 : 1;
  }

  // Dense finite-difference Jacobian, one column per perturbed state with CVODE's increment
  // rule (max(√u |y_j|, δ_min / w_j), δ_min from the weighted norm of f). CVODE's built-in
  // difference-quotient Jacobian allocates an N_Vector per call; this one uses only
  // preallocated storage.
  static int finite_difference_jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* user_data,
                      N_Vector tmp1, N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
    auto* self = static_cast<Impl*>(user_data);
    constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon();
    constexpr double kMinIncrementFactor = 1000.0;
    if (CVodeGetErrWeights(self->cvode, self->error_weights) != CV_SUCCESS) return -1;
    sunrealtype h = 0.0;
    CVodeGetCurrentStep(self->cvode, &h);
    const double f_norm = N_VWrmsNorm(fy, self->error_weights);
    const double min_increment =
        f_norm != 0.0 ? kMinIncrementFactor * std::abs(h) * kUnitRoundoff * self->n * f_norm : 1.0;
    const double sqrt_roundoff = std::sqrt(kUnitRoundoff);
    double* y_data = N_VGetArrayPointer(y);
    const double* f_data = N_VGetArrayPointer(fy);
    const double* w_data = N_VGetArrayPointer(self->error_weights);
    double* f_perturbed = N_VGetArrayPointer(tmp1);
    for (int j = 0; j < self->n; ++j) {
      const double saved = y_data[j];
      const double increment = std::max(sqrt_roundoff * std::abs(saved), min_increment / w_data[j]);
      y_data[j] += increment;
      ++self->jacobian_rhs_evals;
      const bool ok = self->call_rhs(t, y, f_perturbed);
      y_data[j] = saved;
      if (!ok) return 1;
      double* column = SUNDenseMatrix_Column(J, j);
      for (int i = 0; i < self->n; ++i) column[i] = (f_perturbed[i] - f_data[i]) / increment;
    }
    return 0;
  }

  // The Newton iteration's linear solver: Eigen's partial-pivoting LU on SUNDIALS' dense matrix
  // (column-major, as Eigen's default). It replaces SUNLinSol_Dense, whose unblocked scalar
  // factorisation and back-substitution dominated the cost of a step on the 45–61 states of
  // the robot plant. Factorisation and solve are allocation-free (sized at construction).
  static int lu_setup(SUNLinearSolver solver, SUNMatrix A) {
    auto* self = static_cast<Impl*>(solver->content);
    self->lu.compute(Eigen::Map<const Eigen::MatrixXd>(SUNDenseMatrix_Data(A), self->n, self->n));
    const auto pivots = self->lu.matrixLU().diagonal().array();
    // > 0: recoverable, CVODE retries with a fresh Jacobian or a smaller step.
    return (pivots.isFinite() && pivots != 0.0).all() ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
  }

  static int lu_solve(SUNLinearSolver solver, SUNMatrix /*A*/, N_Vector x, N_Vector b, sunrealtype /*tol*/) {
    auto* self = static_cast<Impl*>(solver->content);
    self->lu_rhs = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(b), self->n);
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(x), self->n) = self->lu.solve(self->lu_rhs);
    return SUNLS_SUCCESS;
  }

  SUNLinearSolver make_lu_solver() {
    SUNLinearSolver solver = check_ptr(SUNLinSolNewEmpty(context), "SUNLinSolNewEmpty");
    solver->content = this;
    solver->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
    solver->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
    solver->ops->setup = &Impl::lu_setup;
    solver->ops->solve = &Impl::lu_solve;
    lu = Eigen::PartialPivLU<Eigen::MatrixXd>(n);
    lu_rhs = Eigen::VectorXd::Zero(n);
    return solver;
  }

  static void on_error(int code, const char* module, const char* function, char* msg,
                       void* user_data) {
    if (code == CV_WARNING) return;  // e.g. "t + h = t": not a failure
    auto* self = static_cast<Impl*>(user_data);
    std::array<char, 256> text{};
    std::snprintf(text.data(), text.size(), "%s %s: %s", module, function, msg);
    self->set_error(text.data());
  }

  IntegratorStats current() const {
    IntegratorStats s;
    if (!ran_since_init) return s;
    long v = 0;
    CVodeGetNumSteps(cvode, &v);
    s.steps = static_cast<std::uint64_t>(v);
    CVodeGetNumRhsEvals(cvode, &v);
    s.rhs_evals = static_cast<std::uint64_t>(v);
    CVodeGetNumLinSolvSetups(cvode, &v);
    s.linear_solver_setups = static_cast<std::uint64_t>(v);
    CVodeGetNumErrTestFails(cvode, &v);
    s.error_test_failures = static_cast<std::uint64_t>(v);
    CVodeGetNumNonlinSolvIters(cvode, &v);
    s.nonlinear_iterations = static_cast<std::uint64_t>(v);
    CVodeGetNumNonlinSolvConvFails(cvode, &v);
    s.nonlinear_convergence_failures = static_cast<std::uint64_t>(v);
    if (config.iteration == CvodeConfig::Iteration::kNewtonDense) {
      CVodeGetNumJacEvals(cvode, &v);
      s.jacobian_evals = static_cast<std::uint64_t>(v);
    }
    return s;
  }

  void harvest() noexcept {
    const IntegratorStats c = current();
    harvested.steps += c.steps;
    harvested.rhs_evals += c.rhs_evals;
    harvested.jacobian_evals += c.jacobian_evals;
    harvested.linear_solver_setups += c.linear_solver_setups;
    harvested.nonlinear_iterations += c.nonlinear_iterations;
    harvested.nonlinear_convergence_failures += c.nonlinear_convergence_failures;
    harvested.error_test_failures += c.error_test_failures;
    ran_since_init = false;
  }

  IntegratorStatus integrate_to(double t_next) noexcept {
    if (needs_restart) {
      if (!reinit()) {
        set_error("advance_to: CVodeReInit failed");
        return IntegratorStatus::kSolverFailure;
      }
      ++harvested.restarts;
    }
    if (CVodeSetStopTime(cvode, t_next) != CV_SUCCESS) {
      set_error("advance_to: CVodeSetStopTime failed");
      return IntegratorStatus::kSolverFailure;
    }
    sunrealtype t_reached = t;
    ran_since_init = true;
    const int flag = CVode(cvode, t_next, y, &t_reached, CV_NORMAL);
    IntegratorStatus status = map_flag(flag);
    if (status != IntegratorStatus::kOk && last_rhs_failed) status = IntegratorStatus::kRhsFailure;
    if (status == IntegratorStatus::kOk) {
      t = t_next;
    } else {
      t = t_reached;
      needs_restart = true;  // the solver's history is not to be trusted after a failure
    }
    return status;
  }

  bool reinit() noexcept {
    harvest();
    needs_restart = false;
    return CVodeReInit(cvode, t, y) == CV_SUCCESS;
  }
};


CvodeIntegrator::CvodeIntegrator(ContinuousSystem& system, const CvodeConfig& config)
    : impl_(std::make_unique<Impl>(system, config)) {
  Impl& m = *impl_;
  if (m.n < 1) throw std::invalid_argument("CvodeIntegrator: the system has no state");
  config.validate(m.n);
  m.u.assign(static_cast<std::size_t>(system.input_size()), 0.0);

  check(SUNContext_Create(nullptr, &m.context), "SUNContext_Create");
  m.y = check_ptr(N_VNew_Serial(m.n, m.context), "N_VNew_Serial");
  N_VConst(0.0, m.y);
  m.cvode = check_ptr(
      CVodeCreate(config.method == CvodeConfig::Method::kBdf ? CV_BDF : CV_ADAMS, m.context),
      "CVodeCreate");
  check(CVodeInit(m.cvode, &Impl::rhs, 0.0, m.y), "CVodeInit");
  check(CVodeSetUserData(m.cvode, &m), "CVodeSetUserData");
  check(CVodeSetErrHandlerFn(m.cvode, &Impl::on_error, &m), "CVodeSetErrHandlerFn");
  if (config.abs_tols.empty()) {
    check(CVodeSStolerances(m.cvode, config.rel_tol, config.abs_tol), "CVodeSStolerances");
  } else {
    m.abs_tols = check_ptr(N_VNew_Serial(m.n, m.context), "N_VNew_Serial");
    std::copy(config.abs_tols.begin(), config.abs_tols.end(), N_VGetArrayPointer(m.abs_tols));
    check(CVodeSVtolerances(m.cvode, config.rel_tol, m.abs_tols), "CVodeSVtolerances");
  }
  check(CVodeSetMaxNumSteps(m.cvode, config.max_steps), "CVodeSetMaxNumSteps");
  if (config.max_step_s > 0.0) check(CVodeSetMaxStep(m.cvode, config.max_step_s), "CVodeSetMaxStep");
  if (config.max_order > 0) check(CVodeSetMaxOrd(m.cvode, config.max_order), "CVodeSetMaxOrd");
  if (config.iteration == CvodeConfig::Iteration::kNewtonDense) {
    m.jacobian = check_ptr(SUNDenseMatrix(m.n, m.n, m.context), "SUNDenseMatrix");
    m.linear_solver = m.make_lu_solver();
    check(CVodeSetLinearSolver(m.cvode, m.linear_solver, m.jacobian), "CVodeSetLinearSolver");
    m.error_weights = check_ptr(N_VNew_Serial(m.n, m.context), "N_VNew_Serial");
    check(CVodeSetJacFn(m.cvode, &Impl::finite_difference_jacobian), "CVodeSetJacFn");
    if (config.jacobian_max_age_steps > 0) {
      check(CVodeSetJacEvalFrequency(m.cvode, config.jacobian_max_age_steps), "CVodeSetJacEvalFrequency");
    }
    if (config.lsetup_max_gamma_change > 0.0) {
      check(CVodeSetDeltaGammaMaxLSetup(m.cvode, config.lsetup_max_gamma_change), "CVodeSetDeltaGammaMaxLSetup");
    }
    if (config.lsetup_max_age_steps > 0) {
      check(CVodeSetLSetupFrequency(m.cvode, config.lsetup_max_age_steps), "CVodeSetLSetupFrequency");
    }
  } else {
    m.nonlinear_solver =
        check_ptr(SUNNonlinSol_FixedPoint(m.y, 0, m.context), "SUNNonlinSol_FixedPoint");
    check(CVodeSetNonlinearSolver(m.cvode, m.nonlinear_solver), "CVodeSetNonlinearSolver");
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::initialize(double t0, std::span<const double> x0,
                                 std::span<const double> u0) {
  Impl& m = *impl_;
  if (x0.size() != static_cast<std::size_t>(m.n) || u0.size() != m.u.size()) {
    throw std::invalid_argument("CvodeIntegrator::initialize: x0 has " + std::to_string(x0.size()) +
                                " values and u0 " + std::to_string(u0.size()) +
                                ", the system needs " + std::to_string(m.n) + " and " +
                                std::to_string(m.u.size()));
  }
  if (!std::isfinite(t0)) throw std::invalid_argument("CvodeIntegrator::initialize: t0 not finite");
  std::copy(x0.begin(), x0.end(), m.y_span().begin());
  std::copy(u0.begin(), u0.end(), m.u.begin());
  m.t = t0;
  m.error_length = 0;
  if (!m.reinit()) throw std::runtime_error("CvodeIntegrator::initialize: CVodeReInit failed");
}

IntegratorStatus CvodeIntegrator::advance_to(double t_next, std::span<const double> u) noexcept {
  Impl& m = *impl_;
  if (!(t_next >= m.t) || u.size() != m.u.size()) {
    m.set_error("advance_to: t_next before the current time or input of the wrong size");
    return IntegratorStatus::kInvalidArgument;
  }
  bool jumped_without_restart = false;
  if (!std::equal(u.begin(), u.end(), m.u.begin(),
                  [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; })) {
    std::copy(u.begin(), u.end(), m.u.begin());
    if (m.config.restart_on_input_change) {
      m.needs_restart = true;
    } else {
      jumped_without_restart = true;
    }
  }
  if (t_next == m.t) return IntegratorStatus::kOk;
  IntegratorStatus status = m.integrate_to(t_next);
  if (jumped_without_restart && status != IntegratorStatus::kOk &&
      status != IntegratorStatus::kRhsFailure) {
    // The history carried across the input jump failed the error test or the corrector:
    // restart from where the solver stopped and try once more.
    m.needs_restart = true;
    status = m.integrate_to(t_next);
  }
  return status;
}

IntegratorStatus CvodeIntegrator::reset_state(std::span<const double> x) noexcept {
  Impl& m = *impl_;
  if (x.size() != static_cast<std::size_t>(m.n)) {
    m.set_error("reset_state: state of the wrong size");
    return IntegratorStatus::kInvalidArgument;
  }
  std::copy(x.begin(), x.end(), m.y_span().begin());
  m.needs_restart = true;
  return IntegratorStatus::kOk;
}

double CvodeIntegrator::time() const { return impl_->t; }

std::span<const double> CvodeIntegrator::state() const { return impl_->y_span(); }

IntegratorStats CvodeIntegrator::stats() const {
  const Impl& m = *impl_;
  IntegratorStats s = m.harvested;
  const IntegratorStats c = m.current();
  s.steps += c.steps;
  s.rhs_evals += c.rhs_evals + m.jacobian_rhs_evals;
  s.jacobian_evals += c.jacobian_evals;
  s.linear_solver_setups += c.linear_solver_setups;
  s.nonlinear_iterations += c.nonlinear_iterations;
  s.nonlinear_convergence_failures += c.nonlinear_convergence_failures;
  s.error_test_failures += c.error_test_failures;
  return s;
}

std::string_view CvodeIntegrator::last_error() const {
  return {impl_->error.data(), impl_->error_length};
}

double CvodeIntegrator::current_step_s() const {
  sunrealtype h = 0.0;
  CVodeGetCurrentStep(impl_->cvode, &h);
  return h;
}

int CvodeIntegrator::last_order() const {
  int q = 0;
  CVodeGetLastOrder(impl_->cvode, &q);
  return q;
}

}  // namespace groove::sim
