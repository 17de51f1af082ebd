// overlapsDeeperThan() against a plain reference written from its definition: cores (points,
// segments, convex polygons) apart overlap deeper than the tolerance when they come closer than
// the sum of the roundings less the tolerance; polygon cores that cross, when their penetration
// plus the roundings exceeds it. The kernel answers most pairs from a separating axis without the
// closest features; this holds those shortcuts to the definition.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "clutterplan/collision/planar_convex.hpp"

namespace clutterplan {
namespace {

std::vector<Vec2> core(const RoundedConvex& r) {
  std::vector<Vec2> out;
  for (int i = 0; i < r.size(); ++i) out.push_back(r.vertex(i));
  return out;
}

double pointSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t =
      ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

bool inside(const std::vector<Vec2>& poly, const Vec2& p) {
  if (poly.size() < 3) return false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (cross(poly[(i + 1) % poly.size()] - poly[i], p - poly[i]) < 0) return false;
  }
  return true;
}

bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Distance between two cores, 0 if they meet.
double distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (inside(a, b[0]) || inside(b, a[0])) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Vec2 &a0 = a[i], &a1 = a[(i + 1) % a.size()];
      const Vec2 &b0 = b[j], &b1 = b[(j + 1) % b.size()];
      if (segmentsCross(a0, a1, b0, b1)) return 0.0;
      best = std::min({best, pointSegment(a0, b0, b1), pointSegment(b0, a0, a1)});
    }
  }
  return best;
}

// Penetration of two crossing convex polygons: the least overlap over their edge normals.
double penetration(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double least = std::numeric_limits<double>::infinity();
  for (const auto* p : {&a, &b}) {
    const auto& q = p == &a ? b : a;
    for (std::size_t i = 0; i < p->size(); ++i) {
      const Vec2 e = (*p)[(i + 1) % p->size()] - (*p)[i];
      if (e.norm() == 0) continue;
      const Vec2 n = Vec2(e.y(), -e.x()) / e.norm();
      double gap = std::numeric_limits<double>::infinity();
      for (const Vec2& v : q) gap = std::min(gap, n.dot(v - (*p)[i]));
      least = std::min(least, -gap);
    }
  }
  return least;
}

bool reference(const RoundedConvex& a, const RoundedConvex& b, double tolerance) {
  const double rounding = a.radius() + b.radius();
  const auto ca = core(a);
  const auto cb = core(b);
  const double d = distance(ca, cb);
  if (d > 0.0) return d < rounding - tolerance;
  if (ca.size() >= 3 && cb.size() >= 3) return penetration(ca, cb) + rounding > tolerance;
  return true;
}

RoundedConvex randomRegion(std::mt19937_64& rng, const Vec2& centre, int most = 9) {
  std::uniform_int_distribution<int> count(1, most);
  std::uniform_real_distribution<double> offset(-0.04, 0.04);
  std::uniform_real_distribution<double> radius(0.0, 0.006);
  std::vector<Vec2> points(static_cast<std::size_t>(count(rng)));
  for (Vec2& p : points) p = centre + Vec2(offset(rng), offset(rng));
  if (points.size() == 2 || count(rng) == 1) points.resize(std::min<std::size_t>(points.size(), 2));
  return RoundedConvex::hullOfPoints(points, count(rng) <= 2 ? 0.0 : radius(rng));
}

// Negative: closer than that (the planner's push clearance).
constexpr double kTolerances[] = {-2e-3, -1e-4, 0.0, 1e-4, 2e-3};

// overlapsDeeperThan(a, b) agrees with the reference at every tolerance; cases[1] counts the
// overlapping answers, cases[0] the others.
::testing::AssertionResult agreesAtEveryTolerance(const RoundedConvex& a, const RoundedConvex& b,
                                                  int (&cases)[2]) {
  for (double tolerance : kTolerances) {
    const bool expected = reference(a, b, tolerance);
    if (overlapsDeeperThan(a, b, tolerance) != expected) {
      return ::testing::AssertionFailure() << "cores of " << a.size() << " and " << b.size()
                                           << " vertices, tolerance " << tolerance;
    }
    ++cases[expected ? 1 : 0];
  }
  return ::testing::AssertionSuccess();
}

TEST(OverlapDepth, AgreesWithItsDefinition) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> shift(-0.1, 0.1);
  int cases[2] = {0, 0};
  for (int i = 0; i < 30000; ++i) {
    const RoundedConvex a = randomRegion(rng, Vec2::Zero());
    const RoundedConvex b = randomRegion(rng, Vec2(shift(rng), shift(rng)));
    ASSERT_TRUE(agreesAtEveryTolerance(a, b, cases)) << "case " << i;
  }
  EXPECT_GT(cases[0], 10000);
  EXPECT_GT(cases[1], 10000);
}

// The same on hulls of many edges (a sweep's, of footprints at several poses, which the regions
// above rarely have), pairs near touching included.
TEST(OverlapDepth, AgreesWithItsDefinitionForHullsOfManyEdges) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> shift(-0.09, 0.09);
  int cases[2] = {0, 0};
  int manyEdges = 0;
  for (int i = 0; i < 20000; ++i) {
    const RoundedConvex a = randomRegion(rng, Vec2::Zero(), 60);
    const RoundedConvex b = randomRegion(rng, Vec2(shift(rng), shift(rng)), 60);
    if (a.size() >= 8 || b.size() >= 8) ++manyEdges;
    ASSERT_TRUE(agreesAtEveryTolerance(a, b, cases)) << "case " << i;
  }
  EXPECT_GT(manyEdges, 10000);
  EXPECT_GT(cases[0], 10000);
  EXPECT_GT(cases[1], 10000);
}

// Where overlapsDeeperThan reports a direction, its answer is the same as without one, it is false,
// and the direction is a unit vector along which the cores lie apart by the rounding less the
// tolerance (apartAlong); the step 4c search tries such directions first on other pairs.
TEST(OverlapDepth, ReportsADirectionThatShowsThemApart) {
  std::mt19937_64 rng(37);
  std::uniform_real_distribution<double> shift(-0.07, 0.07);
  int reported = 0;
  int notReported = 0;
  for (int i = 0; i < 20000; ++i) {
    const RoundedConvex a = randomRegion(rng, Vec2::Zero(), i % 2 == 0 ? 9 : 60);
    const RoundedConvex b = randomRegion(rng, Vec2(shift(rng), shift(rng)), i % 2 == 0 ? 9 : 60);
    for (double tolerance : kTolerances) {
      Vec2 axis = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
      const bool deeper = overlapsDeeperThan(a, b, tolerance, axis);
      ASSERT_EQ(deeper, overlapsDeeperThan(a, b, tolerance)) << "case " << i;
      if (std::isnan(axis.x())) {
        ++notReported;
        continue;
      }
      ++reported;
      ASSERT_FALSE(deeper) << "case " << i;
      ASSERT_NEAR(axis.norm(), 1.0, 1e-12) << "case " << i;
      ASSERT_TRUE(apartAlong(spanAlong(a.vertices(), axis), spanAlong(b.vertices(), axis),
                             a.radius() + b.radius(), tolerance))
          << "case " << i << ", tolerance " << tolerance;
    }
  }
  EXPECT_GT(reported, 5000);
  EXPECT_GT(notReported, 10000);
}

// A direction that apartAlong accepts shows the regions overlapping no deeper than the tolerance,
// whichever direction it is (here random ones, most of which show nothing).
TEST(OverlapDepth, AnyDirectionApartAlongAcceptsIsACertificate) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> shift(-0.1, 0.1);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  int accepted = 0;
  for (int i = 0; i < 30000; ++i) {
    const RoundedConvex a = randomRegion(rng, Vec2::Zero());
    const RoundedConvex b = randomRegion(rng, Vec2(shift(rng), shift(rng)));
    const double turn = angle(rng);
    const Vec2 u(std::cos(turn), std::sin(turn));
    for (double tolerance : kTolerances) {
      if (!apartAlong(spanAlong(a.vertices(), u), spanAlong(b.vertices(), u),
                      a.radius() + b.radius(), tolerance)) {
        continue;
      }
      ++accepted;
      ASSERT_FALSE(reference(a, b, tolerance)) << "case " << i << ", tolerance " << tolerance;
      ASSERT_FALSE(overlapsDeeperThan(a, b, tolerance)) << "case " << i;
    }
  }
  EXPECT_GT(accepted, 20000);
}

// overlapDepth is exact for polygon cores and for cores apart, a lower bound otherwise; moved
// by less than it less a tolerance, in any direction, two regions still overlap deeper than the
// tolerance (the start-pose search skips its steps on this).
TEST(OverlapDepth, IsTheDepthAndMovesWithinItKeepTheOverlap) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> shift(-0.06, 0.06);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int overlapping = 0;
  int exact = 0;
  for (int i = 0; i < 30000; ++i) {
    const RoundedConvex a = randomRegion(rng, Vec2::Zero());
    RoundedConvex b = randomRegion(rng, Vec2(shift(rng), shift(rng)));
    const double depth = overlapDepth(a, b);
    const auto ca = core(a);
    const auto cb = core(b);
    const double rounding = a.radius() + b.radius();
    const double d = distance(ca, cb);
    if (d > 0.0) {
      ASSERT_NEAR(depth, rounding - d, 1e-12) << "case " << i;
    } else if (ca.size() >= 3 && cb.size() >= 3) {
      ASSERT_NEAR(depth, penetration(ca, cb) + rounding, 1e-12) << "case " << i;
      ++exact;
    } else {
      ASSERT_GE(depth, rounding - 1e-12) << "case " << i;
    }
    const double tolerance = 1e-4;
    if (depth <= tolerance) continue;
    ++overlapping;
    // Moved by nearly the whole allowance, in a random direction: still overlapping.
    const double angle = 2.0 * kPi * unit(rng);
    const double length = (depth - tolerance) * (1.0 - 1e-6) * std::sqrt(unit(rng));
    std::vector<Vec2> moved = cb;
    for (Vec2& v : moved) v += length * Vec2(std::cos(angle), std::sin(angle));
    b = RoundedConvex::hullOfPoints(moved, b.radius());
    ASSERT_TRUE(overlapsDeeperThan(a, b, tolerance))
        << "case " << i << ": moved " << length << " of a depth " << depth;
  }
  EXPECT_GT(overlapping, 5000);
  EXPECT_GT(exact, 2000);
}

}  // namespace
}  // namespace clutterplan
