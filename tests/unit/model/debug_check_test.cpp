// The debug-build checks of the model's entry points (groove/types/check.hpp): a vector of the
// wrong size, or an id out of range, aborts naming the function, the argument and the sizes. The
// checks exist only without NDEBUG (build-debugchecks, the fuzz build); in the default Release
// build they are compiled out, and so are these tests.
#include <array>

#include <gtest/gtest.h>

#include "groove/model/aba.hpp"
#include "groove/model/centroidal.hpp"
#include "groove/model/configuration.hpp"
#include "groove/model/crba.hpp"
#include "groove/model/data.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/rnea.hpp"
#include "groove/model/urdf.hpp"
#include "model_test_support.hpp"

namespace groove::model {
namespace {

#ifndef NDEBUG

class DebugCheckDeathTest : public ::testing::Test {
 protected:
  DebugCheckDeathTest() : model_(load_urdf(testing::hyq_urdf())), data_(model_) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
  }
  Model model_;
  Data data_;
};

TEST_F(DebugCheckDeathTest, RneaWithAWrongSizedVectorAbortsNamingTheArgumentAndTheSizes) {
  ASSERT_EQ(model_.nq(), 19);  // HyQ: free flyer (position, unit quaternion) + 12 joints
  ASSERT_EQ(model_.nv(), 18);
  const Eigen::VectorXd q = neutral(model_);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model_.nv());
  const Eigen::VectorXd q_wrong = Eigen::VectorXd::Zero(model_.nv());  // nv in place of nq
  EXPECT_DEATH(rnea(model_, data_, q_wrong, v, v), "groove: rnea: q.size\\(\\) = 18, expected model.nq\\(\\) = 19");
  const Eigen::VectorXd a_wrong = Eigen::VectorXd::Zero(12);
  EXPECT_DEATH(rnea(model_, data_, q, v, a_wrong), "groove: rnea: a.size\\(\\) = 12, expected model.nv\\(\\) = 18");
  const std::array<Force, 2> too_few{};
  EXPECT_DEATH(rnea(model_, data_, q, v, v, too_few), "groove: rnea: f_ext_B.size\\(\\) = 2, expected model.num_bodies\\(\\)");
  // The right sizes pass.
  EXPECT_EQ(rnea(model_, data_, q, v, v).size(), model_.nv());
}

TEST_F(DebugCheckDeathTest, TheOtherAlgorithmsCheckTheirSizesToo) {
  const Eigen::VectorXd q = neutral(model_);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model_.nv());
  const Eigen::VectorXd short_q = q.head(model_.nq() - 1);
  EXPECT_DEATH(crba(model_, data_, short_q), "groove: crba: q.size\\(\\) = 18, expected model.nq\\(\\) = 19");
  EXPECT_DEATH(aba(model_, data_, q, v, q), "groove: aba: tau.size\\(\\) = 19, expected model.nv\\(\\) = 18");
  EXPECT_DEATH(center_of_mass(model_, data_, short_q), "groove: center_of_mass: q.size\\(\\) = 18");
  EXPECT_DEATH(forward_kinematics(model_, data_, q, q), "groove: forward_kinematics: v.size\\(\\) = 19");
}

TEST_F(DebugCheckDeathTest, AFrameOrBodyIdOutOfRangeAborts) {
  forward_kinematics(model_, data_, neutral(model_));
  const int frames = static_cast<int>(model_.frames().size());
  EXPECT_DEATH(frame_pose(model_, data_, frames), "groove: frame_pose: frame id: frame >= 0");
  EXPECT_DEATH(frame_pose(model_, data_, -1), "groove: frame_pose: frame id");
  Matrix3Xd J(3, model_.nv());
  EXPECT_DEATH(point_jacobian(model_, data_, model_.num_bodies(), Eigen::Vector3d::Zero(), J),
               "groove: point_jacobian: body id");
  Matrix3Xd J_narrow(3, model_.nv() - 1);
  EXPECT_DEATH(point_jacobian(model_, data_, 1, Eigen::Vector3d::Zero(), J_narrow),
               "groove: point_jacobian: J_W.cols\\(\\) = 17, expected model.nv\\(\\) = 18");
}

#else

TEST(DebugCheck, CompiledOutWithNDEBUG) {
  GTEST_SKIP() << "NDEBUG is defined: the debug-build checks and their death tests are compiled out "
                  "(build-debugchecks runs them)";
}

#endif

}  // namespace
}  // namespace groove::model
