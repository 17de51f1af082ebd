#include "clutterplan/geometry/pose2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <ios>
#include <random>
#include <vector>

namespace clutterplan {
namespace {

TEST(Pose2, ComposeThenInverseIsIdentity) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> xy(-2.0, 2.0);
  std::uniform_real_distribution<double> yaw(-10.0, 10.0);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 X_AB(xy(rng), xy(rng), yaw(rng));
    const Pose2 X_AA = X_AB * X_AB.inverse();
    EXPECT_NEAR(X_AA.x(), 0.0, 1e-12);
    EXPECT_NEAR(X_AA.y(), 0.0, 1e-12);
    EXPECT_NEAR(X_AA.yaw(), 0.0, 1e-12);
  }
}

TEST(Pose2, CompositionMapsPointsLikeSequentialTransforms) {
  const Pose2 X_AB(1.0, 2.0, 0.3);
  const Pose2 X_BC(-0.5, 0.25, -1.1);
  const Vec2 p_C(0.7, -0.2);
  const Vec2 viaSteps = X_AB * (X_BC * p_C);
  const Vec2 viaComposition = (X_AB * X_BC) * p_C;
  EXPECT_NEAR((viaSteps - viaComposition).norm(), 0.0, 1e-12);
}

TEST(Pose2, RotatesCounterClockwise) {
  const Pose2 X(0.0, 0.0, kPi / 2);
  const Vec2 v = X.rotate(Vec2(1.0, 0.0));
  EXPECT_NEAR(v.x(), 0.0, 1e-15);
  EXPECT_NEAR(v.y(), 1.0, 1e-15);
  EXPECT_NEAR((X.rotateInverse(v) - Vec2(1.0, 0.0)).norm(), 0.0, 1e-15);
}

TEST(Pose2, DegreesRoundTrip) {
  const Pose2 X = Pose2::fromDegrees(0.1, 0.2, 45.0);
  EXPECT_DOUBLE_EQ(X.yaw(), kPi / 4);
  EXPECT_NEAR(X.yawDegrees(), 45.0, 1e-12);
}

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.5), 0.5);
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(2 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_GT(wrapAngle(-kPi), 0.0);
}

// std::remainder's answer, bit for bit, wherever wrapAngle takes a shorter way to it.
TEST(WrapAngle, IsTheRemainderOfTwoPiBitForBit) {
  auto byRemainder = [](double angle) {
    if (angle > -kPi && angle <= kPi) return angle;
    double wrapped = std::remainder(angle, 2.0 * kPi);
    if (wrapped <= -kPi) wrapped += 2.0 * kPi;
    return wrapped;
  };
  std::vector<double> angles;
  for (double edge : {kPi, 9.0, 3.0 * kPi, 2.0 * kPi, 5.0 * kPi, 1e3}) {
    for (double sign : {1.0, -1.0}) {
      double a = sign * edge;
      for (int k = 0; k < 4; ++k) a = std::nextafter(a, 0.0);
      for (int k = 0; k < 9; ++k, a = std::nextafter(a, sign * 1e9)) angles.push_back(a);
    }
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> any(-20.0, 20.0);
  for (int i = 0; i < 200000; ++i) angles.push_back(any(rng));
  for (double a : angles) {
    const double w = wrapAngle(a);
    ASSERT_EQ(w, byRemainder(a)) << std::hexfloat << a;
    ASSERT_TRUE(w > -kPi && w <= kPi) << std::hexfloat << a;
  }
}

TEST(Cross, IsTwoDimensionalCrossProduct) {
  EXPECT_DOUBLE_EQ(cross(Vec2(1, 0), Vec2(0, 1)), 1.0);
  EXPECT_DOUBLE_EQ(cross(Vec2(0, 1), Vec2(1, 0)), -1.0);
  EXPECT_DOUBLE_EQ(cross(Vec2(2, 3), Vec2(4, 6)), 0.0);
}

}  // namespace
}  // namespace clutterplan
