#pragma once
// Sine and cosine of one angle, for hot loops that turn a vector by many angles: a push lookup
// turns each blended row's body offset by that sample's turn, four rows per looked-up pose.
// The maths library's sincos is exact to the last bit and costs several times more; this one is
// fdlibm's kernels (k_sin.c, k_cos.c) after a two-part reduction by π/2, within 4e-16 of the
// library's answer for |angle| ≤ kSinCosReach (tests/unit/geometry/sin_cos_test.cpp) and the
// library's own answer beyond. Private to the framework.
#include <cmath>

namespace clutterplan::detail {

/// Angles up to this size are reduced here; larger ones (and non-finite ones) go to std::sin
/// and std::cos. k · kPio2High is exact for every quadrant k this allows.
inline constexpr double kSinCosReach = 1e5;

struct SinCos {
  double sin;
  double cos;
};

inline SinCos sinCos(double angle) {
  if (!(std::abs(angle) <= kSinCosReach)) return {std::sin(angle), std::cos(angle)};
  // π/2 as a 33-bit head and its tail (fdlibm's pio2_1, pio2_1t).
  constexpr double kPio2High = 1.57079632673412561417e+00;
  constexpr double kPio2Low = 6.07710050650619224932e-11;
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  const double k = std::nearbyint(angle * kTwoOverPi);
  const double r = (angle - k * kPio2High) - k * kPio2Low;  // in about [−π/4, π/4]
  const double z = r * r;
  // sin(r) and cos(r) on [−π/4, π/4] (fdlibm's __kernel_sin and __kernel_cos, no tail).
  const double s =
      r + r * z *
              (-1.66666666666666324348e-01 +
               z * (8.33333333332248946124e-03 +
                    z * (-1.98412698298579493134e-04 +
                         z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 +
                                                                z * 1.58969099521155010221e-10)))));
  const double p =
      z * (4.16666666666666019037e-02 +
           z * (-1.38888888888741095749e-03 +
                z * (2.48015872894767294178e-05 +
                     z * (-2.75573143513906633035e-07 +
                          z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  const double c = w + (((1.0 - w) - hz) + z * p);
  switch (static_cast<long long>(k) & 3) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

}  // namespace clutterplan::detail
