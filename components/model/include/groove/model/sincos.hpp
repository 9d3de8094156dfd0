#pragma once
// sin and cos of one angle, for the joint transforms every algorithm computes (12 of them per
// HyQ call, a fifth of a CRBA through libm). Cody-Waite reduction by pi/2 with a three-part
// constant, then the Taylor series of sin and cos on [-pi/4, pi/4] to the 15th and 16th power,
// whose truncation error is below 1e-16 there. Within 4e-16 of libm for |x| <= 1e5 (tested);
// larger or non-finite arguments go to libm.

#include <cmath>

namespace groove::model {

struct SinCos {
  double sin;
  double cos;
};

inline SinCos sincos(double x) {
  // pi/2 = kPio2Hi + kPio2Mid + kPio2Lo; kPio2Hi and kPio2Mid have 33 significant bits, so k times
  // them is exact for |k| < 2^20.
  constexpr double kPio2Hi = 1.57079632673412561417e+00;
  constexpr double kPio2Mid = 6.07710050630396597660e-11;
  constexpr double kPio2Lo = 2.02226624879595063154e-21;
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kRoundToInteger = 6755399441055744.0;  // 1.5 * 2^52: y + this - this rounds y
  if (!(std::abs(x) <= 1e5)) return {std::sin(x), std::cos(x)};
  const double k = (x * kTwoOverPi + kRoundToInteger) - kRoundToInteger;
  const double r = ((x - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;
  const double r2 = r * r;
  // Horner in r² of the series' coefficients 1/n!.
  const double s =
      r + r * r2 *
              (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
               r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000)))))));
  const double c =
      1.0 - 0.5 * r2 +
      r2 * r2 *
          (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800 +
           r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200 + r2 * (1.0 / 20922789888000)))))));
  switch (static_cast<long>(k) & 3) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

}  // namespace groove::model
