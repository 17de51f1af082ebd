#include "clutterplan/geometry/shape.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "clutterplan/core/error.hpp"
#include "clutterplan/geometry/convex_hull.hpp"

namespace clutterplan {
namespace {

// Mean distance from the COM over the footprint: the limit-surface c of a uniform pressure.
double meanAreaDistance(const Shape& s) { return s.areaMomentAbout(Vec2::Zero()) / s.area(); }
double meanBoundaryDistance(const Shape& s) {
  return s.boundaryMomentAbout(Vec2::Zero()) / s.perimeter();
}

// Reference values from the closed forms (PHYSICS.md, reference case 1), 1e-4 relative.
TEST(ShapeMoments, SquareUniformMatchesClosedForm) {
  const Shape square = Box(Vec2(0.09, 0.09));
  EXPECT_NEAR(meanAreaDistance(square), 0.0344338, 0.0344338 * 1e-4);
  EXPECT_NEAR(meanAreaDistance(square) / 0.09, (std::sqrt(2.0) + std::log(1 + std::sqrt(2.0))) / 6,
              1e-12);
}

TEST(ShapeMoments, DiscAndRing) {
  const Shape disc = Circle(5.0);
  EXPECT_NEAR(meanAreaDistance(disc), 10.0 / 3.0, 1e-12);
  EXPECT_NEAR(meanBoundaryDistance(disc), 5.0, 1e-12);
}

TEST(ShapeMoments, RectangleMatchesClosedForm) {
  const double a = 11.25 / 2;
  const double b = 9.0 / 2;
  const double d = std::hypot(a, b);
  const double expected =
      (a * b * d / 3 + a * a * a / 6 * std::log((b + d) / a) + b * b * b / 6 * std::log((a + d) / b)) /
      (a * b);
  const Shape rectangle = Box(Vec2(11.25, 9.0));
  EXPECT_NEAR(meanAreaDistance(rectangle), expected, 1e-12);
  EXPECT_NEAR(meanAreaDistance(rectangle), 3.88830, 3.88830 * 1e-4);
}

TEST(ShapeMoments, SquarePerimeter) {
  const Shape square = Box(Vec2(9.0, 9.0));
  EXPECT_NEAR(meanBoundaryDistance(square), 5.16507, 5.16507 * 1e-4);
}

TEST(ShapeMoments, PolygonEqualsBoxAndIsOriginIndependentOfVertexOrderStart) {
  const Shape box = Box(Vec2(0.06, 0.04));
  const Shape polygon = ConvexPolygon({{0.03, 0.02}, {-0.03, 0.02}, {-0.03, -0.02}, {0.03, -0.02}});
  for (const Vec2 p : {Vec2(0, 0), Vec2(0.01, -0.005), Vec2(0.2, 0.1)}) {
    EXPECT_NEAR(box.areaMomentAbout(p), polygon.areaMomentAbout(p), 1e-15);
    EXPECT_NEAR(box.boundaryMomentAbout(p), polygon.boundaryMomentAbout(p), 1e-15);
  }
}

// Off-centre moments against brute-force Monte Carlo-free grid integration.
TEST(ShapeMoments, OffCentreMatchesGridIntegration) {
  const std::vector<Shape> shapes = {Box(Vec2(0.08, 0.05)), Circle(0.04),
                                     ConvexPolygon({{0.04, 0}, {0, 0.03}, {-0.03, 0.01}, {-0.01, -0.03}})};
  const Vec2 p(0.013, -0.007);
  for (const auto& s : shapes) {
    const int n = 1200;
    const double h = 0.1 / n;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Vec2 q(-0.05 + (i + 0.5) * h, -0.05 + (j + 0.5) * h);
        if (s.contains(q)) sum += (q - p).norm() * h * h;
      }
    }
    EXPECT_NEAR(s.areaMomentAbout(p), sum, std::abs(sum) * 2e-3) << toString(s.type());
  }
}

TEST(ShapeMoments, CircleBoundaryOffCentreMatchesPolygonLimit) {
  const Shape disc = Circle(0.05);
  const Vec2 p(0.02, 0.01);
  const Shape fine = ConvexPolygon(disc.polygonApproximation(4096));
  EXPECT_NEAR(disc.boundaryMomentAbout(p), fine.boundaryMomentAbout(p), 1e-7);
  EXPECT_NEAR(disc.areaMomentAbout(p), fine.areaMomentAbout(p), 1e-7);
}

TEST(Shape, AreaCentroidPerimeter) {
  const Shape box = Box(Vec2(0.2, 0.1));
  EXPECT_DOUBLE_EQ(box.area(), 0.02);
  EXPECT_NEAR(box.perimeter(), 0.6, 1e-15);
  EXPECT_NEAR(box.centroid().norm(), 0.0, 1e-15);
  const Shape triangle = ConvexPolygon({{0, 0}, {3, 0}, {0, 3}});
  EXPECT_DOUBLE_EQ(triangle.area(), 4.5);
  EXPECT_NEAR((triangle.centroid() - Vec2(1, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(Shape(Circle(2.0)).area(), 4 * kPi, 1e-12);
  EXPECT_NEAR(triangle.boundingRadius(), 3.0, 1e-15);
}

TEST(Shape, Contains) {
  const Shape box = Box(Vec2(0.2, 0.1));
  EXPECT_TRUE(box.contains(Vec2(0.1, 0.05)));
  EXPECT_FALSE(box.contains(Vec2(0.1001, 0.0)));
  EXPECT_TRUE(box.contains(Vec2(0.1001, 0.0), 1e-3));
  EXPECT_TRUE(Shape(Circle(1.0)).contains(Vec2(0.6, 0.8)));
  EXPECT_FALSE(Shape(Circle(1.0)).contains(Vec2(0.7, 0.8)));
}

TEST(ShapeValidation, RejectsBadSizes) {
  EXPECT_THROW(Box(Vec2(0.0, 1.0)), InvalidArgument);
  EXPECT_THROW(Box(Vec2(-1.0, 1.0)), InvalidArgument);
  EXPECT_THROW(Box(Vec2(NAN, 1.0)), InvalidArgument);
  EXPECT_THROW(Circle(0.0), InvalidArgument);
  EXPECT_THROW(Circle{std::numeric_limits<double>::infinity()}, InvalidArgument);
}

TEST(ShapeValidation, PolygonReasons) {
  using V = std::vector<Vec2>;
  auto reason = [](const V& v) { return ConvexPolygon::validate(v).value_or("valid"); };
  EXPECT_EQ(reason({{0, 0}, {1, 0}, {0, 1}}), "valid");
  EXPECT_EQ(reason({{0, 0}, {1, 0}}), "a polygon needs at least 3 vertices, got 2");
  EXPECT_EQ(reason({{0, 0}, {0, 1}, {1, 0}}), "vertices are clockwise; list them counter-clockwise");
  EXPECT_EQ(reason({{0, 0}, {1, 0}, {0.2, 0.2}, {0, 1}}),
            "not convex: the boundary turns clockwise at vertex 2; footprints must be convex: give "
            "the outline's convex hull instead (3 of these 4 vertices, counter-clockwise)");
  EXPECT_EQ(reason({{0, 0}, {0.5, 0}, {1, 0}, {0, 1}}),
            "vertex 1 is collinear with its neighbours; leave it out");
  EXPECT_EQ(reason({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), "vertices 1 and 2 coincide");
  EXPECT_EQ(reason({{0, 0}, {1, 0}, {2, 0}}), "zero area");
  EXPECT_EQ(reason({{0, 0}, {NAN, 0}, {0, 1}}), "vertex 1 is not finite");

  // A pentagram turns left at every vertex but winds twice.
  V star;
  for (int i = 0; i < 5; ++i) {
    const double a = 2 * kPi * (2 * i) / 5;
    star.emplace_back(std::cos(a), std::sin(a));
  }
  EXPECT_THAT(reason(star), ::testing::StartsWith("not convex: the boundary crosses itself; "
                                                  "footprints must be convex"));
  EXPECT_THROW(ConvexPolygon(V{{0, 0}, {0, 1}, {1, 0}}), InvalidArgument);
}

TEST(ConvexHull, DropsInteriorAndCollinearPoints) {
  const auto hull = convexHull({{0, 0}, {1, 0}, {0.5, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0, 0}});
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_FALSE(ConvexPolygon::validate(hull).has_value());
  EXPECT_NEAR(Shape(ConvexPolygon(hull)).area(), 1.0, 1e-15);
}

TEST(ConvexHull, RandomPointsGiveValidPolygonContainingAll) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<Vec2> points(20);
    for (auto& p : points) p = Vec2(u(rng), u(rng));
    const auto hull = convexHull(points);
    ASSERT_FALSE(ConvexPolygon::validate(hull).has_value());
    const Shape shape = ConvexPolygon(hull);
    for (const auto& p : points) EXPECT_TRUE(shape.contains(p, 1e-12));
  }
}

}  // namespace
}  // namespace clutterplan
