#include "groove/model/configuration.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "groove/model/spatial.hpp"

namespace groove::model {
namespace {

// Below this rotation angle [rad] the series of V's coefficients are used.
constexpr double kSmallAngle = 1e-4;

Eigen::Quaterniond read_quaternion(const Eigen::Ref<const Eigen::VectorXd>& q) {
  return Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized();
}

void write_quaternion(const Eigen::Quaterniond& quat, Eigen::Ref<Eigen::VectorXd> q) {
  q[3] = quat.w();
  q[4] = quat.x();
  q[5] = quat.y();
  q[6] = quat.z();
}

// V(φ), the left Jacobian of SO(3), which maps a constant body twist's linear part to the
// displacement it produces.
Eigen::Matrix3d left_jacobian(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  double a;
  double b;
  if (theta < kSmallAngle) {
    a = 0.5 - theta * theta / 24.0;
    b = 1.0 / 6.0 - theta * theta / 120.0;
  } else {
    a = (1.0 - std::cos(theta)) / (theta * theta);
    b = (theta - std::sin(theta)) / (theta * theta * theta);
  }
  const Eigen::Matrix3d phi_x = skew(phi);
  return Eigen::Matrix3d::Identity() + a * phi_x + b * phi_x * phi_x;
}

Eigen::Matrix3d left_jacobian_inverse(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  double c;
  if (theta < kSmallAngle) {
    c = 1.0 / 12.0 + theta * theta / 720.0;
  } else {
    c = (1.0 - theta * std::sin(theta) / (2.0 * (1.0 - std::cos(theta)))) / (theta * theta);
  }
  const Eigen::Matrix3d phi_x = skew(phi);
  return Eigen::Matrix3d::Identity() - 0.5 * phi_x + c * phi_x * phi_x;
}

Eigen::Quaterniond rotation_exp(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  if (theta < kSmallAngle) {
    // Series of (cos θ/2, sin(θ/2)/θ φ).
    const double s = 0.5 - theta * theta / 48.0;
    return Eigen::Quaterniond(1.0 - theta * theta / 8.0, s * phi.x(), s * phi.y(), s * phi.z()).normalized();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(theta, phi / theta));
}

Eigen::Vector3d rotation_log(Eigen::Quaterniond quat) {
  if (quat.w() < 0.0) quat.coeffs() = -quat.coeffs();  // the shortest of the two rotations
  const Eigen::Vector3d vec = quat.vec();
  const double s = vec.norm();
  if (s < 1e-12) return 2.0 * vec / quat.w();
  return (2.0 * std::atan2(s, quat.w()) / s) * vec;
}

}  // namespace

Eigen::VectorXd neutral(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  if (model.floating_base()) q[3] = 1.0;
  return q;
}

void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt, Eigen::Ref<Eigen::VectorXd> q_out) {
  if (model.floating_base()) {
    const Eigen::Quaterniond quat = read_quaternion(q);
    const Eigen::Vector3d phi = dt * v.segment<3>(3);
    const Eigen::Vector3d p = q.head<3>() + quat.toRotationMatrix() * (left_jacobian(phi) * (dt * v.head<3>()));
    const Eigen::Quaterniond quat_next = (quat * rotation_exp(phi)).normalized();
    q_out.head<3>() = p;
    write_quaternion(quat_next, q_out);
  }
  const int n = model.num_joints();
  q_out.tail(n) = q.tail(n) + dt * v.tail(n);
}

void difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out) {
  const int n = model.num_joints();
  if (model.floating_base()) {
    const Eigen::Quaterniond quat0 = read_quaternion(q0);
    const Eigen::Quaterniond quat1 = read_quaternion(q1);
    const Eigen::Vector3d phi = rotation_log(quat0.conjugate() * quat1);
    const Eigen::Vector3d p_rel = quat0.toRotationMatrix().transpose() * (q1.head<3>() - q0.head<3>());
    const Eigen::Vector3d linear = left_jacobian_inverse(phi) * p_rel;
    v_out.tail(n) = q1.tail(n) - q0.tail(n);
    v_out.head<3>() = linear;
    v_out.segment<3>(3) = phi;
    return;
  }
  v_out = q1 - q0;
}

void configuration_rate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> q_dot) {
  const int n = model.num_joints();
  if (model.floating_base()) {
    const Eigen::Quaterniond quat(q[3], q[4], q[5], q[6]);
    const Eigen::Vector3d omega = v.segment<3>(3);
    const Eigen::Vector3d p_dot = quat.normalized().toRotationMatrix() * v.head<3>();
    const Eigen::Quaterniond quat_dot = quat * Eigen::Quaterniond(0.0, 0.5 * omega.x(), 0.5 * omega.y(), 0.5 * omega.z());
    q_dot.tail(n) = v.tail(n);
    q_dot.head<3>() = p_dot;
    write_quaternion(quat_dot, q_dot);
    return;
  }
  q_dot = v;
}

}  // namespace groove::model
