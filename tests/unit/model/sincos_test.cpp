// The joint transforms' sin and cos against libm.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "groove/model/sincos.hpp"

namespace groove::model {
namespace {

TEST(SinCosTest, AgreesWithLibmOverJointRanges) {
  std::mt19937 rng(1);
  double worst = 0.0;
  auto check = [&](double x) {
    const SinCos sc = groove::model::sincos(x);
    worst = std::max({worst, std::abs(sc.sin - std::sin(x)), std::abs(sc.cos - std::cos(x))});
  };
  std::uniform_real_distribution<double> joint(-10.0, 10.0);
  for (int k = 0; k < 200000; ++k) check(joint(rng));
  std::uniform_real_distribution<double> wide(-1e5, 1e5);
  for (int k = 0; k < 200000; ++k) check(wide(rng));
  // Around the quadrant boundaries and at exact values.
  for (int k = -64; k <= 64; ++k) {
    for (const double eps : {-1e-12, -1e-15, 0.0, 1e-15, 1e-12}) check(k * M_PI / 4.0 + eps);
  }
  EXPECT_LT(worst, 4e-16);
  EXPECT_EQ(groove::model::sincos(0.0).sin, 0.0);
  EXPECT_EQ(groove::model::sincos(0.0).cos, 1.0);
}

TEST(SinCosTest, FallsBackOutsideItsRange) {
  for (const double x : {2e5, -3e7, 1e300}) {
    EXPECT_EQ(groove::model::sincos(x).sin, std::sin(x));
    EXPECT_EQ(groove::model::sincos(x).cos, std::cos(x));
  }
  EXPECT_TRUE(std::isnan(groove::model::sincos(NAN).sin));
  EXPECT_TRUE(std::isnan(groove::model::sincos(INFINITY).cos));
}

}  // namespace
}  // namespace groove::model
