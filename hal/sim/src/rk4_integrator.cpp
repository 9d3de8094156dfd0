#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "groove/sim/integrator.hpp"

namespace groove::sim {

std::string_view to_string(IntegratorStatus status) {
  switch (status) {
    case IntegratorStatus::kOk: return "ok";
    case IntegratorStatus::kInvalidArgument: return "invalid argument";
    case IntegratorStatus::kTooMuchWork: return "too much work (max steps reached)";
    case IntegratorStatus::kAccuracyFailure: return "accuracy failure";
    case IntegratorStatus::kConvergenceFailure: return "convergence failure";
    case IntegratorStatus::kRhsFailure: return "right-hand side failure";
    case IntegratorStatus::kSolverFailure: return "solver failure";
  }
  return "unknown";
}

Rk4Integrator::Rk4Integrator(ContinuousSystem& system, double step_s)
    : system_(system), step_s_(step_s) {
  if (!(step_s > 0.0) || !std::isfinite(step_s)) {
    throw std::invalid_argument("Rk4Integrator: step_s = " + std::to_string(step_s) +
                                " must be finite and > 0");
  }
  const auto n = static_cast<std::size_t>(system.state_size());
  for (std::vector<double>* v : {&x_, &k1_, &k2_, &k3_, &k4_, &tmp_}) v->assign(n, 0.0);
  u_.assign(static_cast<std::size_t>(system.input_size()), 0.0);
}

void Rk4Integrator::initialize(double t0, std::span<const double> x0, std::span<const double> u0) {
  if (x0.size() != x_.size() || u0.size() != u_.size()) {
    throw std::invalid_argument("Rk4Integrator::initialize: x0 has " + std::to_string(x0.size()) +
                                " values and u0 " + std::to_string(u0.size()) + ", the system needs " +
                                std::to_string(x_.size()) + " and " + std::to_string(u_.size()));
  }
  t_ = t0;
  std::copy(x0.begin(), x0.end(), x_.begin());
  std::copy(u0.begin(), u0.end(), u_.begin());
  error_ = {};
}

bool Rk4Integrator::rhs(double t, std::span<const double> x, std::span<double> xdot) noexcept {
  ++stats_.rhs_evals;
  return system_.derivatives(t, x, u_, xdot);
}

IntegratorStatus Rk4Integrator::advance_to(double t_next, std::span<const double> u) noexcept {
  if (!(t_next >= t_) || u.size() != u_.size()) {
    error_ = "advance_to: t_next before the current time or input of the wrong size";
    return IntegratorStatus::kInvalidArgument;
  }
  // A one-step method has no history, so an input change needs no restart.
  std::copy(u.begin(), u.end(), u_.begin());
  if (t_next == t_) return IntegratorStatus::kOk;
  const double span = t_next - t_;
  const double steps = std::max(1.0, std::ceil(span / step_s_ * (1.0 - 1e-9)));
  const double h = span / steps;
  const std::size_t n = x_.size();
  const double t_start = t_;
  for (int k = 0; k < static_cast<int>(steps); ++k) {
    const double t = t_start + k * h;
    bool ok = rhs(t, x_, k1_);
    for (std::size_t i = 0; i < n; ++i) tmp_[i] = x_[i] + 0.5 * h * k1_[i];
    ok = ok && rhs(t + 0.5 * h, tmp_, k2_);
    for (std::size_t i = 0; i < n; ++i) tmp_[i] = x_[i] + 0.5 * h * k2_[i];
    ok = ok && rhs(t + 0.5 * h, tmp_, k3_);
    for (std::size_t i = 0; i < n; ++i) tmp_[i] = x_[i] + h * k3_[i];
    ok = ok && rhs(t + h, tmp_, k4_);
    if (!ok) {
      t_ = t;
      error_ = "the system's derivatives() failed";
      return IntegratorStatus::kRhsFailure;
    }
    for (std::size_t i = 0; i < n; ++i) {
      x_[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
    }
    ++stats_.steps;
  }
  t_ = t_next;
  return IntegratorStatus::kOk;
}

IntegratorStatus Rk4Integrator::reset_state(std::span<const double> x) noexcept {
  if (x.size() != x_.size()) {
    error_ = "reset_state: state of the wrong size";
    return IntegratorStatus::kInvalidArgument;
  }
  std::copy(x.begin(), x.end(), x_.begin());
  return IntegratorStatus::kOk;
}

}  // namespace groove::sim
