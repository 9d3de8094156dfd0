#pragma once
// Featherstone spatial algebra on fixed-size Eigen types.
//
// Conventions (the same as Pinocchio's):
// - A spatial motion (twist) is [linear; angular] = [v_O; ω]: v_O is the velocity of the body point
//   that coincides with the frame origin O, ω the angular velocity, both in the frame's axes.
// - A spatial force (wrench) is [linear; angular] = [f; n_O]: n_O is the moment about O.
// - Transform X_AB is the pose of frame B in frame A: p_A = R_AB p_B + p_AB. act() re-expresses a
//   quantity given in B in frame A; act_inv() goes the other way.
// - SpatialInertia is stored about the frame origin as (m, h = m c, I_O): sums of inertias are then
//   plain sums, which the composite-body algorithms rely on.
// Units are SI (m, rad, kg, N, N·m, kg·m²).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace groove::model {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix3Xd = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// [x]× such that skew(x) * y == x.cross(y).
inline Eigen::Matrix3d skew(const Eigen::Vector3d& x) {
  Eigen::Matrix3d s;
  s << 0.0, -x.z(), x.y(), x.z(), 0.0, -x.x(), -x.y(), x.x(), 0.0;
  return s;
}

struct Force;

// Spatial motion vector [v_O; ω].
struct Motion {
  Eigen::Vector3d linear;
  Eigen::Vector3d angular;

  static Motion Zero() { return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}; }
  static Motion FromVector(const Vector6d& x) { return {x.head<3>(), x.tail<3>()}; }
  Vector6d vector() const {
    Vector6d x;
    x << linear, angular;
    return x;
  }

  Motion operator+(const Motion& m) const { return {linear + m.linear, angular + m.angular}; }
  Motion operator-(const Motion& m) const { return {linear - m.linear, angular - m.angular}; }
  Motion operator*(double s) const { return {linear * s, angular * s}; }
  Motion& operator+=(const Motion& m) {
    linear += m.linear;
    angular += m.angular;
    return *this;
  }

  // this × m (motion cross product, the derivative of m moving with this twist).
  Motion cross(const Motion& m) const {
    return {angular.cross(m.linear) + linear.cross(m.angular), angular.cross(m.angular)};
  }
  // this ×* f (force cross product, the dual of cross()).
  inline Force cross(const Force& f) const;
};

// Spatial force vector [f; n_O].
struct Force {
  Eigen::Vector3d linear;
  Eigen::Vector3d angular;

  static Force Zero() { return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}; }
  static Force FromVector(const Vector6d& x) { return {x.head<3>(), x.tail<3>()}; }
  Vector6d vector() const {
    Vector6d x;
    x << linear, angular;
    return x;
  }

  Force& operator+=(const Force& f) {
    linear += f.linear;
    angular += f.angular;
    return *this;
  }
  Force& operator-=(const Force& f) {
    linear -= f.linear;
    angular -= f.angular;
    return *this;
  }
};

inline Force Motion::cross(const Force& f) const {
  return {angular.cross(f.linear), angular.cross(f.angular) + linear.cross(f.linear)};
}

// Power of a force on a motion (both in the same frame) [W].
inline double dot(const Motion& m, const Force& f) {
  return m.linear.dot(f.linear) + m.angular.dot(f.angular);
}

// Rigid transform X_AB = (R_AB, p_AB).
struct Transform {
  Eigen::Matrix3d R;
  Eigen::Vector3d p;

  static Transform Identity() { return {Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()}; }

  // X_AC = X_AB * X_BC.
  Transform operator*(const Transform& X_BC) const { return {R * X_BC.R, R * X_BC.p + p}; }

  Eigen::Vector3d transform_point(const Eigen::Vector3d& p_B) const { return R * p_B + p; }

  Motion act(const Motion& m_B) const {
    const Eigen::Vector3d w = R * m_B.angular;
    return {R * m_B.linear + p.cross(w), w};
  }
  Motion act_inv(const Motion& m_A) const {
    return {R.transpose() * (m_A.linear - p.cross(m_A.angular)), R.transpose() * m_A.angular};
  }
  Force act(const Force& f_B) const {
    const Eigen::Vector3d f = R * f_B.linear;
    return {f, R * f_B.angular + p.cross(f)};
  }
  Force act_inv(const Force& f_A) const {
    return {R.transpose() * f_A.linear, R.transpose() * (f_A.angular - p.cross(f_A.linear))};
  }

  // The 6×6 matrix of act() on motions: [R, [p]×R; 0, R].
  Matrix6d motion_matrix() const {
    Matrix6d X;
    X.topLeftCorner<3, 3>() = R;
    X.topRightCorner<3, 3>() = skew(p) * R;
    X.bottomLeftCorner<3, 3>().setZero();
    X.bottomRightCorner<3, 3>() = R;
    return X;
  }
};

// Spatial inertia of a rigid body about the origin O of the frame it is expressed in.
class SpatialInertia {
 public:
  SpatialInertia() : mass_(0.0), h_(Eigen::Vector3d::Zero()), I_O_(Eigen::Matrix3d::Zero()) {}

  static SpatialInertia Zero() { return {}; }
  // From mass [kg], centre of mass c [m] and rotational inertia about the centre of mass I_C
  // [kg m²], all in this frame.
  static SpatialInertia FromCom(double mass, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_C) {
    SpatialInertia I;
    I.mass_ = mass;
    I.h_ = mass * c;
    const Eigen::Matrix3d c_x = skew(c);
    I.I_O_ = I_C - mass * c_x * c_x;
    return I;
  }

  double mass() const { return mass_; }
  // First moment of mass m c [kg m].
  const Eigen::Vector3d& first_moment() const { return h_; }
  // Rotational inertia about the frame origin [kg m²].
  const Eigen::Matrix3d& inertia_about_origin() const { return I_O_; }
  // Centre of mass [m]; the origin for a massless body.
  Eigen::Vector3d com() const {
    return mass_ > 0.0 ? Eigen::Vector3d(h_ / mass_) : Eigen::Vector3d::Zero();
  }
  // Rotational inertia about the centre of mass, in this frame's axes [kg m²].
  Eigen::Matrix3d inertia_about_com() const {
    if (mass_ <= 0.0) return I_O_;
    const Eigen::Matrix3d c_x = skew(h_ / mass_);
    return I_O_ + mass_ * c_x * c_x;
  }

  // Momentum of the body moving with twist m: [m v_O - h × ω; I_O ω + h × v_O].
  Force operator*(const Motion& m) const {
    return {mass_ * m.linear - h_.cross(m.angular), I_O_ * m.angular + h_.cross(m.linear)};
  }

  SpatialInertia& operator+=(const SpatialInertia& other) {
    mass_ += other.mass_;
    h_ += other.h_;
    I_O_ += other.I_O_;
    return *this;
  }
  SpatialInertia operator+(const SpatialInertia& other) const {
    SpatialInertia sum = *this;
    sum += other;
    return sum;
  }

  // This inertia, given in frame B, expressed in frame A. With h_r = R h and p = p_AB:
  //   I_O' = R I_O Rᵀ + (2 p·h_r + m |p|²) 1 - (h_r pᵀ + p h_rᵀ + m p pᵀ),
  // the parallel-axis shift written so that only the six distinct entries are computed.
  SpatialInertia transformed(const Transform& X_AB) const {
    SpatialInertia I;
    I.mass_ = mass_;
    const Eigen::Matrix3d& R = X_AB.R;
    const Eigen::Vector3d& p = X_AB.p;
    const Eigen::Vector3d h_rot = R * h_;
    I.h_ = h_rot + mass_ * p;
    const Eigen::Matrix3d RI = R * I_O_;
    const Eigen::Vector3d w = h_rot + 0.5 * mass_ * p;  // h_r pᵀ + p h_rᵀ + m p pᵀ = w pᵀ + p wᵀ
    const double diagonal = 2.0 * p.dot(w);
    for (int r = 0; r < 3; ++r) {
      for (int c = r; c < 3; ++c) {
        const double value = RI.row(r).dot(R.row(c)) - (w[r] * p[c] + p[r] * w[c]) + (r == c ? diagonal : 0.0);
        I.I_O_(r, c) = value;
        I.I_O_(c, r) = value;
      }
    }
    return I;
  }

  // The 6×6 matrix [m 1, -[h]×; [h]×, I_O] mapping a twist to a momentum.
  Matrix6d matrix() const {
    Matrix6d M;
    M.topLeftCorner<3, 3>() = mass_ * Eigen::Matrix3d::Identity();
    M.topRightCorner<3, 3>() = -skew(h_);
    M.bottomLeftCorner<3, 3>() = skew(h_);
    M.bottomRightCorner<3, 3>() = I_O_;
    return M;
  }

 private:
  double mass_;
  Eigen::Vector3d h_;
  Eigen::Matrix3d I_O_;
};

}  // namespace groove::model
