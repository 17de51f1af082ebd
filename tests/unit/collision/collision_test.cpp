#include "clutterplan/collision/collision.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "clutterplan/geometry/convex_hull.hpp"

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

// Two cylinders of a dense shelf 1.5 mm deep: FCL's EPA answers +1e-17 for them in one order of
// the pair (and 0.5 µm off in the other), so the generator placed them so and scene validation
// let it pass. Touching or overlapping shapes are measured by the planner's kernel instead.
TEST(SignedDistance, OverlapsWhereFclGivesUpAreMeasured) {
  const Shape cylinder = Circle(0.03);
  const Pose2 a(0.5229860779498221, 0.30894675687288886, 0);
  const Pose2 b(0.532959492010922, 0.25132009436398506, 0);
  const double depth = (a.translation() - b.translation()).norm() - 0.06;
  ASSERT_LT(depth, -1e-3);
  EXPECT_NEAR(signedDistance(cylinder, a, cylinder, b), depth, 1e-9);
  EXPECT_NEAR(signedDistance(cylinder, b, cylinder, a), depth, 1e-9);
  EXPECT_TRUE(overlaps(cylinder, b, cylinder, a));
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
  EXPECT_FALSE(
      firstContactAlongTranslation(kDisc, Pose2(0, 0, 0), Vec2(3.0, 0.0), kDisc, Pose2(2.0, 1.2, 0))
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

namespace clutterplan {
namespace {

// A palm turned to 90° swept along its own side: its hull's corners are collinear up to the
// rounding of cos(π/2), which once made the swept polygon invalid (`view` and `simulate` of such
// a push stopped with an internal error). Values from that push.
TEST(SweptOverlaps, ABoxSweptAlongItsOwnSideIsARectangle) {
  const Box palm(Vec2(0.03, 0.12));
  const Pose2 X_WA(0.18999999999999997, -0.08, 1.5707963267948966);
  const Vec2 displacement(1.9288187086570813e-17, 0.315);
  std::vector<Vec2> points;
  for (const auto& p : Shape(palm).vertices()) {
    points.push_back(X_WA * p);
    points.push_back(X_WA * p + displacement);
  }
  const auto hull = convexHull(points);
  EXPECT_EQ(hull.size(), 4u);
  EXPECT_FALSE(ConvexPolygon::validate(hull).has_value()) << *ConvexPolygon::validate(hull);
  const Box wall(Vec2(0.02, 0.5));
  EXPECT_NO_THROW(sweptOverlaps(palm, X_WA, displacement, wall, Pose2(0.5, 0.0, 0.0), 1e-6));
  EXPECT_TRUE(sweptOverlaps(palm, X_WA, displacement, wall, Pose2(0.19, 0.1, 0.0), 1e-6));
}

// The same for every quarter turn and many positions: no sweep along a side throws.
TEST(SweptOverlaps, NoSweepAlongASideIsDegenerate) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const Box box(Vec2(0.03, 0.12));
  for (int i = 0; i < 2000; ++i) {
    const Pose2 X_WA(coordinate(random), coordinate(random), (i % 8) * M_PI / 4);
    const Vec2 displacement =
        (0.5 * coordinate(random)) * ((i / 8) % 2 ? X_WA.xAxis() : X_WA.yAxis());
    EXPECT_NO_THROW(sweptOverlaps(box, X_WA, displacement, box, Pose2(2.0, 2.0, 0.0), 1e-6)) << i;
  }
}

}  // namespace
}  // namespace clutterplan
