// The eight-sided bounds step 4c compares before hulls (world_track.hpp, DiagonalSpan): a bound
// holds its region, so where two bounds are apart the regions cannot overlap, and the bound of a
// sweep's points is the bound of their hull.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "clutterplan/collision/planar_convex.hpp"
#include "planning/world_track.hpp"

namespace clutterplan::detail {
namespace {

std::vector<Vec2> randomPoints(std::mt19937_64& rng, const Vec2& centre, double spread) {
  std::uniform_real_distribution<double> offset(-spread, spread);
  std::uniform_int_distribution<int> count(1, 24);
  std::vector<Vec2> points(static_cast<std::size_t>(count(rng)));
  for (Vec2& p : points) p = centre + Vec2(offset(rng), offset(rng));
  return points;
}

TEST(SweepBounds, ABoundHoldsItsHull) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> radius(0.0, 0.01);
  for (int i = 0; i < 2000; ++i) {
    const std::vector<Vec2> points = randomPoints(rng, Vec2(0.1, -0.2), 0.05);
    const double r = radius(rng);
    const RoundedConvex hull = RoundedConvex::hullOfPoints(points, r);
    const DiagonalSpan ofPoints = DiagonalSpan::of(points, r);
    const DiagonalSpan ofHull = DiagonalSpan::of(hull);
    // The hull's extreme points along a diagonal are among the points.
    EXPECT_NEAR(ofPoints.lo.x(), ofHull.lo.x(), 1e-15);
    EXPECT_NEAR(ofPoints.lo.y(), ofHull.lo.y(), 1e-15);
    EXPECT_NEAR(ofPoints.hi.x(), ofHull.hi.x(), 1e-15);
    EXPECT_NEAR(ofPoints.hi.y(), ofHull.hi.y(), 1e-15);
  }
}

TEST(SweepBounds, RegionsWhoseBoundsAreApartDoNotOverlap) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> radius(0.0, 0.01);
  std::uniform_real_distribution<double> shift(-0.12, 0.12);
  int apart = 0;
  int overlapping = 0;
  for (int i = 0; i < 20000; ++i) {
    const RoundedConvex a =
        RoundedConvex::hullOfPoints(randomPoints(rng, Vec2::Zero(), 0.05), radius(rng));
    const RoundedConvex b = RoundedConvex::hullOfPoints(
        randomPoints(rng, Vec2(shift(rng), shift(rng)), 0.05), radius(rng));
    const bool boundsMeet =
        a.bounds().overlaps(b.bounds()) && DiagonalSpan::of(a).overlaps(DiagonalSpan::of(b));
    const bool deeper = overlapsDeeperThan(a, b, 1e-4);
    if (!boundsMeet) {
      ++apart;
      EXPECT_FALSE(deeper) << "case " << i;
    }
    if (deeper) ++overlapping;
  }
  // Both kinds occur, so the property is exercised.
  EXPECT_GT(apart, 1000);
  EXPECT_GT(overlapping, 1000);
}

}  // namespace
}  // namespace clutterplan::detail
