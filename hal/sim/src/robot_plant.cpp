#include "groove/sim/robot_plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "groove/model/aba.hpp"
#include "groove/model/configuration.hpp"
#include "groove/model/kinematics.hpp"

namespace groove::sim {

namespace {

std::vector<double> sphere_radii(const model::Model& model) {
  std::vector<double> radii;
  for (const model::CollisionSphere& s : model.collision_spheres()) radii.push_back(s.radius);
  return radii;
}

// Index of the quaternion's w in q (floating base only).
constexpr int kQuaternionOffset = 3;

}  // namespace

void PlantConfig::validate() const {
  contact.validate();
  actuators.validate();
  if (!(quaternion_stabilization_per_s >= 0.0) || !std::isfinite(quaternion_stabilization_per_s)) {
    std::ostringstream msg;
    msg << "PlantConfig.quaternion_stabilization_per_s = " << quaternion_stabilization_per_s
        << ": must be finite and >= 0";
    throw std::invalid_argument(msg.str());
  }
}

ActuatorConfig actuators_from_urdf(const model::Model& model, const model::JointMap& joint_map) {
  ActuatorConfig config;
  for (int i = 0; i < kNumJoints; ++i) {
    const model::Joint& joint = model.joints()[static_cast<std::size_t>(joint_map.model_joint(i))];
    config.tau_max_Nm[i] = joint.effort;
    config.q_min_rad[i] = joint.lower;
    config.q_max_rad[i] = joint.upper;
    config.viscous_friction_Nm_s_rad[i] = joint.damping;
  }
  return config;
}

RobotPlant::RobotPlant(model::Model model, const model::JointMapSpec& joint_map, terrain::Terrain terrain,
                       const PlantConfig& config)
    : model_(std::move(model)),
      joint_map_(model_, joint_map),
      config_(config),
      contact_(std::move(terrain), config.contact, sphere_radii(model_)),
      actuators_(config.actuators),
      data_(model_),
      nq_(model_.nq()),
      nv_(model_.nv()) {
  config_.validate();
  const auto& spheres = model_.collision_spheres();
  for (Leg leg : kLegs) {
    const model::Frame& foot = model_.frames()[static_cast<std::size_t>(joint_map_.foot_frame(leg))];
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      if (spheres[i].body != foot.body) continue;
      const double distance = (spheres[i].p_BS - foot.X_BF.p).norm();
      if (distance < best_distance) {
        best_distance = distance;
        best = static_cast<int>(i);
      }
    }
    if (best < 0) {
      throw std::invalid_argument("RobotPlant: foot frame '" + foot.name + "' of model '" + model_.name() +
                                  "' has no collision sphere on its body");
    }
    foot_sphere_[static_cast<std::size_t>(index(leg))] = best;
  }
  motions_.resize(spheres.size());
  f_ext_B_.assign(static_cast<std::size_t>(model_.num_bodies()), model::Force::Zero());
  contact_results_ = contact_.make_results();
  tau_v_ = Eigen::VectorXd::Zero(nv_);
  xdot_scratch_ = Eigen::VectorXd::Zero(state_size());
}

void RobotPlant::set_joint_command(double t_k, const JointVector& tau_cmd_Nm, std::span<double> u) {
  actuators_.set_command(t_k, tau_cmd_Nm);
  std::copy(tau_cmd_Nm.data(), tau_cmd_Nm.data() + kNumJoints, u.begin() + kTorqueOffset);
}

std::vector<double> RobotPlant::make_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  if (q.size() != nq_ || v.size() != nv_) {
    throw std::invalid_argument("RobotPlant::make_state: q has " + std::to_string(q.size()) + " values and v " +
                                std::to_string(v.size()) + ", the model needs " + std::to_string(nq_) +
                                " and " + std::to_string(nv_));
  }
  std::vector<double> x(static_cast<std::size_t>(state_size()), 0.0);
  std::copy(q.data(), q.data() + nq_, x.begin());
  std::copy(v.data(), v.data() + nv_, x.begin() + nq_);
  return x;
}

double RobotPlant::touchdown_shift_m(const Eigen::VectorXd& q) {
  model::forward_kinematics(model_, data_, q);
  double shift = -std::numeric_limits<double>::infinity();
  for (const model::CollisionSphere& sphere : model_.collision_spheres()) {
    const Eigen::Vector3d c_W = data_.X_WB[static_cast<std::size_t>(sphere.body)].transform_point(sphere.p_BS);
    shift = std::max(shift, contact_.terrain().touchdown_lift_m(c_W, sphere.radius));
  }
  return std::isfinite(shift) ? shift : 0.0;
}

bool RobotPlant::derivatives(double t, std::span<const double> x, std::span<const double> u,
                             std::span<double> xdot) {
  const Eigen::Map<const Eigen::VectorXd> q(x.data(), nq_);
  const Eigen::Map<const Eigen::VectorXd> v(x.data() + nq_, nv_);
  if (!q.allFinite() || !v.allFinite()) return false;

  model::forward_kinematics(model_, data_, q, v);
  const auto& spheres = model_.collision_spheres();
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const model::CollisionSphere& sphere = spheres[i];
    const model::Transform& X_WB = data_.X_WB[static_cast<std::size_t>(sphere.body)];
    const model::Motion& v_B = data_.v_B[static_cast<std::size_t>(sphere.body)];
    SphereMotion& motion = motions_[i];
    motion.p_WC = X_WB.transform_point(sphere.p_BS);
    motion.v_WC = X_WB.R * (v_B.linear + v_B.angular.cross(sphere.p_BS));
    motion.w_W = X_WB.R * v_B.angular;
  }
  const auto anchors = static_cast<std::size_t>(anchor_offset());
  contact_.evaluate(motions_, x.subspan(anchors), xdot.subspan(anchors), contact_results_);

  for (model::Force& f : f_ext_B_) f = model::Force::Zero();
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const SphereResult& result = contact_results_.spheres[i];
    if (!result.in_contact) continue;
    const auto body = static_cast<std::size_t>(spheres[i].body);
    const model::Transform& X_WB = data_.X_WB[body];
    // Moment about the body origin: the contact moment about the centre plus the lever arm of
    // the centre.
    const Eigen::Vector3d n_W = result.m_W + (motions_[i].p_WC - X_WB.p).cross(result.f_W);
    f_ext_B_[body] += model::Force{X_WB.R.transpose() * result.f_W, X_WB.R.transpose() * n_W};
  }
  for (int b = 1; b < model_.num_bodies(); ++b) {
    const Eigen::Map<const Eigen::Matrix<double, 6, 1>> w(u.data() + wrench_offset(b));
    if ((w.array() == 0.0).all()) continue;
    const model::Transform& X_WB = data_.X_WB[static_cast<std::size_t>(b)];
    f_ext_B_[static_cast<std::size_t>(b)] +=
        model::Force{X_WB.R.transpose() * w.head<3>(), X_WB.R.transpose() * w.tail<3>()};
  }

  actuators_.joint_torque(t, joint_map_.positions(q), joint_map_.velocities(v), tau_joint_);
  tau_v_.setZero();
  for (int i = 0; i < kNumJoints; ++i) tau_v_[joint_map_.idx_v(i)] = tau_joint_[i];
  const Eigen::VectorXd& a = model::aba(model_, data_, q, v, tau_v_, f_ext_B_);

  Eigen::Map<Eigen::VectorXd> q_dot(xdot.data(), nq_);
  model::configuration_rate(model_, q, v, q_dot);
  if (model_.floating_base()) {
    const auto quat = q.segment<4>(kQuaternionOffset);
    q_dot.segment<4>(kQuaternionOffset) +=
        (config_.quaternion_stabilization_per_s * (1.0 - quat.squaredNorm())) * quat;
  }
  Eigen::Map<Eigen::VectorXd>(xdot.data() + nq_, nv_) = a;
  return a.allFinite();
}

bool RobotPlant::evaluate(double t, std::span<const double> x, std::span<const double> u) {
  const bool ok = derivatives(t, x, u, {xdot_scratch_.data(), static_cast<std::size_t>(xdot_scratch_.size())});
  actuators_.actuator_torque(t, tau_actuator_);
  return ok;
}

}  // namespace groove::sim
