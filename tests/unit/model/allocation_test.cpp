// Every per-tick function of groove::model runs without touching the heap once Data exists.

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "groove/model/aba.hpp"
#include "groove/model/centroidal.hpp"
#include "groove/model/configuration.hpp"
#include "groove/model/crba.hpp"
#include "groove/model/data.hpp"
#include "groove/model/energy.hpp"
#include "groove/model/feet.hpp"
#include "groove/model/joint_map.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/leg_ik.hpp"
#include "groove/model/rnea.hpp"
#include "groove/model/urdf.hpp"
#include "groove/testing/allocation_counter.hpp"
#include "model_test_support.hpp"

namespace groove::model {
namespace {

TEST(AllocationTest, AlgorithmsDoNotAllocate) {
  const Model model = load_urdf(testing::hyq_urdf());
  const JointMap map(model, load_joint_map(testing::hyq_joint_map()));
  const LegIk ik(model, map);
  Data data(model);
  std::mt19937 rng(3);
  const testing::State x = testing::random_state(model, rng);
  const std::vector<Force> f_ext(model.num_bodies(), Force{Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6)});
  Matrix6Xd J6(6, model.nv());
  Matrix3Xd J3(3, model.nv());
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nv());
  Eigen::VectorXd q_out(model.nq());
  Eigen::VectorXd v_out(model.nv());
  const int foot = map.foot_frame(Leg::LH);
  const int foot_body = model.frames()[foot].body;
  double sink = 0.0;

  const groove::testing::AllocationCounter counter;
  forward_kinematics(model, data, x.q);
  forward_kinematics(model, data, x.q, x.v);
  sink += frame_pose(model, data, foot).p.x();
  sink += frame_velocity(model, data, foot, ReferenceFrame::kLocal).linear.x();
  sink += rnea(model, data, x.q, x.v, x.a)[0];
  sink += rnea(model, data, x.q, x.v, x.a, f_ext)[0];
  sink += generalized_gravity(model, data, x.q)[0];
  sink += nonlinear_effects(model, data, x.q, x.v)[0];
  sink += crba(model, data, x.q)(0, 0);
  sink += aba(model, data, x.q, x.v, tau)[0];
  sink += aba(model, data, x.q, x.v, tau, f_ext)[0];
  sink += compute_joint_jacobians(model, data, x.q)(0, 0);
  frame_jacobian(model, data, foot, ReferenceFrame::kLocalWorldAligned, J6);
  frame_jacobian(model, data, foot, ReferenceFrame::kLocal, J6);
  point_jacobian(model, data, foot_body, Eigen::Vector3d(0.1, 0.2, 0.3), J3);
  add_point_force(model, data, foot_body, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0, 0, 200), tau);
  sink += point_force_in_body(data, foot_body, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0, 0, 1)).linear.x();
  sink += center_of_mass(model, data, x.q).x();
  sink += com_jacobian(model, data, x.q)(0, 0);
  sink += composite_inertia(model, data, x.q).mass;
  sink += centroidal_momentum_matrix(model, data, x.q)(0, 0);
  sink += kinetic_energy(model, data, x.q, x.v) + potential_energy(model, data, x.q);
  integrate(model, x.q, x.v, 0.01, q_out);
  difference(model, x.q, q_out, v_out);
  configuration_rate(model, x.q, x.v, q_out);
  sink += map.positions(x.q)[0] + map.velocities(x.v)[0];
  map.set_positions(map.positions(x.q), q_out);
  sink += foot_positions(model, data, map)[2].z();
  foot_jacobian(model, data, map, Leg::RF, J3);
  FootForces f_feet;
  f_feet.fill(Eigen::Vector3d(1.0, 2.0, 200.0));
  add_foot_forces(model, data, map, f_feet, tau);
  sink += ik.solve(Leg::RF, Eigen::Vector3d(0.37, -0.32, -0.57), KneeDirection::kBackward).q[0];
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace groove::model
