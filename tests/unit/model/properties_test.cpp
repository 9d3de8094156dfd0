// Cross-checks of the algorithms against each other and against physics, on HyQ and the test
// robots: M symmetric positive definite, ABA inverts RNEA, CRBA and RNEA agree, Jacobians are
// derivatives of forward kinematics, momentum and energy balance along integrated trajectories.

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "groove/model/aba.hpp"
#include "groove/model/centroidal.hpp"
#include "groove/model/configuration.hpp"
#include "groove/model/crba.hpp"
#include "groove/model/data.hpp"
#include "groove/model/energy.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/rnea.hpp"
#include "groove/model/urdf.hpp"
#include "model_test_support.hpp"

namespace groove::model {
namespace {

using testing::relative_error;

constexpr int kStates = 20;

struct Robot {
  std::string label;
  std::string path;
  bool fixed_base;
};

class PropertiesTest : public ::testing::TestWithParam<Robot> {
 protected:
  PropertiesTest() : model_(load_urdf(GetParam().path, {.fixed_base = GetParam().fixed_base})), data_(model_) {}

  testing::State random_state() { return testing::random_state(model_, rng_); }

  Model model_;
  Data data_;
  std::mt19937 rng_{99};
};

TEST_P(PropertiesTest, MassMatrixIsSymmetricPositiveDefinite) {
  for (int s = 0; s < kStates; ++s) {
    const Eigen::MatrixXd M = crba(model_, data_, random_state().q);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-15 * M.cwiseAbs().maxCoeff());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(PropertiesTest, AbaInvertsRnea) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = random_state();
    const Eigen::VectorXd tau = rnea(model_, data_, x.q, x.v, x.a);
    EXPECT_LT(relative_error(aba(model_, data_, x.q, x.v, tau), x.a), 1e-10);
  }
}

TEST_P(PropertiesTest, CrbaAndRneaAgree) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = random_state();
    const Eigen::VectorXd tau = rnea(model_, data_, x.q, x.v, x.a);
    const Eigen::VectorXd h = nonlinear_effects(model_, data_, x.q, x.v);
    const Eigen::VectorXd M_a = crba(model_, data_, x.q) * x.a;
    EXPECT_LT(relative_error(M_a + h, tau), 1e-12);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model_.nv());
    const Eigen::VectorXd g = rnea(model_, data_, x.q, zero, zero);
    EXPECT_LT(relative_error(generalized_gravity(model_, data_, x.q), g), 1e-14);
  }
}

TEST_P(PropertiesTest, ExternalForcesEnterAsJacobianTranspose) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = random_state();
    forward_kinematics(model_, data_, x.q);
    // A random world force at a random point of every body.
    std::vector<Force> f_ext(model_.num_bodies(), Force::Zero());
    Eigen::VectorXd J_T_f = Eigen::VectorXd::Zero(model_.nv());
    for (int b = 1; b < model_.num_bodies(); ++b) {
      const Eigen::Vector3d p_W = data_.X_WB[b].p + Eigen::Vector3d::Random() * 0.3;
      const Eigen::Vector3d f_W = Eigen::Vector3d::Random() * 50.0;
      f_ext[b] = point_force_in_body(data_, b, p_W, f_W);
      add_point_force(model_, data_, b, p_W, f_W, J_T_f);
    }
    const Eigen::VectorXd tau_free = rnea(model_, data_, x.q, x.v, x.a);
    const Eigen::VectorXd tau = rnea(model_, data_, x.q, x.v, x.a, f_ext);
    EXPECT_LT(relative_error(tau, tau_free - J_T_f), 1e-12);
    EXPECT_LT(relative_error(aba(model_, data_, x.q, x.v, tau, f_ext), x.a), 1e-9);
  }
}

// Central difference of forward kinematics along v.
struct FrameMotion {
  Eigen::Vector3d linear_W;
  Eigen::Vector3d angular_W;
};

FrameMotion finite_difference(const Model& model, Data& data, int frame, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& v, double h) {
  Eigen::VectorXd q_plus(model.nq());
  Eigen::VectorXd q_minus(model.nq());
  integrate(model, q, v, h, q_plus);
  integrate(model, q, v, -h, q_minus);
  forward_kinematics(model, data, q_plus);
  const Transform X_plus = frame_pose(model, data, frame);
  forward_kinematics(model, data, q_minus);
  const Transform X_minus = frame_pose(model, data, frame);
  const Eigen::AngleAxisd rotation(X_plus.R * X_minus.R.transpose());
  return {(X_plus.p - X_minus.p) / (2.0 * h), rotation.angle() * rotation.axis() / (2.0 * h)};
}

TEST_P(PropertiesTest, FrameJacobiansAreDerivativesOfForwardKinematics) {
  Matrix6Xd J(6, model_.nv());
  Matrix6Xd J_local(6, model_.nv());
  Matrix3Xd J_point(3, model_.nv());
  for (int s = 0; s < 5; ++s) {
    const testing::State x = random_state();
    for (int f = 0; f < static_cast<int>(model_.frames().size()); ++f) {
      const FrameMotion expected = finite_difference(model_, data_, f, x.q, x.v, 1e-6);
      forward_kinematics(model_, data_, x.q, x.v);
      frame_jacobian(model_, data_, f, ReferenceFrame::kLocalWorldAligned, J);
      const Vector6d twist = J * x.v;
      const std::string& name = model_.frames()[f].name;
      EXPECT_LT(relative_error(twist.head<3>(), expected.linear_W), 1e-7) << name;
      EXPECT_LT(relative_error(twist.tail<3>(), expected.angular_W), 1e-7) << name;
      // The same velocity from the velocity pass, and in the frame's own axes.
      const Motion v_aligned = frame_velocity(model_, data_, f, ReferenceFrame::kLocalWorldAligned);
      EXPECT_LT(relative_error(v_aligned.vector(), twist), 1e-12) << name;
      frame_jacobian(model_, data_, f, ReferenceFrame::kLocal, J_local);
      const Motion v_local = frame_velocity(model_, data_, f, ReferenceFrame::kLocal);
      EXPECT_LT(relative_error(J_local * x.v, v_local.vector()), 1e-12) << name;
      const Eigen::Matrix3d R_WF = frame_pose(model_, data_, f).R;
      EXPECT_LT(relative_error(R_WF * v_local.linear, twist.head<3>()), 1e-12) << name;
      point_jacobian(model_, data_, model_.frames()[f].body, frame_pose(model_, data_, f).p, J_point);
      EXPECT_LT(relative_error(J_point, J.topRows<3>()), 1e-15) << name;
    }
  }
}

TEST_P(PropertiesTest, JointJacobianGivesEveryBodyTwist) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = random_state();
    forward_kinematics(model_, data_, x.q, x.v);
    const Matrix6Xd J = compute_joint_jacobians(model_, data_, x.q);
    for (int b = 1; b < model_.num_bodies(); ++b) {
      // The body twist in world axes about the world origin sums the columns of its ancestors.
      Vector6d twist = Vector6d::Zero();
      for (int j = b; j > 0; j = model_.bodies()[j].parent) {
        const Body& body = model_.bodies()[j];
        twist += J.middleCols(body.idx_v, body.nv) * x.v.segment(body.idx_v, body.nv);
      }
      EXPECT_LT(relative_error(twist, data_.X_WB[b].act(data_.v_B[b]).vector()), 1e-12);
    }
  }
}

TEST_P(PropertiesTest, ComJacobianIsTheDerivativeOfTheCom) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = random_state();
    const double h = 1e-6;
    Eigen::VectorXd q_plus(model_.nq());
    Eigen::VectorXd q_minus(model_.nq());
    integrate(model_, x.q, x.v, h, q_plus);
    integrate(model_, x.q, x.v, -h, q_minus);
    const Eigen::Vector3d c_plus = center_of_mass(model_, data_, q_plus);
    const Eigen::Vector3d c_minus = center_of_mass(model_, data_, q_minus);
    const Eigen::Vector3d expected = (c_plus - c_minus) / (2.0 * h);
    EXPECT_LT(relative_error(com_jacobian(model_, data_, x.q) * x.v, expected), 1e-7);
  }
}

TEST_P(PropertiesTest, CentroidalMomentumSumsTheBodies) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = random_state();
    forward_kinematics(model_, data_, x.q, x.v);
    Force h_W = Force::Zero();  // about the world origin
    for (int b = 1; b < model_.num_bodies(); ++b) {
      h_W += data_.X_WB[b].act(model_.bodies()[b].inertia * data_.v_B[b]);
    }
    const Eigen::Vector3d com = center_of_mass(model_, data_, x.q);
    const Vector6d expected = (Vector6d() << h_W.linear, h_W.angular - com.cross(h_W.linear)).finished();
    EXPECT_LT(relative_error(centroidal_momentum_matrix(model_, data_, x.q) * x.v, expected), 1e-12);
    // The linear momentum is the total mass times the CoM velocity.
    EXPECT_LT(relative_error(expected.head<3>(), model_.total_mass() * (com_jacobian(model_, data_, x.q) * x.v)),
              1e-12);
  }
}

TEST_P(PropertiesTest, KineticEnergyIsHalfVMV) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = random_state();
    const double expected = 0.5 * x.v.dot(crba(model_, data_, x.q) * x.v);
    EXPECT_NEAR(kinetic_energy(model_, data_, x.q, x.v), expected, 1e-12 * expected);
  }
}

// Fourth-order Runge-Kutta on (q, v) with dq/dt from configuration_rate and dv/dt from ABA.
class Simulation {
 public:
  Simulation(const Model& model, Data& data) : model_(model), data_(data) {}

  void step(Eigen::VectorXd& q, Eigen::VectorXd& v, double t, double dt,
            const std::function<Eigen::VectorXd(double)>& tau) {
    Eigen::VectorXd dq[4];
    Eigen::VectorXd dv[4];
    const double c[4] = {0.0, 0.5, 0.5, 1.0};
    for (int k = 0; k < 4; ++k) {
      Eigen::VectorXd qk = q;
      Eigen::VectorXd vk = v;
      if (k > 0) {
        qk += c[k] * dt * dq[k - 1];
        vk += c[k] * dt * dv[k - 1];
      }
      dq[k] = Eigen::VectorXd(model_.nq());
      configuration_rate(model_, qk, vk, dq[k]);
      dv[k] = aba(model_, data_, qk, vk, tau(t + c[k] * dt));
    }
    q += dt / 6.0 * (dq[0] + 2.0 * dq[1] + 2.0 * dq[2] + dq[3]);
    v += dt / 6.0 * (dv[0] + 2.0 * dv[1] + 2.0 * dv[2] + dv[3]);
    if (model_.floating_base()) q.segment<4>(3).normalize();
  }

 private:
  const Model& model_;
  Data& data_;
};

TEST_P(PropertiesTest, EnergyRateIsThePowerOfTheJointTorques) {
  testing::State x = random_state();
  x.v *= 0.5;
  // Smooth, joint-only torques; the base is unactuated.
  Eigen::VectorXd amplitude = Eigen::VectorXd::Zero(model_.nv());
  for (int k = model_.joint_v_offset(); k < model_.nv(); ++k) amplitude[k] = 3.0 * std::cos(1.7 * k);
  const auto tau = [&](double t) -> Eigen::VectorXd { return amplitude * std::sin(4.0 * t + 0.3); };
  Simulation sim(model_, data_);
  const double dt = 5e-5;
  std::vector<Eigen::VectorXd> q{x.q};
  std::vector<Eigen::VectorXd> v{x.v};
  for (int k = 0; k < 300; ++k) {
    Eigen::VectorXd q_next = q.back();
    Eigen::VectorXd v_next = v.back();
    sim.step(q_next, v_next, k * dt, dt, tau);
    q.push_back(q_next);
    v.push_back(v_next);
  }
  std::vector<double> T;
  std::vector<double> V;
  for (std::size_t k = 0; k < q.size(); ++k) {
    T.push_back(kinetic_energy(model_, data_, q[k], v[k]));
    V.push_back(potential_energy(model_, data_, q[k]));
  }
  // Central differences; the error is measured against the size of the terms that must cancel.
  double worst = 0.0;
  double scale = 0.0;
  for (std::size_t k = 1; k + 1 < q.size(); ++k) {
    const double dT_dt = (T[k + 1] - T[k - 1]) / (2.0 * dt);
    const double dV_dt = (V[k + 1] - V[k - 1]) / (2.0 * dt);
    const double power = v[k].dot(tau(static_cast<double>(k) * dt));
    worst = std::max(worst, std::abs(dT_dt + dV_dt - power));
    scale = std::max(scale, std::abs(dT_dt) + std::abs(dV_dt) + std::abs(power));
  }
  EXPECT_LT(worst, 1e-6 * scale) << "largest |dE/dt - v^T tau| [W] against terms of " << scale << " W";
}

TEST_P(PropertiesTest, IntegrateAndDifferenceAreInverse) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = random_state();
    Eigen::VectorXd q1(model_.nq());
    integrate(model_, x.q, x.v, 0.7, q1);
    Eigen::VectorXd v(model_.nv());
    difference(model_, x.q, q1, v);
    EXPECT_LT(relative_error(v, 0.7 * x.v), 1e-12);
    // A constant body twist: integrating in two steps is integrating once.
    Eigen::VectorXd q_half(model_.nq());
    Eigen::VectorXd q_two(model_.nq());
    integrate(model_, x.q, x.v, 0.3, q_half);
    integrate(model_, q_half, x.v, 0.4, q_two);
    EXPECT_LT(relative_error(q_two, q1), 1e-12);
    // configuration_rate is the derivative of integrate.
    Eigen::VectorXd q_dot(model_.nq());
    configuration_rate(model_, x.q, x.v, q_dot);
    Eigen::VectorXd q_plus(model_.nq());
    Eigen::VectorXd q_minus(model_.nq());
    integrate(model_, x.q, x.v, 1e-6, q_plus);
    integrate(model_, x.q, x.v, -1e-6, q_minus);
    EXPECT_LT(relative_error(q_dot, (q_plus - q_minus) / 2e-6), 1e-8);
  }
}

TEST(CompositeInertiaTest, IsTheCentroidalInertiaOfTheLockedRobot) {
  for (const std::string& path : {testing::hyq_urdf(), testing::test_urdf("quadruped_4dof.urdf"),
                                  testing::test_urdf("branched_tree.urdf")}) {
    const Model model = load_urdf(path);
    Data data(model);
    std::mt19937 rng(11);
    for (int s = 0; s < kStates; ++s) {
      const testing::State x = testing::random_state(model, rng);
      const CompositeInertia locked = composite_inertia(model, data, x.q);
      // Spin the locked robot about its CoM with ω_W: a base twist only.
      const Eigen::Vector3d omega_W = Eigen::Vector3d::Random();
      const Eigen::Matrix3d R = Eigen::Quaterniond(x.q[3], x.q[4], x.q[5], x.q[6]).normalized().toRotationMatrix();
      Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv());
      v.head<3>() = R.transpose() * omega_W.cross(x.q.head<3>() - locked.p_WCom);
      v.segment<3>(3) = R.transpose() * omega_W;
      const Vector6d h = centroidal_momentum_matrix(model, data, x.q) * v;
      EXPECT_LT(h.head<3>().norm(), 1e-12 * locked.mass) << path;
      EXPECT_LT(relative_error(h.tail<3>(), locked.I_Com_W * omega_W), 1e-12) << path;
      EXPECT_LT(relative_error(locked.p_WCom, center_of_mass(model, data, x.q)), 1e-14) << path;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Robots, PropertiesTest,
    ::testing::Values(Robot{"hyq", testing::hyq_urdf(), false},
                      Robot{"quadruped_4dof", testing::test_urdf("quadruped_4dof.urdf"), false},
                      Robot{"branched_tree_floating", testing::test_urdf("branched_tree.urdf"), false},
                      Robot{"branched_tree_fixed", testing::test_urdf("branched_tree.urdf"), true},
                      Robot{"arm_world_fixed", testing::test_urdf("arm_world_fixed.urdf"), false}),
    [](const ::testing::TestParamInfo<Robot>& info) { return info.param.label; });

}  // namespace
}  // namespace groove::model
