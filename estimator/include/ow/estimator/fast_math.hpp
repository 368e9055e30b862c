// Elementary functions inline, for the per-tick code: rounding to the nearest integer (the
// sensors' quantization, 40 per harness step, each a libm call before) and the sine and cosine of
// one angle together (the kinematics' joint rotations, 19 per forward pass: the library call was
// a third of a pass). Tests: tests/estimator/test_fast_math.cpp.
#pragma once

#include <cmath>

namespace ow {

/// x rounded to the nearest integer, ties to even: std::nearbyint in the default rounding mode,
/// without the call. Adding and subtracting 1.5·2⁵² leaves no fraction bits, so the sum rounds;
/// |x| ≥ 2⁵¹ (already an integer, or not finite) is returned by std::nearbyint.
inline double roundNearest(double x) noexcept {
  constexpr double kShift = 0x1.8p52;
  if (!(std::abs(x) < 0x1.0p51)) return std::nearbyint(x);
  return (x + kShift) - kShift;
}

/// sin x and cos x, within 2 ulp of std::sin/std::cos as measured for |x| < 1e7; larger or
/// non-finite x go to the standard library.
///
/// Method: x = k·π/2 + r with |r| ≤ π/4 (Cody–Waite: π/2 split into three parts whose first two
/// have 30 significant bits, so k·P1 and k·P2 are exact for |k| < 2²³), then the Taylor series
/// of sin r to r¹⁷ and of cos r to r¹⁶ (the first terms left out are below 3e-18 at r = π/4),
/// then the quadrant k mod 4 picks and signs them.
inline void sinCos(double x, double& s, double& c) noexcept {
  if (!(std::abs(x) < 1e7)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 0.6366197723675814;
  constexpr double kP1 = 1.570796325802803;      // π/2 to 30 bits
  constexpr double kP2 = 9.920935791635221e-10;  // the next 30 bits
  constexpr double kP3 = 5.170182981794105e-19;  // the rest
  const double k = roundNearest(x * kTwoOverPi);
  const double r = ((x - k * kP1) - k * kP2) - k * kP3;
  const double r2 = r * r;
  // 1/n! for the odd and even n of the series
  const double sin_r =
      r +
      r * r2 *
          (-1.0 / 6.0 +
           r2 * (1.0 / 120.0 + r2 * (-1.0 / 5040.0 +
                                     r2 * (1.0 / 362880.0 +
                                           r2 * (-1.0 / 39916800.0 +
                                                 r2 * (1.0 / 6227020800.0 +
                                                       r2 * (-1.0 / 1307674368000.0 +
                                                             r2 * (1.0 / 355687428096000.0))))))));
  const double cos_r =
      1.0 + r2 * (-0.5 + r2 * (1.0 / 24.0 +
                               r2 * (-1.0 / 720.0 +
                                     r2 * (1.0 / 40320.0 +
                                           r2 * (-1.0 / 3628800.0 +
                                                 r2 * (1.0 / 479001600.0 +
                                                       r2 * (-1.0 / 87178291200.0 +
                                                             r2 * (1.0 / 20922789888000.0))))))));
  switch (static_cast<long>(k) & 3) {
    case 0:
      s = sin_r;
      c = cos_r;
      break;
    case 1:
      s = cos_r;
      c = -sin_r;
      break;
    case 2:
      s = -sin_r;
      c = -cos_r;
      break;
    default:
      s = -cos_r;
      c = sin_r;
      break;
  }
}

}  // namespace ow
