#include "clutterplan/geometry/pose2.hpp"

#include <gtest/gtest.h>

#include <random>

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

TEST(Cross, IsTwoDimensionalCrossProduct) {
  EXPECT_DOUBLE_EQ(cross(Vec2(1, 0), Vec2(0, 1)), 1.0);
  EXPECT_DOUBLE_EQ(cross(Vec2(0, 1), Vec2(1, 0)), -1.0);
  EXPECT_DOUBLE_EQ(cross(Vec2(2, 3), Vec2(4, 6)), 0.0);
}

}  // namespace
}  // namespace clutterplan
