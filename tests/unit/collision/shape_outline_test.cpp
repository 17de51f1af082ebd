// ShapeOutline::widthAlongYOverTurn: the widest a footprint gets across the fingers over a turn,
// checked against the width of the placed footprint at many yaws of the turn.
#include <gtest/gtest.h>

#include <random>

#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

double widthAt(const ShapeOutline& outline, double yaw) {
  const RoundedConvex placed = outline.placed(Pose2(0.3, -0.1, yaw));
  return placed.bounds().max.y() - placed.bounds().min.y();
}

TEST(ShapeOutlineWidth, AtOneYawIsThePlacedWidth) {
  const ShapeOutline box(Box(Vec2(0.06, 0.088)));
  for (double yaw : {0.0, 0.3, 1.2, -2.0, 3.1}) {
    EXPECT_NEAR(box.widthAlongYOverTurn(yaw, yaw), widthAt(box, yaw), 1e-12) << yaw;
  }
  EXPECT_DOUBLE_EQ(ShapeOutline(Circle(0.04)).widthAlongYOverTurn(0.0, 1.0), 0.08);
  EXPECT_THROW(box.widthAlongYOverTurn(0.2, 0.1), InvalidArgument);
}

TEST(ShapeOutlineWidth, BoundsEveryYawOfTheTurnAndIsReachedBySymmetricShapes) {
  // A square across its diagonal: from 0° to 90° it is widest at 45°, √2 times its side.
  const ShapeOutline square(Box(Vec2(0.05, 0.05)));
  EXPECT_NEAR(square.widthAlongYOverTurn(0.0, 0.5 * kPi), 0.05 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(square.widthAlongYOverTurn(-0.1, 0.1), widthAt(square, 0.1), 1e-12);
  // A triangle (not symmetric about its origin) and a box, over random turns: never below any
  // sampled width, and within 1 µm of the widest for the box.
  const ShapeOutline triangle(
      ConvexPolygon({Vec2(-0.03, -0.02), Vec2(0.05, -0.01), Vec2(0.0, 0.04)}));
  const ShapeOutline box(Box(Vec2(0.06, 0.12)));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> from(-4.0, 4.0), turn(0.0, 1.5);
  for (int i = 0; i < 200; ++i) {
    const double a = from(rng);
    const double b = a + turn(rng);
    for (const ShapeOutline* outline : {&triangle, &box}) {
      double widest = 0.0;
      for (int k = 0; k <= 400; ++k)
        widest = std::max(widest, widthAt(*outline, a + (b - a) * k / 400));
      const double bound = outline->widthAlongYOverTurn(a, b);
      EXPECT_GE(bound, widest - 1e-12);
      if (outline == &box) EXPECT_LE(bound, widest + 1e-6);
    }
  }
  // A whole turn or more: the diameter of the vertices' circle, twice.
  EXPECT_NEAR(box.widthAlongYOverTurn(0.0, 7.0), std::hypot(0.06, 0.12), 1e-12);
}

}  // namespace
}  // namespace clutterplan
