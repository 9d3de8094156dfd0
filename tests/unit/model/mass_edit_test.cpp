// mass_edit.hpp on HyQ, checked through the dynamics algorithms rather than the stored numbers:
// a mass scale multiplies the mass matrix and keeps the CoM; a point mass adds exactly its own
// kinetic energy ½ m |v_P|² and moves the CoM to the weighted mean.

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "groove/model/centroidal.hpp"
#include "groove/model/crba.hpp"
#include "groove/model/data.hpp"
#include "groove/model/energy.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/mass_edit.hpp"
#include "groove/model/urdf.hpp"
#include "model_test_support.hpp"

namespace groove::model {
namespace {

TEST(MassEdit, ScaleMultipliesTheMassMatrixAndKeepsTheCom) {
  const Model urdf = load_urdf(testing::hyq_urdf());
  constexpr double kScale = 1.37;
  const Model scaled = scale_masses(urdf, kScale);
  EXPECT_NEAR(scaled.total_mass(), kScale * urdf.total_mass(), 1e-12 * urdf.total_mass());
  Data d_urdf(urdf), d_scaled(scaled);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const testing::State s = testing::random_state(urdf, rng);
    const Eigen::MatrixXd M_urdf = crba(urdf, d_urdf, s.q);
    const Eigen::MatrixXd M_scaled = crba(scaled, d_scaled, s.q);
    EXPECT_LT((M_scaled - kScale * M_urdf).norm(), 1e-12 * M_urdf.norm());
    const Eigen::Vector3d c_urdf = center_of_mass(urdf, d_urdf, s.q);
    EXPECT_LT((center_of_mass(scaled, d_scaled, s.q) - c_urdf).norm(), 1e-12);
  }
}

TEST(MassEdit, PointMassAddsItsKineticEnergyAndMovesTheCom) {
  const Model urdf = load_urdf(testing::hyq_urdf());
  const int base = urdf.base_body();
  constexpr double kMass = 8.0;
  const Eigen::Vector3d p_BP(0.12, -0.05, 0.09);
  const Model loaded = add_point_mass(urdf, base, kMass, p_BP);
  EXPECT_NEAR(loaded.total_mass(), urdf.total_mass() + kMass, 1e-12);
  Data d_urdf(urdf), d_loaded(loaded);
  Matrix3Xd J_P(3, urdf.nv());
  std::mt19937 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    const testing::State s = testing::random_state(urdf, rng);
    forward_kinematics(urdf, d_urdf, s.q);
    const Eigen::Vector3d p_WP = d_urdf.X_WB[static_cast<std::size_t>(base)].transform_point(p_BP);
    point_jacobian(urdf, d_urdf, base, p_WP, J_P);
    const Eigen::Vector3d v_P = J_P * s.v;
    const double expected = kinetic_energy(urdf, d_urdf, s.q, s.v) + 0.5 * kMass * v_P.squaredNorm();
    EXPECT_NEAR(kinetic_energy(loaded, d_loaded, s.q, s.v), expected, 1e-12 * expected);
    const Eigen::Vector3d c_urdf = center_of_mass(urdf, d_urdf, s.q);
    const Eigen::Vector3d c_expected = (urdf.total_mass() * c_urdf + kMass * p_WP) / (urdf.total_mass() + kMass);
    EXPECT_LT((center_of_mass(loaded, d_loaded, s.q) - c_expected).norm(), 1e-12);
  }
}

TEST(MassEdit, RejectsBadArguments) {
  const Model urdf = load_urdf(testing::hyq_urdf());
  EXPECT_THROW(scale_masses(urdf, 0.0), std::invalid_argument);
  EXPECT_THROW(scale_masses(urdf, -1.0), std::invalid_argument);
  EXPECT_THROW(add_point_mass(urdf, urdf.base_body(), -0.1, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(add_point_mass(urdf, 0, 1.0, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(add_point_mass(urdf, urdf.num_bodies(), 1.0, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(add_point_mass(urdf, 1, 1.0, Eigen::Vector3d(NAN, 0.0, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace groove::model
