#include "clutterplan/collision/collision.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace clutterplan {
namespace {

const Shape kUnitBox = Box(Vec2(1.0, 1.0));
const Shape kDisc = Circle(0.5);
const Shape kDiamond = ConvexPolygon({{0.5, 0}, {0, 0.5}, {-0.5, 0}, {0, -0.5}});

TEST(SignedDistance, SeparatedBoxes) {
  EXPECT_NEAR(signedDistance(kUnitBox, Pose2(0, 0, 0), kUnitBox, Pose2(1.25, 0, 0)), 0.25, 1e-9);
}

TEST(SignedDistance, OverlappingBoxesGivePenetrationDepth) {
  EXPECT_NEAR(signedDistance(kUnitBox, Pose2(0, 0, 0), kUnitBox, Pose2(0.9, 0, 0)), -0.1, 1e-6);
}

TEST(SignedDistance, DiscAndRotatedBox) {
  // Box turned 45°: its corner points at the disc, sqrt(0.5) from its centre.
  const double d = signedDistance(kDisc, Pose2(0, 0, 0), kUnitBox, Pose2(2.0, 0, kPi / 4));
  EXPECT_NEAR(d, 2.0 - std::sqrt(0.5) - 0.5, 1e-4);
}

TEST(SignedDistance, PolygonPrism) {
  EXPECT_NEAR(signedDistance(kDiamond, Pose2(0, 0, 0), kUnitBox, Pose2(1.5, 0, 0)), 0.5, 1e-9);
  EXPECT_NEAR(signedDistance(kDiamond, Pose2(0, 0, 0), kDiamond, Pose2(0, 1.5, 0)), 0.5, 1e-9);
}

TEST(Overlaps, TouchingIsNotOverlapping) {
  EXPECT_FALSE(overlaps(kUnitBox, Pose2(0, 0, 0), kUnitBox, Pose2(1.0, 0, 0)));
  EXPECT_TRUE(overlaps(kUnitBox, Pose2(0, 0, 0), kUnitBox, Pose2(0.99, 0, 0)));
  EXPECT_FALSE(overlaps(kDisc, Pose2(0, 0, 0), kDisc, Pose2(1.001, 0, 0)));
  EXPECT_TRUE(overlaps(kDisc, Pose2(0, 0, 0), kDisc, Pose2(0.99, 0, 0)));
}

TEST(FirstContact, BoxTranslatingTowardBox) {
  const auto t = firstContactAlongTranslation(kUnitBox, Pose2(0, 0, 0), Vec2(2.0, 0.0), kUnitBox,
                                              Pose2(2.0, 0.2, 0));
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 0.5, 1e-6);  // gap of 1 m along a 2 m motion
}

TEST(FirstContact, DiscAlongDiagonal) {
  // Disc (r = 0.5) centre moves along +x; the box spans x ∈ [1, 2], y ∈ [0.3, 1.3], so the disc
  // first touches its corner (1, 0.3), when (1 − x)² + 0.3² = 0.5².
  const auto t = firstContactAlongTranslation(kDisc, Pose2(0, 0, 0), Vec2(1.0, 0.0), kUnitBox,
                                              Pose2(1.5, 0.8, 0));
  ASSERT_TRUE(t.has_value());
  const double expectedX = 1.0 - std::sqrt(0.25 - 0.3 * 0.3);
  EXPECT_NEAR(*t, expectedX, 1e-5);
}

TEST(FirstContact, MissReturnsNothing) {
  EXPECT_FALSE(firstContactAlongTranslation(kUnitBox, Pose2(0, 0, 0), Vec2(3.0, 0.0), kUnitBox,
                                            Pose2(2.0, 1.5, 0))
                   .has_value());
  EXPECT_FALSE(firstContactAlongTranslation(kDisc, Pose2(0, 0, 0), Vec2(3.0, 0.0), kDisc,
                                            Pose2(2.0, 1.2, 0))
                   .has_value());
}

TEST(FirstContact, AlreadyOverlappingIsZero) {
  const auto t = firstContactAlongTranslation(kUnitBox, Pose2(0, 0, 0), Vec2(1.0, 0.0), kUnitBox,
                                              Pose2(0.5, 0, 0));
  ASSERT_TRUE(t.has_value());
  EXPECT_DOUBLE_EQ(*t, 0.0);
}

TEST(SweptOverlaps, DetectsObstacleInTheMiddleOfTheMotion) {
  // A thin wall across the path, neither at the start nor at the end.
  const Shape wall = Box(Vec2(0.05, 2.0));
  EXPECT_TRUE(sweptOverlaps(kDisc, Pose2(0, 0, 0), Vec2(4.0, 0), wall, Pose2(2.0, 0, 0)));
  EXPECT_TRUE(sweptOverlaps(kUnitBox, Pose2(0, 0, 0.3), Vec2(4.0, 0), wall, Pose2(2.0, 0, 0)));
  EXPECT_FALSE(sweptOverlaps(kDisc, Pose2(0, 0, 0), Vec2(1.0, 0), wall, Pose2(2.0, 0, 0)));
  // Passing beside it.
  EXPECT_FALSE(sweptOverlaps(kDisc, Pose2(0, 3.0, 0), Vec2(4.0, 0), wall, Pose2(2.0, 0, 0)));
}

TEST(SweptOverlaps, GrazingAlongAFaceIsNotOverlap) {
  // The box slides exactly along the other's face: touching all the way, never penetrating.
  EXPECT_FALSE(sweptOverlaps(kUnitBox, Pose2(0, 0, 0), Vec2(3.0, 0), kUnitBox, Pose2(1.5, 1.0, 0)));
}

}  // namespace
}  // namespace clutterplan
