// The lookups' sine and cosine (geometry/sin_cos.hpp): within 4e-16 of the maths library's over
// every quadrant and at its edges, and the library's own answer beyond the reach.
#include "geometry/sin_cos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "clutterplan/geometry/pose2.hpp"

namespace clutterplan {
namespace {

using detail::kSinCosReach;
using detail::sinCos;

TEST(SinCos, AgreesWithTheLibraryWithin4e16OverTheReach) {
  std::vector<double> angles = {0.0, -0.0, 1e-300, -1e-300, 1e-8, kSinCosReach, -kSinCosReach};
  // Either side of every quadrant's edge up to ten turns, where the reduction changes quadrant.
  for (int k = -40; k <= 40; ++k) {
    double a = k * 0.5 * kPi;
    for (int i = 0; i < 4; ++i) a = std::nextafter(a, -1e9);
    for (int i = 0; i < 9; ++i, a = std::nextafter(a, 1e9)) angles.push_back(a);
    angles.push_back(k * 0.5 * kPi + 0.25 * kPi);  // where the kernels reach their widest
    angles.push_back(k * 0.5 * kPi - 0.25 * kPi);
  }
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> turn(-4.0 * kPi, 4.0 * kPi);
  std::uniform_real_distribution<double> far(-kSinCosReach, kSinCosReach);
  for (int i = 0; i < 400000; ++i) angles.push_back(turn(rng));
  for (int i = 0; i < 20000; ++i) angles.push_back(far(rng));
  double worst = 0.0;
  for (double a : angles) {
    const auto [s, c] = sinCos(a);
    const double error = std::max(std::abs(s - std::sin(a)), std::abs(c - std::cos(a)));
    worst = std::max(worst, error);
    ASSERT_LE(error, 4e-16) << std::hexfloat << a;
  }
  // Not the library's code: a change that made it so would not be noticed otherwise.
  EXPECT_GT(worst, 0.0);
}

TEST(SinCos, IsTheLibrarysOwnBeyondTheReachAndForNonFiniteAngles) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double a : {std::nextafter(kSinCosReach, inf), -2e5, 1e300, -1e300}) {
    const auto [s, c] = sinCos(a);
    EXPECT_EQ(s, std::sin(a)) << a;
    EXPECT_EQ(c, std::cos(a)) << a;
  }
  for (double a : {inf, -inf, std::numeric_limits<double>::quiet_NaN()}) {
    const auto [s, c] = sinCos(a);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << a;
  }
}

}  // namespace
}  // namespace clutterplan
