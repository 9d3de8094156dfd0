#include "groove/control/whole_body_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "groove/model/centroidal.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/rnea.hpp"

namespace groove::control {
namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("WbcConfig: " + message);
}

bool non_negative(const Eigen::Vector3d& v) { return v.allFinite() && (v.array() >= 0.0).all(); }

QpStatus to_report_status(qp::QpStatus status) {
  switch (status) {
    case qp::QpStatus::kOptimal: return QpStatus::kOptimal;
    case qp::QpStatus::kInfeasible: return QpStatus::kInfeasible;
    case qp::QpStatus::kIterationLimit: return QpStatus::kIterationLimit;
    case qp::QpStatus::kIllPosed: return QpStatus::kIllPosed;
  }
  return QpStatus::kIllPosed;
}

}  // namespace

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd angle_axis(Eigen::Quaterniond(R).normalized());
  double angle = angle_axis.angle();
  Eigen::Vector3d axis = angle_axis.axis();
  if (angle > M_PI) {  // the quaternion's sign picked the long way round
    angle = 2.0 * M_PI - angle;
    axis = -axis;
  }
  return angle * axis;
}

WholeBodyController::WholeBodyController(const model::Model& model, const model::JointMapSpec& joint_map,
                                         const WbcConfig& config)
    : model_(model),
      data_(model),
      map_(model, joint_map),
      config_(config),
      leg_ik_(model, map_),
      q_(model.nq()),
      v_(model.nv()),
      gravity_(model.nv()) {
  require(model.floating_base(), "the controller needs a floating-base model");
  require(config.rate_hz > 0.0 && std::isfinite(config.rate_hz), "rate_hz must be positive");
  require(non_negative(config.kp_com) && non_negative(config.kd_com), "CoM gains must be >= 0");
  require(non_negative(config.kp_base) && non_negative(config.kd_base), "base gains must be >= 0");
  require(non_negative(config.kp_swing) && non_negative(config.kd_swing), "swing gains must be >= 0");
  require(config.s_diag.allFinite() && (config.s_diag.array() >= 0.0).all(), "S must be >= 0");
  require(config.alpha > 0.0 && std::isfinite(config.alpha), "alpha must be > 0");
  require(config.w_diag.allFinite() && (config.w_diag.array() > 0.0).all(), "W must be > 0");
  require(config.f_min_N >= 0.0 && config.f_min_N <= config.f_max_N && std::isfinite(config.f_max_N),
          "need 0 <= f_min_N <= f_max_N");
  require(config.torque_limit_margin > 0.0 && config.torque_limit_margin <= 1.0, "torque_limit_margin in (0, 1]");
  require(config.fallback_blend_s >= 0.0 && std::isfinite(config.fallback_blend_s), "fallback_blend_s >= 0");
  require(non_negative(config.joint_kp_Nm_rad) && non_negative(config.joint_kd_Nm_s_rad), "joint gains must be >= 0");
  mass_ = model.total_mass();
  base_body_ = model.base_body();
  for (int i = 0; i < kNumJoints; ++i) {
    const double effort = model.joints()[static_cast<std::size_t>(map_.model_joint(i))].effort;
    if (!(effort > 0.0)) {
      throw std::invalid_argument("joint '" + model.joints()[static_cast<std::size_t>(map_.model_joint(i))].name +
                                  "' has no effort limit: the controller needs one");
    }
    effort_limit_Nm_[i] = config.torque_limit_margin * effort;
  }
  for (auto& J : J_foot_) J = model::Matrix3Xd::Zero(3, model.nv());
  const std::string& foot_link = model.frames()[static_cast<std::size_t>(map_.foot_frame(Leg::LF))].name;
  for (const auto& sphere : model.collision_spheres()) {
    if (sphere.link == foot_link) foot_radius_m_ = sphere.radius;
  }
  reset();
}

void WholeBodyController::reset() {
  warm_ = false;
  have_feasible_ = false;
  fallback_ticks_ = 0;
}

void WholeBodyController::set_configuration(const HalState& hal, const BaseState& base) {
  q_.head<3>() = base.p_WB;
  q_[3] = base.q_WB.w();
  q_[4] = base.q_WB.x();
  q_[5] = base.q_WB.y();
  q_[6] = base.q_WB.z();
  map_.set_positions(hal.q_rad, q_);
  const Eigen::Matrix3d R_WB = base.q_WB.toRotationMatrix();
  v_.head<3>() = R_WB.transpose() * base.v_WB;
  v_.segment<3>(3) = base.w_WB_B;
  map_.set_velocities(hal.qd_rad_s, v_);
}

void WholeBodyController::compute_com() {
  const model::CompositeInertia composite = model::composite_inertia(model_, data_, q_);
  I_G_W_ = composite.I_Com_W;
  if (config_.base_com_approximation) {
    // The paper's simplification: the CoM and its velocity are those of the base body alone.
    const auto& X_WB = data_.X_WB[static_cast<std::size_t>(base_body_)];
    const Eigen::Vector3d c_B = model_.bodies()[static_cast<std::size_t>(base_body_)].inertia.com();
    p_WC_ = X_WB.transform_point(c_B);
    v_WC_ = X_WB.R * (v_.head<3>() + v_.segment<3>(3).cross(c_B));
  } else {
    const model::Matrix3Xd& J_com = model::com_jacobian(model_, data_, q_);
    p_WC_ = data_.p_WCom;
    v_WC_ = J_com * v_;
  }
}

void WholeBodyController::add_torque_rows(Leg leg, qp::FootContact& contact) const {
  // τ_j = g_j − (J_legᵀ f)_j = g_j − J_leg.col(j) · f must stay within ±τ_max,j.
  const int leg_index = index(leg);
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const int slot = leg_index * kJointsPerLeg + j;
    qp::FootRow& row = contact.extra_rows[static_cast<std::size_t>(j)];
    row.c = -J_leg_[static_cast<std::size_t>(leg_index)].col(j);
    row.lo = -effort_limit_Nm_[slot] - g_leg_[static_cast<std::size_t>(leg_index)][j];
    row.hi = effort_limit_Nm_[slot] - g_leg_[static_cast<std::size_t>(leg_index)][j];
  }
  contact.num_extra_rows = kJointsPerLeg;
}

bool WholeBodyController::build_task(const PlannerReference& reference, const Eigen::Matrix<double, 6, 1>& wrench,
                                     const FootPositions& p_WF) {
  task_.stance = reference.stance;
  task_.wrench_des = wrench;
  task_.s_diag = config_.s_diag;
  task_.alpha = config_.alpha;
  for (const Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    qp::FootContact& contact = task_.feet[i];
    contact.num_extra_rows = 0;
    if (!reference.stance[i]) continue;
    contact.p_CF_W = p_WF[i] - p_WC_;
    contact.n_W = reference.n_W[i];
    contact.t1_W = qp::tangent_about_normal(reference.n_W[i], 0.0);
    contact.mu = reference.mu[i];
    // Handover: the regulariser of a foot with load fraction λ is W / λ², so the QP moves its share
    // of the wrench onto the other feet (about ∝ λ²) as λ → 0, continuously and in the same way
    // when it rises again; the lower force bound follows λ so that it never forces a load onto it.
    const double lambda = reference.load_fraction[i];
    contact.f_min_N = lambda * config_.f_min_N;
    contact.f_max_N = config_.f_max_N;
    contact.w_diag = config_.w_diag / (lambda * lambda);
    if (config_.torque_limits_in_qp) add_torque_rows(leg, contact);
  }
  return qp::build_grf_problem(task_, problem_) == qp::GrfBuildStatus::kOk;
}

WbcStatus WholeBodyController::step(const HalState& hal, const BaseState& base, const PlannerReference& reference,
                                    JointCommand& command, GrfReport& report) {
  set_configuration(hal, base);
  model::compute_joint_jacobians(model_, data_, q_);
  compute_com();
  gravity_ = model::generalized_gravity(model_, data_, q_);
  const JointVector g_joints = map_.velocities(gravity_);

  FootPositions p_WF{};  // foot sphere centres
  FootPositions p_WP{};  // where each foot's force acts: stance, the contact point; swing, the centre
  FootPositions v_WF{};
  for (const Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    const int frame = map_.foot_frame(leg);
    p_WF[i] = model::frame_pose(model_, data_, frame).p;
    const int body = model_.frames()[static_cast<std::size_t>(frame)].body;
    model::point_jacobian(model_, data_, body, p_WF[i], J_foot_[i]);
    v_WF[i] = J_foot_[i] * v_;
    if (reference.stance[i] && foot_radius_m_ > 0.0) {
      p_WP[i] = p_WF[i] - foot_radius_m_ * reference.n_W[i];
      model::point_jacobian(model_, data_, body, p_WP[i], J_foot_[i]);
    } else {
      p_WP[i] = p_WF[i];
    }
    for (int j = 0; j < kJointsPerLeg; ++j) {
      J_leg_[i].col(j) = J_foot_[i].col(map_.idx_v(index(leg) * kJointsPerLeg + j));
      g_leg_[i][j] = g_joints[index(leg) * kJointsPerLeg + j];
    }
  }

  // Eq. (5) and (6).
  const Eigen::Vector3d a_com_des = reference.a_WC + config_.kp_com.cwiseProduct(reference.p_WC - p_WC_) +
                                    config_.kd_com.cwiseProduct(reference.v_WC - v_WC_);
  const Eigen::Matrix3d R_WB = base.q_WB.toRotationMatrix();
  orientation_error_ = rotation_vector(reference.q_WB.toRotationMatrix() * R_WB.transpose());
  const Eigen::Vector3d w_WB = R_WB * base.w_WB_B;
  const Eigen::Vector3d wd_base_des = reference.wd_WB + config_.kp_base.cwiseProduct(orientation_error_) +
                                      config_.kd_base.cwiseProduct(reference.w_WB - w_WB);
  Eigen::Matrix<double, 6, 1> wrench;
  wrench.head<3>() = mass_ * (a_com_des - model_.gravity());
  wrench.tail<3>() = I_G_W_ * wd_base_des;

  WbcStatus status = WbcStatus::kOk;
  FootForces f_W{};
  for (auto& f : f_W) f.setZero();
  report.qp_status = QpStatus::kNotSolved;
  report.qp_iterations = 0;
  report.qp_solve_time_us = 0.0;
  report.holding_last_forces = false;
  const int stance_count = qp::num_stance_feet(reference.stance);
  if (stance_count == 0) {
    status = WbcStatus::kNoStance;
    reset();
  } else if (!build_task(reference, wrench, p_WP)) {
    status = WbcStatus::kBadInput;
    warm_ = false;
  } else {
    const auto start = std::chrono::steady_clock::now();
    const qp::QpStatus qp_status =
        warm_ ? solver_.solve(problem_, solution_.active, solution_) : solver_.solve(problem_, solution_);
    report.qp_solve_time_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    report.qp_status = to_report_status(qp_status);
    report.qp_iterations = static_cast<std::uint32_t>(solution_.iterations);
    if (qp_status == qp::QpStatus::kOptimal) {
      f_W = solution_.f_W;
      last_feasible_f_W_ = f_W;
      last_feasible_stance_ = reference.stance;
      have_feasible_ = true;
      fallback_ticks_ = 0;
      warm_ = true;
    } else {
      status = WbcStatus::kQpFallback;
      warm_ = false;
    }
  }
  if (status == WbcStatus::kQpFallback || status == WbcStatus::kBadInput) {
    // Keep the last feasible forces on the feet still in stance, fading them out.
    const double blend_ticks = config_.fallback_blend_s * config_.rate_hz;
    const double scale = have_feasible_ && blend_ticks > 0.0
                             ? std::max(0.0, 1.0 - static_cast<double>(fallback_ticks_) / blend_ticks)
                             : 0.0;
    ++fallback_ticks_;
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      f_W[i] = reference.stance[i] && last_feasible_stance_[i] ? Eigen::Vector3d(scale * last_feasible_f_W_[i])
                                                               : Eigen::Vector3d::Zero();
    }
    report.holding_last_forces = have_feasible_;
  }

  // Torque map.
  command.tick = hal.tick;
  joint_targets(reference, base, p_WF, command);
  for (const Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    Eigen::Vector3d tau_leg;
    if (reference.stance[i]) {
      tau_leg = g_leg_[i] - J_leg_[i].transpose() * f_W[i];
      report.feedback_torque_Nm.segment<kJointsPerLeg>(index(leg) * kJointsPerLeg).setZero();
      report.friction_margin_N[i] =
          qp::friction_margin_N(task_.feet[i], f_W[i]);
    } else {
      const Eigen::Vector3d f_swing = config_.kp_swing.cwiseProduct(reference.p_WF[i] - p_WF[i]) +
                                      config_.kd_swing.cwiseProduct(reference.v_WF[i] - v_WF[i]);
      const Eigen::Vector3d tau_impedance = J_leg_[i].transpose() * f_swing;
      tau_leg = g_leg_[i] + tau_impedance;
      report.friction_margin_N[i] = 0.0;
      report.feedback_torque_Nm.segment<kJointsPerLeg>(index(leg) * kJointsPerLeg) = tau_impedance;
    }
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const int slot = index(leg) * kJointsPerLeg + j;
      const double limit = effort_limit_Nm_[slot];
      report.joint_saturated[static_cast<std::size_t>(slot)] = std::abs(tau_leg[j]) > limit;
      command.tau_ff_Nm[slot] = std::clamp(tau_leg[j], -limit, limit);
    }
  }

  report.tick = hal.tick;
  report.stance = reference.stance;
  report.f_W = f_W;
  report.desired_wrench = wrench;
  report.achieved_wrench = stance_count > 0 ? qp::achieved_wrench(problem_, f_W) : qp::Vector6d::Zero();
  return status;
}

void WholeBodyController::joint_targets(const PlannerReference& reference, const BaseState& base,
                                        const FootPositions& p_WF, JointCommand& command) const {
  command.q_des_rad.setZero();
  command.qd_des_rad_s.setZero();
  command.kp_Nm_rad.setZero();
  command.kd_Nm_s_rad.setZero();
  if ((config_.joint_kp_Nm_rad.array() == 0.0).all() && (config_.joint_kd_Nm_s_rad.array() == 0.0).all()) return;
  const Eigen::Matrix3d R_d = reference.q_WB.toRotationMatrix();
  const Eigen::Matrix3d R_WB = base.q_WB.toRotationMatrix();
  const Eigen::Vector3d p_WB_des = base.p_WB + (reference.p_WC - p_WC_);
  for (const Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    if (!reference.stance[i] && !config_.joint_impedance_in_swing) continue;
    const Eigen::Vector3d p_WF_des = reference.stance[i] ? p_WF[i] : reference.p_WF[i];
    const Eigen::Vector3d v_WF_des = reference.stance[i] ? Eigen::Vector3d::Zero() : reference.v_WF[i];
    const model::LegIkResult ik = leg_ik_.solve(leg, R_d.transpose() * (p_WF_des - p_WB_des), model::kInwardKnees[i]);
    if (ik.status != model::IkStatus::kOk) continue;
    // Leg-joint Jacobian in base axes (of the point the foot's force acts at: for a velocity
    // target the few millimetres to the centre do not matter): ṗ_BF = J_B q̇_leg.
    const Eigen::Matrix3d J_B = R_WB.transpose() * J_leg_[i];
    const Eigen::Vector3d qd_leg = J_B.partialPivLu().solve(R_d.transpose() * (v_WF_des - reference.v_WC));
    if (!qd_leg.allFinite()) continue;
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const int slot = index(leg) * kJointsPerLeg + j;
      command.q_des_rad[slot] = ik.q[j];
      command.qd_des_rad_s[slot] = qd_leg[j];
      command.kp_Nm_rad[slot] = config_.joint_kp_Nm_rad[j];
      command.kd_Nm_s_rad[slot] = config_.joint_kd_Nm_s_rad[j];
    }
  }
}

}  // namespace groove::control
