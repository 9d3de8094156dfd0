#include "groove/evaluation/run_evaluator.hpp"
#include "groove/types/mode_names.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace groove::evaluation {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kMarginTolerance_N = 1e-6;

template <typename T>
std::uint64_t tick_of(const T& sample) {
  return sample.tick;
}

Percentiles percentiles(std::vector<double> samples) {
  Percentiles p;
  p.samples = samples.size();
  if (samples.empty()) return p;
  std::sort(samples.begin(), samples.end());
  const auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size()))) - 1;
    return samples[std::min(i, samples.size() - 1)];
  };
  p.median = at(0.5);
  p.p99 = at(0.99);
  p.p999 = at(0.999);
  p.max = samples.back();
  return p;
}

// Within this of the cone's edge a force counts as inside (rounding of the recorded values).
constexpr double kConeTolerance = 1e-9;

// |f − f_n n| / f_n of a force f on a surface of unit normal n; +inf where f_n <= 0.
double friction_ratio(const Eigen::Vector3d& f, const Eigen::Vector3d& n, double& f_n) {
  f_n = f.dot(n);
  if (!(f_n > 0.0)) return std::numeric_limits<double>::infinity();
  return (f - f_n * n).norm() / f_n;
}

std::string foot_name(int foot) { return foot >= 0 ? std::string(kLegNames[static_cast<std::size_t>(foot)]) : "none"; }

double tilt_rad(const Eigen::Quaterniond& q_WB) {
  const double cos_tilt = std::clamp((q_WB * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0);
  return std::acos(cos_tilt);
}

}  // namespace

RunEvaluator::RunEvaluator(const EvaluationConfig& config) : config_(config) {
  if (!(config.rate_hz > 0.0) || !(config.settle_s >= 0.0) || !(config.fall_tilt_deg > 0.0) ||
      !(config.fall_drop_m > 0.0) || !(config.loaded_force_N > 0.0) || !std::isfinite(config.loaded_force_N)) {
    throw std::invalid_argument(
        "evaluation: rate_hz, fall_tilt_deg, fall_drop_m and loaded_force_N must be > 0, settle_s >= 0");
  }
  qp_solve_us_.reserve(1 << 16);
  latency_us_.reserve(1 << 16);
}

double RunEvaluator::time_of(std::uint64_t tick) const {
  return tick >= first_tick_ ? static_cast<double>(tick - first_tick_) / config_.rate_hz : 0.0;
}

bool RunEvaluator::judged(std::uint64_t tick) const { return started_ && time_of(tick) >= config_.settle_s; }

double RunEvaluator::distance_m() const { return (last_p_WC_ - start_p_WC_).head<2>().norm(); }

void RunEvaluator::add_truth(const GroundTruth& truth) {
  if (!started_) {
    started_ = true;
    first_tick_ = truth.tick;
    start_p_WC_ = truth.p_WC;
    expected_com_height_m_ = truth.p_WC.z();
  }
  ++truth_ticks_;
  const double t = time_of(truth.tick);
  sim_time_s_ = std::max(sim_time_s_, t);
  last_p_WC_ = truth.p_WC;
  if (!fell_ && (tilt_rad(truth.q_WB) * kRadToDeg > config_.fall_tilt_deg ||
                 expected_com_height_m_ - truth.p_WC.z() > config_.fall_drop_m)) {
    fell_ = true;
    fell_at_s_ = t;
  }
  const double dt = 1.0 / config_.rate_hz;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    StancePhase& phase = phases_[i];
    if (!truth.foot_contact[i]) {
      if (phase.active) close_phase(i, t);
      continue;
    }
    if (!phase.active) {
      phase = StancePhase{};
      phase.active = true;
      touched_down_[i] = true;
    }
    const Eigen::Vector3d slip_step_W = truth.v_slip_W[i] * dt;
    phase.slip_from_touchdown_W += slip_step_W;
    drift_path_m_[i] += slip_step_W.norm();
    if (t < config_.settle_s) {
      settle_slip_W_[i] += slip_step_W;
      continue;
    }
    phase.judged = true;
    phase.slip_W += truth.v_slip_W[i] * dt;
    phase.path_m += truth.v_slip_W[i].norm() * dt;
  }
  truths_.put(truth.tick, truth);
  if (const PlannerReference* reference = references_.find(truth.tick, tick_of<PlannerReference>)) {
    pair_reference(*reference, truth);
  }
  if (const BaseState* estimate = estimates_.find(truth.tick, tick_of<BaseState>)) pair_estimate(*estimate, truth);
  try_desired_cone(truth.tick);
  if (truth.tick > 0) try_force_tracking(truth.tick - 1);
}

void RunEvaluator::close_phase(std::size_t foot, double t) {
  StancePhase& phase = phases_[foot];
  phase.active = false;
  max_slip_from_touchdown_m_ = std::max(max_slip_from_touchdown_m_, phase.slip_from_touchdown_W.norm());
  if (!phase.judged) return;
  ++stance_phases_;
  const double slip = phase.slip_W.norm();
  if (slip > max_slip_m_) {
    max_slip_m_ = slip;
    max_slip_foot_ = static_cast<int>(foot);
    max_slip_at_s_ = t;
  }
  max_slip_path_m_ = std::max(max_slip_path_m_, phase.path_m);
}

void RunEvaluator::add_reference(const PlannerReference& reference) {
  if (reference.mode == PlannerMode::kCrawl || reference.mode == PlannerMode::kStopping) ++crawl_ticks_;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    if (reference.stance[i] && !last_stance_[i]) ++steps_;
  }
  last_stance_ = reference.stance;
  last_mode_ = reference.mode;
  references_.put(reference.tick, reference);
  if (const GroundTruth* truth = truths_.find(reference.tick, tick_of<GroundTruth>)) pair_reference(reference, *truth);
  try_desired_cone(reference.tick);
}

void RunEvaluator::pair_reference(const PlannerReference& reference, const GroundTruth& truth) {
  if (reference.mode == PlannerMode::kIdle) return;
  // The planner plans in the frame of its state source: with the estimator, that frame is offset
  // from the simulator's by the estimate's error at convergence.
  const Eigen::Vector3d p_WC = truth.p_WC + (has_first_estimate_ ? first_position_error_ : Eigen::Vector3d::Zero());
  expected_com_height_m_ = reference.p_WC.z() - (p_WC.z() - truth.p_WC.z());
  if (!judged(truth.tick)) return;
  const double e_com = (p_WC - reference.p_WC).norm();
  const double e_rot = Eigen::AngleAxisd(reference.q_WB.toRotationMatrix() * truth.q_WB.toRotationMatrix().transpose()).angle();
  if (e_com > max_com_error_m_) {
    max_com_error_m_ = e_com;
    max_com_error_at_s_ = time_of(truth.tick);
  }
  sum_sq_com_error_ += e_com * e_com;
  max_orientation_error_rad_ = std::max(max_orientation_error_rad_, e_rot);
  ++tracking_ticks_;
  count_actual_cone(truth, reference);
}

void RunEvaluator::ConeCount::add(double ratio, double mu_controller, double mu_true, std::size_t foot, double t) {
  ++contacts;
  if (ratio <= mu_controller + kConeTolerance) ++in_controller;
  if (ratio <= mu_true + kConeTolerance) ++in_true;
  if (ratio > max_ratio) {
    max_ratio = ratio;
    max_ratio_foot = static_cast<int>(foot);
    max_ratio_at_s = t;
  }
}

ConeFigures RunEvaluator::ConeCount::figures() const {
  ConeFigures c;
  c.contacts = contacts;
  const double n = static_cast<double>(contacts);
  c.in_controller_cone_percent = contacts > 0 ? 100.0 * static_cast<double>(in_controller) / n : 0.0;
  c.in_true_cone_percent = contacts > 0 ? 100.0 * static_cast<double>(in_true) / n : 0.0;
  c.max_friction_ratio = max_ratio;
  c.max_friction_ratio_foot = foot_name(max_ratio_foot);
  c.max_friction_ratio_at_s = max_ratio_at_s;
  return c;
}

// Called for judged, non-idle (truth, reference) pairs of one tick.
void RunEvaluator::count_actual_cone(const GroundTruth& truth, const PlannerReference& reference) {
  const double t = time_of(truth.tick);
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    if (!truth.foot_contact[i]) continue;
    double f_n = 0.0;
    const double ratio = friction_ratio(truth.f_W[i], truth.n_contact_W[i], f_n);
    if (!(f_n > config_.loaded_force_N)) continue;
    actual_cone_.add(ratio, reference.mu[i], truth.mu_contact[i], i, t);
    mu_controller_min_ = std::min(mu_controller_min_, reference.mu[i]);
    mu_controller_max_ = std::max(mu_controller_max_, reference.mu[i]);
    mu_true_min_ = std::min(mu_true_min_, truth.mu_contact[i]);
    mu_true_max_ = std::max(mu_true_max_, truth.mu_contact[i]);
  }
}

// The desired forces of tick k in the cones around the true normals of tick k: runs once, when the
// last of wbc/grf, sim/ground_truth and planner/reference of the tick arrives.
void RunEvaluator::try_desired_cone(std::uint64_t tick) {
  const GrfReport* grf = grfs_.find(tick, tick_of<GrfReport>);
  const GroundTruth* truth = truths_.find(tick, tick_of<GroundTruth>);
  const PlannerReference* reference = references_.find(tick, tick_of<PlannerReference>);
  if (!grf || !truth || !reference || !judged(tick) || reference->mode == PlannerMode::kIdle ||
      grf->qp_status == QpStatus::kNotSolved) {
    return;
  }
  const double t = time_of(tick);
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    if (!grf->stance[i] || !truth->foot_contact[i]) continue;
    double f_n = 0.0;
    const double ratio = friction_ratio(grf->f_W[i], truth->n_contact_W[i], f_n);
    if (!(f_n > config_.loaded_force_N)) continue;
    desired_cone_.add(ratio, reference->mu[i], truth->mu_contact[i], i, t);
  }
}

// Desired forces of tick k against the true forces of tick k+1 (see the definitions).
void RunEvaluator::try_force_tracking(std::uint64_t grf_tick) {
  const GrfReport* grf = grfs_.find(grf_tick, tick_of<GrfReport>);
  const GroundTruth* next = truths_.find(grf_tick + 1, tick_of<GroundTruth>);
  if (!grf || !next || !judged(grf_tick) || grf->qp_status == QpStatus::kNotSolved) return;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    if (!grf->stance[i]) continue;
    const Eigen::Vector3d f_actual = next->foot_contact[i] ? next->f_W[i] : Eigen::Vector3d::Zero();
    const Eigen::Vector3d error = (f_actual - grf->f_W[i]).cwiseAbs();
    sum_sq_force_error_[i] += error.cwiseProduct(error);
    max_force_error_[i] = max_force_error_[i].cwiseMax(error);
    ++force_tracking_per_foot_[i];
    ++force_tracking_samples_;
  }
}

void RunEvaluator::add_grf(const GrfReport& grf) {
  grfs_.put(grf.tick, grf);
  try_desired_cone(grf.tick);
  try_force_tracking(grf.tick);
  try_feedback(grf.tick);
  if (!judged(grf.tick) || grf.qp_status == QpStatus::kNotSolved) return;
  qp_solve_us_.push_back(grf.qp_solve_time_us);
  if (grf.qp_status != QpStatus::kOptimal) ++qp_failures_;
  bool inside = true;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    if (!grf.stance[i]) continue;
    min_margin_N_ = std::min(min_margin_N_, grf.friction_margin_N[i]);
    inside = inside && grf.friction_margin_N[i] >= -kMarginTolerance_N;
  }
  ++grf_ticks_;
  if (inside) ++grf_inside_;
}

void RunEvaluator::add_estimate(const BaseState& estimate) {
  any_estimate_ = true;
  estimates_.put(estimate.tick, estimate);
  if (const GroundTruth* truth = truths_.find(estimate.tick, tick_of<GroundTruth>)) pair_estimate(estimate, *truth);
}

void RunEvaluator::pair_estimate(const BaseState& estimate, const GroundTruth& truth) {
  if (estimate.status == EstimatorStatus::kNotConverged) return;
  const Eigen::Vector3d position_error = estimate.p_WB - truth.p_WB;
  if (!has_first_estimate_) {
    has_first_estimate_ = true;
    first_position_error_ = position_error;
  }
  last_position_error_ = position_error;
  ++estimator_ticks_;
  sum_sq_velocity_error_ += (estimate.v_WB - truth.v_WB).squaredNorm();
  max_height_error_m_ = std::max(max_height_error_m_, std::abs(position_error.z() - first_position_error_.z()));
  const Eigen::Vector3d g_est_B = estimate.q_WB.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d g_true_B = truth.q_WB.conjugate() * Eigen::Vector3d::UnitZ();
  const double roll_pitch = std::atan2(g_est_B.cross(g_true_B).norm(), g_est_B.dot(g_true_B));
  max_roll_pitch_error_rad_ = std::max(max_roll_pitch_error_rad_, roll_pitch);
}

void RunEvaluator::add_hal(const HalState& hal, std::optional<std::int64_t> time_ns) {
  HalSample sample;
  sample.tick = hal.tick;
  sample.q_rad = hal.q_rad;
  sample.qd_rad_s = hal.qd_rad_s;
  sample.time_ns = time_ns;
  hals_.put(hal.tick, sample);
  try_feedback(hal.tick);
}

void RunEvaluator::add_command(const JointCommand& command, std::optional<std::int64_t> time_ns) {
  commands_.put(command.tick, command);
  const HalSample* hal = hals_.find(command.tick, tick_of<HalSample>);
  if (hal && time_ns && hal->time_ns) latency_us_.push_back(static_cast<double>(*time_ns - *hal->time_ns) * 1e-3);
  try_feedback(command.tick);
}

// Runs once per tick, when the last of wbc/command, hal/state and wbc/grf of the tick arrives.
void RunEvaluator::try_feedback(std::uint64_t tick) {
  const JointCommand* command = commands_.find(tick, tick_of<JointCommand>);
  const HalSample* hal = hals_.find(tick, tick_of<HalSample>);
  const GrfReport* grf = grfs_.find(tick, tick_of<GrfReport>);
  if (!command || !hal || !grf || !judged(tick)) return;
  const JointVector tau_joint = command->kp_Nm_rad.cwiseProduct(command->q_des_rad - hal->q_rad) +
                                command->kd_Nm_s_rad.cwiseProduct(command->qd_des_rad_s - hal->qd_rad_s);
  const JointVector& tau_swing = grf->feedback_torque_Nm;
  const JointVector tau_ff = command->tau_ff_Nm - tau_swing;
  for (std::size_t leg = 0; leg < kNumLegs; ++leg) {
    const auto joints = static_cast<Eigen::Index>(leg) * kJointsPerLeg;
    torque_ff_sum_[leg] += tau_ff.segment<kJointsPerLeg>(joints).cwiseAbs().sum();
    torque_joint_sum_[leg] += tau_joint.segment<kJointsPerLeg>(joints).cwiseAbs().sum();
    torque_swing_sum_[leg] += tau_swing.segment<kJointsPerLeg>(joints).cwiseAbs().sum();
  }
  ++feedback_ticks_;
}

Summary RunEvaluator::summary() const {
  Summary s;
  s.ticks = truth_ticks_;
  s.sim_time_s = sim_time_s_;
  s.crawl_time_s = static_cast<double>(crawl_ticks_) / config_.rate_hz;
  s.distance_m = distance_m();
  s.average_speed_m_s = s.crawl_time_s > 0.0 ? s.distance_m / s.crawl_time_s : 0.0;
  s.steps = steps_;
  s.fell = fell_;
  s.fell_at_s = fell_at_s_;
  s.finite = finite_;
  if (last_mode_) s.final_planner_mode = to_string(*last_mode_);

  // The unfinished phases count as they stand.
  std::uint64_t phases = stance_phases_;
  double max_slip = max_slip_m_, max_path = max_slip_path_m_, max_at = max_slip_at_s_;
  double max_from_touchdown = max_slip_from_touchdown_m_;
  int max_foot = max_slip_foot_;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    const StancePhase& phase = phases_[i];
    if (phase.active) max_from_touchdown = std::max(max_from_touchdown, phase.slip_from_touchdown_W.norm());
    if (!phase.active || !phase.judged) continue;
    ++phases;
    if (phase.slip_W.norm() > max_slip) {
      max_slip = phase.slip_W.norm();
      max_foot = static_cast<int>(i);
      max_at = sim_time_s_;
    }
    max_path = std::max(max_path, phase.path_m);
  }
  s.stance_phases = phases;
  s.max_stance_slip_m = max_slip;
  s.max_stance_slip_path_m = max_path;
  if (max_foot >= 0) s.max_slip_foot = std::string(kLegNames[static_cast<std::size_t>(max_foot)]);
  s.max_slip_at_s = max_at;
  s.max_stance_slip_from_touchdown_m = max_from_touchdown;
  int settle_foot = -1, drift_foot = -1;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    if (!touched_down_[i]) continue;
    const auto foot = static_cast<int>(i);
    if (settle_foot < 0 || settle_slip_W_[i].norm() > s.settle_slip_m) {
      s.settle_slip_m = settle_slip_W_[i].norm();
      settle_foot = foot;
    }
    if (drift_foot < 0 || drift_path_m_[i] > s.max_stance_drift_path_m) {
      s.max_stance_drift_path_m = drift_path_m_[i];
      drift_foot = foot;
    }
  }
  s.settle_slip_foot = foot_name(settle_foot);
  s.max_drift_foot = foot_name(drift_foot);

  s.grf_ticks = grf_ticks_;
  s.grf_inside_percent = grf_ticks_ > 0 ? 100.0 * static_cast<double>(grf_inside_) / static_cast<double>(grf_ticks_) : 0.0;
  s.min_friction_margin_N = grf_ticks_ > 0 ? min_margin_N_ : 0.0;
  s.qp_failures = qp_failures_;
  s.actual_grf = actual_cone_.figures();
  s.desired_grf = desired_cone_.figures();
  if (actual_cone_.contacts > 0) {
    s.mu_controller_min = mu_controller_min_;
    s.mu_controller_max = mu_controller_max_;
    s.mu_true_min = mu_true_min_;
    s.mu_true_max = mu_true_max_;
  }
  s.force_tracking_samples = force_tracking_samples_;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    if (force_tracking_per_foot_[i] == 0) continue;
    s.force_error_rms_N[i] = (sum_sq_force_error_[i] / static_cast<double>(force_tracking_per_foot_[i])).cwiseSqrt();
    s.force_error_max_N[i] = max_force_error_[i];
  }

  s.max_com_error_m = max_com_error_m_;
  s.max_com_error_at_s = max_com_error_at_s_;
  s.rms_com_error_m = tracking_ticks_ > 0 ? std::sqrt(sum_sq_com_error_ / static_cast<double>(tracking_ticks_)) : 0.0;
  s.max_orientation_error_deg = max_orientation_error_rad_ * kRadToDeg;

  s.has_estimator = any_estimate_;
  s.estimator_ticks = estimator_ticks_;
  if (estimator_ticks_ > 0) {
    s.velocity_rmse_m_s = std::sqrt(sum_sq_velocity_error_ / static_cast<double>(estimator_ticks_));
    s.max_height_error_m = max_height_error_m_;
    s.max_roll_pitch_error_deg = max_roll_pitch_error_rad_ * kRadToDeg;
    s.horizontal_drift_m = (last_position_error_ - first_position_error_).head<2>().norm();
    s.horizontal_drift_percent = s.distance_m > 0.0 ? 100.0 * s.horizontal_drift_m / s.distance_m : 0.0;
  }

  const auto ratio = [](double feedback, double total) { return total > 0.0 ? feedback / total : 0.0; };
  double ff = 0.0, joint = 0.0, swing = 0.0;
  for (std::size_t leg = 0; leg < kNumLegs; ++leg) {
    const double leg_feedback = torque_joint_sum_[leg] + torque_swing_sum_[leg];
    s.feedback_ratio_per_leg[leg] = ratio(leg_feedback, leg_feedback + torque_ff_sum_[leg]);
    ff += torque_ff_sum_[leg];
    joint += torque_joint_sum_[leg];
    swing += torque_swing_sum_[leg];
  }
  const double torque_total = ff + joint + swing;
  s.feedback_ratio = ratio(joint + swing, torque_total);
  s.joint_feedback_ratio = ratio(joint, torque_total);
  s.swing_feedback_ratio = ratio(swing, torque_total);
  s.feedback_ticks = feedback_ticks_;
  s.qp_solve_time_us = percentiles(qp_solve_us_);
  s.latency_us = percentiles(latency_us_);
  const double period_us = 1e6 / config_.rate_hz;
  s.deadline_misses = static_cast<std::uint64_t>(
      std::count_if(latency_us_.begin(), latency_us_.end(), [&](double us) { return us > period_us; }));
  return s;
}

namespace {

class JsonObject {
 public:
  JsonObject& number(const char* key, double value, const char* format = "%.6f") {
    char buffer[64];
    if (std::isfinite(value)) {
      std::snprintf(buffer, sizeof buffer, format, value);
    } else {
      std::snprintf(buffer, sizeof buffer, "null");
    }
    return raw(key, buffer);
  }
  JsonObject& integer(const char* key, std::uint64_t value) { return raw(key, std::to_string(value)); }
  JsonObject& boolean(const char* key, bool value) { return raw(key, value ? "true" : "false"); }
  JsonObject& string(const char* key, const std::string& value) { return raw(key, "\"" + value + "\""); }
  JsonObject& object(const char* key, const std::string& json) { return raw(key, json); }
  std::string close(const std::string& indent = "") const { return "{\n" + body_ + "\n" + indent + "}"; }

 private:
  JsonObject& raw(const char* key, const std::string& value) {
    if (!body_.empty()) body_ += ",\n";
    body_ += std::string("  ") + "\"" + key + "\": " + value;
    return *this;
  }
  std::string body_;
};

// The cone figures of one source (actual, desired) under the names run_evaluator.hpp gives them.
void add_cone_figures(JsonObject& json, const std::string& source, const ConeFigures& c) {
  json.integer((source + "_grf_contacts").c_str(), c.contacts)
      .number((source + "_grf_in_controller_cone_percent").c_str(), c.in_controller_cone_percent, "%.4f")
      .number((source + "_grf_in_true_cone_percent").c_str(), c.in_true_cone_percent, "%.4f")
      .number(("max_" + source + "_friction_ratio").c_str(), c.max_friction_ratio, "%.7f")
      .string(("max_" + source + "_friction_ratio_foot").c_str(), c.max_friction_ratio_foot)
      .number(("max_" + source + "_friction_ratio_at_s").c_str(), c.max_friction_ratio_at_s, "%.3f");
}

// {"LF": [x, y, z], ...} of one 3-vector per foot.
std::string per_foot_json(const FootForces& values) {
  std::string json = "{";
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%s\"%s\": [%.4f, %.4f, %.4f]", i ? ", " : "", std::string(kLegNames[i]).c_str(),
                  values[i].x(), values[i].y(), values[i].z());
    json += buffer;
  }
  return json + "}";
}

std::string per_leg_json(const std::array<double, kNumLegs>& values) {
  std::string json = "{";
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%s\"%s\": %.5f", i ? ", " : "", std::string(kLegNames[i]).c_str(), values[i]);
    json += buffer;
  }
  return json + "}";
}

std::string percentiles_json(const Percentiles& p) {
  char buffer[192];
  std::snprintf(buffer, sizeof buffer,
                "{\"samples\": %llu, \"median\": %.3f, \"p99\": %.3f, \"p999\": %.3f, \"max\": %.3f}",
                static_cast<unsigned long long>(p.samples), p.median, p.p99, p.p999, p.max);
  return buffer;
}

}  // namespace

std::string to_json(const Summary& s) {
  JsonObject json;
  json.integer("ticks", s.ticks)
      .number("sim_time_s", s.sim_time_s, "%.3f")
      .number("crawl_time_s", s.crawl_time_s, "%.3f")
      .number("distance_m", s.distance_m)
      .number("average_speed_m_s", s.average_speed_m_s)
      .integer("steps", s.steps)
      .boolean("fell", s.fell)
      .number("fell_at_s", s.fell_at_s, "%.3f")
      .boolean("finite", s.finite)
      .string("final_planner_mode", s.final_planner_mode)
      .integer("stance_phases", s.stance_phases)
      .number("max_stance_slip_m", s.max_stance_slip_m, "%.7f")
      .number("max_stance_slip_path_m", s.max_stance_slip_path_m, "%.7f")
      .string("max_slip_foot", s.max_slip_foot)
      .number("max_slip_at_s", s.max_slip_at_s, "%.3f")
      .number("max_stance_slip_from_touchdown_m", s.max_stance_slip_from_touchdown_m, "%.7f")
      .number("settle_slip_m", s.settle_slip_m, "%.7f")
      .string("settle_slip_foot", s.settle_slip_foot)
      .number("max_stance_drift_path_m", s.max_stance_drift_path_m, "%.7f")
      .string("max_drift_foot", s.max_drift_foot)
      .integer("grf_ticks", s.grf_ticks)
      .number("grf_inside_percent", s.grf_inside_percent, "%.4f")
      .number("min_friction_margin_N", s.min_friction_margin_N, "%.4f")
      .integer("qp_failures", s.qp_failures);
  add_cone_figures(json, "actual", s.actual_grf);
  add_cone_figures(json, "desired", s.desired_grf);
  json.number("mu_controller_min", s.mu_controller_min, "%.4f")
      .number("mu_controller_max", s.mu_controller_max, "%.4f")
      .number("mu_true_min", s.mu_true_min, "%.4f")
      .number("mu_true_max", s.mu_true_max, "%.4f")
      .integer("force_tracking_samples", s.force_tracking_samples)
      .object("force_error_rms_N", per_foot_json(s.force_error_rms_N))
      .object("force_error_max_N", per_foot_json(s.force_error_max_N))
      .number("max_com_error_m", s.max_com_error_m, "%.7f")
      .number("max_com_error_at_s", s.max_com_error_at_s, "%.3f")
      .number("rms_com_error_m", s.rms_com_error_m, "%.7f")
      .number("max_orientation_error_deg", s.max_orientation_error_deg, "%.5f")
      .boolean("has_estimator", s.has_estimator)
      .integer("estimator_ticks", s.estimator_ticks)
      .number("velocity_rmse_m_s", s.velocity_rmse_m_s, "%.6f")
      .number("max_height_error_m", s.max_height_error_m, "%.7f")
      .number("max_roll_pitch_error_deg", s.max_roll_pitch_error_deg, "%.5f")
      .number("horizontal_drift_m", s.horizontal_drift_m, "%.6f")
      .number("horizontal_drift_percent", s.horizontal_drift_percent, "%.4f")
      .number("feedback_ratio", s.feedback_ratio, "%.5f")
      .number("joint_feedback_ratio", s.joint_feedback_ratio, "%.5f")
      .number("swing_feedback_ratio", s.swing_feedback_ratio, "%.5f")
      .object("feedback_ratio_per_leg", per_leg_json(s.feedback_ratio_per_leg))
      .integer("feedback_ticks", s.feedback_ticks)
      .object("qp_solve_time_us", percentiles_json(s.qp_solve_time_us))
      .object("latency_hal_state_to_wbc_command_us", percentiles_json(s.latency_us))
      .integer("deadline_misses", s.deadline_misses);
  return json.close() + "\n";
}

}  // namespace groove::evaluation
