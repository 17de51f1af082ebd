#include "clutterplan/geometry/enclosing_polygon.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "clutterplan/core/error.hpp"
#include "clutterplan/geometry/convex_hull.hpp"
#include "clutterplan/geometry/shape.hpp"

namespace clutterplan {
namespace {

std::vector<Vec2> ellipse(int n, double a, double b) {
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    out.emplace_back(a * std::cos(2 * kPi * i / n), b * std::sin(2 * kPi * i / n));
  }
  return out;
}

// Distance from p to the polygon's boundary: the nearest point of each edge.
double boundaryDistance(const Vec2& p, const std::vector<Vec2>& polygon) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2 e = polygon[(i + 1) % polygon.size()] - a;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * e - p).norm());
  }
  return best;
}

// Contains `given`, is a valid polygon within the budget, and reaches no further out than the
// error it reports, which is reached at one of its vertices.
void expectEncloses(const std::vector<Vec2>& given, const EnclosingPolygon& out, int budget) {
  ASSERT_LE(out.vertices.size(), static_cast<std::size_t>(budget));
  ASSERT_FALSE(ConvexPolygon::validate(out.vertices)) << *ConvexPolygon::validate(out.vertices);
  const Shape planned{ConvexPolygon(out.vertices)};
  const Shape original{ConvexPolygon(given)};
  for (const Vec2& v : given) EXPECT_TRUE(planned.contains(v, 1e-12));
  double farthest = 0.0;
  for (const Vec2& v : out.vertices) {
    farthest = std::max(farthest, original.contains(v) ? 0.0 : boundaryDistance(v, given));
  }
  EXPECT_NEAR(out.error, farthest, 1e-12);
}

TEST(EnclosingPolygon, SmallPolygonsAreReturnedUnchanged) {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const EnclosingPolygon out = enclosingPolygon(square, 4);
  EXPECT_EQ(out.vertices, square);
  EXPECT_EQ(out.error, 0.0);
  EXPECT_THROW(enclosingPolygon({{0, 0}, {1, 0}}, 8), InvalidArgument);
  EXPECT_THROW(enclosingPolygon(square, 2), InvalidArgument);
}

TEST(EnclosingPolygon, ADatasetEllipseOfManyVerticesFitsSixtyFourWithinATenthOfAMillimetre) {
  // Semi-axes of the dataset's ellipse (52.5 × 65 mm), outlined as a mesh would give it.
  const auto given = ellipse(1024, 0.0525, 0.065);
  const EnclosingPolygon out = enclosingPolygon(given, 64);
  expectEncloses(given, out, 64);
  EXPECT_EQ(out.vertices.size(), 64u);
  EXPECT_LE(out.error, kFootprintEnclosureTolerance);
}

TEST(EnclosingPolygon, RedundantVerticesCostNothing) {
  // A box outlined with 40 nearly collinear points per side (as from a mesh): four corners do.
  std::vector<Vec2> given;
  const Vec2 corners[] = {{-0.03, -0.045}, {0.03, -0.045}, {0.03, 0.045}, {-0.03, 0.045}};
  for (int side = 0; side < 4; ++side) {
    const Vec2 a = corners[side];
    const Vec2 b = corners[(side + 1) % 4];
    const Vec2 outward = Vec2((b - a).y(), -(b - a).x()).normalized();
    for (int k = 0; k < 40; ++k) {
      const double t = k / 40.0;
      given.push_back(a + t * (b - a) + 1e-5 * std::sin(kPi * t) * outward);  // bulges 10 µm
    }
  }
  ASSERT_FALSE(ConvexPolygon::validate(given)) << *ConvexPolygon::validate(given);
  const EnclosingPolygon out = enclosingPolygon(given, 8);
  expectEncloses(given, out, 8);
  EXPECT_LT(out.error, 2e-5);
}

TEST(EnclosingPolygon, RandomConvexPolygonsAreEnclosedWithTheErrorTheyReport) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(0.0, 2 * kPi);
  std::uniform_real_distribution<double> radius(0.02, 0.12);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Vec2> points;
    const int n = 20 + trial * 10;
    for (int i = 0; i < n; ++i) {
      const double t = angle(rng);
      const double r = radius(rng);
      points.emplace_back(r * std::cos(t), 0.6 * r * std::sin(t));
    }
    const auto given = convexHull(points);
    if (given.size() <= 8) continue;
    const int budget = std::max(3, static_cast<int>(given.size()) / 3);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << ", " << given.size() << " vertices");
    expectEncloses(given, enclosingPolygon(given, budget), budget);
  }
}

TEST(EnclosingPolygon, ATightBudgetReportsTheErrorItReaches) {
  const auto given = ellipse(1024, 0.2, 0.2);  // a round tray: 64 sides reach ~0.24 mm out
  const EnclosingPolygon out = enclosingPolygon(given, 64);
  expectEncloses(given, out, 64);
  EXPECT_GT(out.error, kFootprintEnclosureTolerance);
  EXPECT_LT(out.error, 0.2 * (1.0 / std::cos(kPi / 64) - 1.0) * 1.5);  // near the regular 64-gon's
}

}  // namespace
}  // namespace clutterplan
