// Reference case 1 (c for standard footprints), the kCenter choice, and the twist↔wrench maps.
#include "clutterplan/mechanics/limit_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

double relativeError(double value, double expected) { return std::abs(value / expected - 1.0); }

// Closed form for a uniform rectangle with half-sides A, B (PHYSICS reference table).
double uniformRectangleC(double A, double B) {
  const double D = std::hypot(A, B);
  return (A * B * D / 3.0 + (A * A * A / 6.0) * std::log((B + D) / A) +
          (B * B * B / 6.0) * std::log((A + D) / B)) /
         (A * B);
}

TEST(LimitSurfaceRadius, ReferenceCase1) {
  EXPECT_LT(
      relativeError(limitSurfaceRadius(Box(Vec2(9, 9)), PressureDistribution::kUniform), 3.44338),
      1e-4);
  EXPECT_LT(relativeError(limitSurfaceRadius(Circle(5), PressureDistribution::kUniform), 3.33333),
            1e-4);
  EXPECT_LT(relativeError(limitSurfaceRadius(Circle(5), PressureDistribution::kPeriphery), 5.0),
            1e-4);
  EXPECT_LT(relativeError(limitSurfaceRadius(Box(Vec2(11.25, 9)), PressureDistribution::kUniform),
                          3.88830),
            1e-4);
  EXPECT_LT(
      relativeError(limitSurfaceRadius(Box(Vec2(9, 9)), PressureDistribution::kPeriphery), 5.16507),
      1e-4);
}

TEST(LimitSurfaceRadius, SquareClosedFormsAndRectangleFormula) {
  const double a = 0.09;
  EXPECT_NEAR(limitSurfaceRadius(Box(Vec2(a, a)), PressureDistribution::kUniform),
              a * (std::sqrt(2.0) + std::log(1.0 + std::sqrt(2.0))) / 6.0, 1e-12);
  for (const auto& [w, h] : {std::pair{0.2, 0.05}, std::pair{0.03, 0.11}, std::pair{1.0, 1.0}}) {
    EXPECT_LT(relativeError(limitSurfaceRadius(Box(Vec2(w, h)), PressureDistribution::kUniform),
                            uniformRectangleC(w / 2, h / 2)),
              1e-10);
  }
}

TEST(LimitSurfaceRadius, PolygonMatchesTheSameBox) {
  const ConvexPolygon square({{-0.03, -0.02}, {0.03, -0.02}, {0.03, 0.02}, {-0.03, 0.02}});
  for (auto pressure : {PressureDistribution::kUniform, PressureDistribution::kPeriphery,
                        PressureDistribution::kCenter}) {
    EXPECT_NEAR(limitSurfaceRadius(square, pressure),
                limitSurfaceRadius(Box(Vec2(0.06, 0.04)), pressure), 1e-12);
  }
}

TEST(LimitSurfaceRadius, CenterIsATenthOfTheInradius) {
  EXPECT_NEAR(limitSurfaceRadius(Box(Vec2(0.09, 0.09)), PressureDistribution::kCenter), 0.0045,
              1e-15);
  EXPECT_NEAR(limitSurfaceRadius(Box(Vec2(0.2, 0.04)), PressureDistribution::kCenter), 0.002,
              1e-15);
  EXPECT_NEAR(limitSurfaceRadius(Circle(0.05), PressureDistribution::kCenter), 0.005, 1e-15);
  EXPECT_NEAR(inradiusAboutOrigin(Box(Vec2(0.2, 0.04))), 0.02, 1e-15);
}

TEST(LimitSurfaceRadius, CenterIsFlooredWhenTheComIsOnTheBoundary) {
  // Origin on a vertex: inradius 0; c falls back to a fraction of sqrt(area/π), still positive.
  const ConvexPolygon triangle({{0, 0}, {0.1, 0}, {0, 0.1}});
  EXPECT_LE(inradiusAboutOrigin(triangle), 1e-15);
  const double c = limitSurfaceRadius(triangle, PressureDistribution::kCenter);
  EXPECT_NEAR(c, (2.0 / 3.0) * kCenterDiscFraction * kCenterInradiusFloor * std::sqrt(0.005 / kPi),
              1e-15);
  EXPECT_GT(c, 0.0);
}

TEST(LimitSurfaceRadius, OrderingCenterUniformPeriphery) {
  for (const Shape& s :
       {Shape(Box(Vec2(0.09, 0.09))), Shape(Circle(0.04)), Shape(Box(Vec2(0.15, 0.05)))}) {
    const double center = limitSurfaceRadius(s, PressureDistribution::kCenter);
    const double uniform = limitSurfaceRadius(s, PressureDistribution::kUniform);
    const double periphery = limitSurfaceRadius(s, PressureDistribution::kPeriphery);
    EXPECT_LT(center, uniform);
    EXPECT_LT(uniform, periphery);
    EXPECT_LE(periphery, s.boundingRadius());
  }
}

TEST(LimitSurface, TwistFromWrenchFollowsTheNormal) {
  const LimitSurface surface(0.05);
  const Twist V = surface.twistFromWrench(Wrench(0.3, -0.2, 0.001));
  EXPECT_DOUBLE_EQ(V.x(), 0.3);
  EXPECT_DOUBLE_EQ(V.y(), -0.2);
  EXPECT_NEAR(V.z(), 0.001 / 0.0025, 1e-15);
}

TEST(LimitSurface, WrenchFromTwistLiesOnTheSurfaceAndInverts) {
  const LimitSurface surface(0.04);
  for (const Twist& V : {Twist(1, 0, 0), Twist(0, 0, 3), Twist(0.2, -0.7, 12.0)}) {
    const Wrench W = surface.wrenchFromTwist(V);
    const double onSurface = W.x() * W.x() + W.y() * W.y() + W.z() * W.z() / (0.04 * 0.04);
    EXPECT_NEAR(onSurface, 1.0, 1e-12);
    const Twist back = surface.twistFromWrench(W);
    EXPECT_NEAR((back.normalized() - V.normalized()).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(surface.wrenchFromTwist(Twist::Zero()), Wrench::Zero());
}

TEST(LimitSurface, MassAtCentreAndValidation) {
  const LimitSurface point(0.0);
  EXPECT_EQ(point.twistFromWrench(Wrench(1, 2, 0)), Twist(1, 2, 0));
  EXPECT_THROW(point.twistFromWrench(Wrench(1, 2, 0.1)), InvalidArgument);
  EXPECT_THROW(LimitSurface(-1.0), InvalidArgument);
  EXPECT_THROW(LimitSurface(std::nan("")), InvalidArgument);
}

}  // namespace
}  // namespace clutterplan
