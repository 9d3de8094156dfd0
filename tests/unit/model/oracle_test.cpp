// groove::model against MuJoCo 2.2.2 (an independent implementation) on HyQ and on robots authored
// for the tests: mass, forward kinematics of every frame, CoM, mass matrix, RNEA and gravity, at
// random states with the base anywhere. Agreement to 1e-9 relative.

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "groove/model/centroidal.hpp"
#include "groove/model/crba.hpp"
#include "groove/model/data.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/rnea.hpp"
#include "groove/model/urdf.hpp"
#include "model_test_support.hpp"

namespace groove::model {
namespace {

using testing::MujocoOracle;
using testing::relative_error;

constexpr double kTolerance = 1e-9;
constexpr int kStates = 25;

struct Robot {
  std::string label;
  std::string path;
  bool fixed_base;  // MuJoCo welds a root that is not `world`
};

class OracleTest : public ::testing::TestWithParam<Robot> {
 protected:
  OracleTest()
      : model_(load_urdf(GetParam().path, {.fixed_base = GetParam().fixed_base})),
        data_(model_),
        oracle_(GetParam().path, model_) {}

  Model model_;
  Data data_;
  MujocoOracle oracle_;
  std::mt19937 rng_{20240611};
};

TEST_P(OracleTest, TotalMassAgrees) {
  EXPECT_NEAR(model_.total_mass(), oracle_.total_mass(), 1e-12 * oracle_.total_mass());
}

TEST_P(OracleTest, EveryFramePoseAgrees) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = testing::random_state(model_, rng_);
    oracle_.set_state(x.q, x.v);
    forward_kinematics(model_, data_, x.q);
    for (int f = 0; f < static_cast<int>(model_.frames().size()); ++f) {
      const std::string& name = model_.frames()[f].name;
      const Transform X_WF = frame_pose(model_, data_, f);
      EXPECT_LT(relative_error(X_WF.p, oracle_.body_position(name)), kTolerance) << name;
      EXPECT_LT(relative_error(X_WF.R, oracle_.body_rotation(name)), kTolerance) << name;
    }
  }
}

TEST_P(OracleTest, CenterOfMassAgrees) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = testing::random_state(model_, rng_);
    oracle_.set_state(x.q, x.v);
    EXPECT_LT(relative_error(center_of_mass(model_, data_, x.q), oracle_.com()), kTolerance);
  }
}

TEST_P(OracleTest, MassMatrixAgrees) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = testing::random_state(model_, rng_);
    oracle_.set_state(x.q, x.v);
    EXPECT_LT(relative_error(crba(model_, data_, x.q), oracle_.mass_matrix()), kTolerance);
  }
}

TEST_P(OracleTest, InverseDynamicsAgrees) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = testing::random_state(model_, rng_);
    oracle_.set_state(x.q, x.v);
    const Eigen::VectorXd expected = oracle_.inverse_dynamics(x.a);
    EXPECT_LT(relative_error(rnea(model_, data_, x.q, x.v, x.a), expected), kTolerance);
  }
}

TEST_P(OracleTest, GeneralizedGravityAgrees) {
  for (int s = 0; s < kStates; ++s) {
    const testing::State x = testing::random_state(model_, rng_);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model_.nv());
    oracle_.set_state(x.q, zero);
    const Eigen::VectorXd expected = oracle_.inverse_dynamics(zero);
    EXPECT_LT(relative_error(generalized_gravity(model_, data_, x.q), expected), kTolerance);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Robots, OracleTest,
    ::testing::Values(Robot{"hyq", testing::hyq_urdf(), false},
                      Robot{"quadruped_4dof", testing::test_urdf("quadruped_4dof.urdf"), false},
                      Robot{"branched_tree", testing::test_urdf("branched_tree.urdf"), true},
                      Robot{"arm_world_fixed", testing::test_urdf("arm_world_fixed.urdf"), false}),
    [](const ::testing::TestParamInfo<Robot>& info) { return info.param.label; });

}  // namespace
}  // namespace groove::model
