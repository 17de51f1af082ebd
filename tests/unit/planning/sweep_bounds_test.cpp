// The eight-sided bounds step 4c compares before hulls (world_track.hpp, DiagonalSpan): a bound
// holds its region, so where two bounds are apart the regions cannot overlap, and the bound of a
// sweep's points is the bound of their hull. And the broad phase's box of a stretch
// (WorldTrack::reachBox), made from the table's rows without a lookup, holds every footprint of
// the stretch. A track keeps the poses it made (its samples in the world, a bound's poses at
// them): what it answers does not depend on what was read before. A run of stretches swept at
// once holds the sweeps of each of them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "clutterplan/collision/planar_convex.hpp"
#include "planning/world_track.hpp"
#include "random_push_queries.hpp"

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

// Calls fn(shape, outline, draw index, draw, X_WH0, query) for `draws` random pushes of each
// property shape's table (queries drawn from `querySeed`), the hand starting at a random pose in
// the world (from `placeSeed`).
template <typename Fn>
void forEachPlacedPush(std::uint64_t placeSeed, std::uint64_t querySeed, int draws, Fn&& fn) {
  std::mt19937_64 rng(placeSeed);
  std::uniform_real_distribution<double> place(-0.5, 0.5);
  std::uniform_real_distribution<double> turn(-kPi, kPi);
  for (const Shape& shape : testing::propertyShapes()) {
    const ShapeOutline outline(shape);
    const auto table = testing::paperTable(shape, PressureDistribution::kCenter);
    testing::RandomPushQueries queries(table, querySeed, 0.05, 0.3);
    for (int i = 0; i < draws; ++i) {
      const auto draw = queries.next();
      if (!draw) continue;
      const Pose2 X_WH0(place(rng), place(rng), turn(rng));
      const auto query = std::make_shared<const PushQuery>(table->query(draw->X_HO));
      fn(shape, outline, i, *draw, X_WH0, query);
    }
  }
}

TEST(SweepBounds, AReachBoxHoldsEveryFootprintOfItsStretch) {
  int stretches = 0;
  forEachPlacedPush(
      41, 43, 150,
      [&](const Shape& shape, const ShapeOutline& outline, int i, const auto& draw,
          const Pose2& X_WH0, const auto& query) {
        // A looked-up prediction, and the same poses as a whole trajectory (the engine's kind).
        const LazyPushResult lookedUp(query, draw.distance, 1e-3);
        PushResult whole;
        whole.trajectory = query->trajectory(draw.distance);
        for (const LazyPushResult& result : {lookedUp, LazyPushResult(whole)}) {
          const WorldTrack track(X_WH0, result);
          for (double a = 0.0; a < draw.distance; a += 5e-3) {
            const double b = std::min(draw.distance, a + 5e-3);
            Aabb box;
            WorldTrack::Sweep unused;
            ASSERT_FALSE(track.reachBox(a, b, outline, box, unused));
            ++stretches;
            for (int k = 0; k <= 20; ++k) {
              const Aabb footprint = outline.placed(track.at(a + (b - a) * k / 20.0)).bounds();
              ASSERT_TRUE(box.min.x() <= footprint.min.x() && box.min.y() <= footprint.min.y() &&
                          box.max.x() >= footprint.max.x() && box.max.y() >= footprint.max.y())
                  << toString(shape.type()) << " stretch [" << a << ", " << b << "], draw " << i;
            }
          }
        }
      });
  EXPECT_GT(stretches, 10000);
}

// Sweeps read in either order, by two tracks of the same prediction, bounded or not, give the
// same points and radius bit for bit; at a sample's travel the track's pose is that sample moved
// to the world.
TEST(WorldTrack, AnswersTheSameWhateverWasReadBefore) {
  int compared = 0;
  int boundedCompared = 0;
  forEachPlacedPush(59, 61, 60,
                    [&](const Shape& shape, const ShapeOutline& outline, int i, const auto& draw,
                        const Pose2& X_WH0, const auto& query) {
                      for (const bool bounded : {false, true}) {
                        LazyPushResult result(query, draw.distance, 1e-3);
                        result.bounded = bounded;
                        const WorldTrack forward(X_WH0, result);
                        const WorldTrack backward(X_WH0, result);
                        std::vector<double> starts;
                        for (double a = 0.0; a < draw.distance; a += 5e-3) starts.push_back(a);
                        std::vector<WorldTrack::Sweep> ahead(starts.size());
                        std::vector<WorldTrack::Sweep> behind(starts.size());
                        for (std::size_t k = 0; k < starts.size(); ++k) {
                          forward.sweep(starts[k], std::min(draw.distance, starts[k] + 5e-3),
                                        outline, ahead[k]);
                        }
                        for (std::size_t k = starts.size(); k-- > 0;) {
                          backward.sweep(starts[k], std::min(draw.distance, starts[k] + 5e-3),
                                         outline, behind[k]);
                        }
                        for (std::size_t k = 0; k < starts.size(); ++k) {
                          ASSERT_EQ(ahead[k].span.points, behind[k].span.points)
                              << toString(shape.type()) << " draw " << i << " stretch " << k;
                          ASSERT_EQ(ahead[k].radius, behind[k].radius);
                          ++(bounded ? boundedCompared : compared);
                        }
                        for (std::size_t s = 0; s < result.size(); s += 7) {
                          const PlanarPose expected = result.planarPose(s).composedAfter(X_WH0);
                          const Pose2 got = backward.at(result.travel(s));
                          ASSERT_EQ(got.translation(), expected.p) << "sample " << s;
                          ASSERT_EQ(got.yaw(), expected.yaw) << "sample " << s;
                        }
                      }
                    });
  EXPECT_GT(compared, 1000);
  EXPECT_GT(boundedCompared, 1000);
}

// Step 4c probes four stretches at once (MoverSweep::meetsAnything) and searches them one by one
// only where the probe's regions meet something. A probe sweeps with its stretches' ends as
// breaks, so its sweep holds every footprint point of each stretch's sweep (the same numbers)
// with at least its radius, and its reach box holds theirs: what the probe misses, they miss (to
// the last bits of a radius or a box made from other numbers; the search grows a probe by 1 nm).
TEST(WorldTrack, ARunOfStretchesHoldsTheSweepsOfEach) {
  constexpr double kStep = 3.7e-3;  // stretch ends between samples (1 mm apart)
  int runs = 0;
  int boundedRuns = 0;
  forEachPlacedPush(
      67, 71, 40,
      [&](const Shape& shape, const ShapeOutline& outline, int i, const auto& draw,
          const Pose2& X_WH0, const auto& query) {
        for (const bool bounded : {false, true}) {
          LazyPushResult result(query, draw.distance, 1e-3);
          result.bounded = bounded;
          const WorldTrack track(X_WH0, result);
          const int steps = static_cast<int>(std::ceil(draw.distance / kStep - 1e-9));
          for (int first = 0; first < steps; first += 4) {
            const int last = std::min(steps, first + 4);
            std::vector<double> breaks;
            for (int k = first + 1; k < last; ++k)
              breaks.push_back(std::min(draw.distance, k * kStep));
            const double a = std::min(draw.distance, first * kStep);
            const double b = std::min(draw.distance, last * kStep);
            WorldTrack::Sweep run;
            Aabb runBox;
            track.reachBox(a, b, outline, runBox, run, breaks);
            track.sweep(a, b, outline, run, breaks);
            std::vector<double> travels;
            track.travelsIn(a, b, travels, breaks);
            ASSERT_TRUE(std::is_sorted(travels.begin(), travels.end()));
            ASSERT_EQ(std::adjacent_find(travels.begin(), travels.end()), travels.end());
            for (int k = first; k < last; ++k) {
              const double from = std::min(draw.distance, k * kStep);
              const double to = std::min(draw.distance, (k + 1) * kStep);
              WorldTrack::Sweep one;
              Aabb box;
              track.reachBox(from, to, outline, box, one);
              track.sweep(from, to, outline, one);
              for (const Vec2& point : one.span.points) {
                ASSERT_NE(std::find(run.span.points.begin(), run.span.points.end(), point),
                          run.span.points.end())
                    << toString(shape.type()) << " draw " << i << " stretch " << k
                    << (bounded ? ", bounded" : "");
              }
              ASSERT_GE(run.radius, one.radius - 1e-15);
              const Aabb grown{runBox.min - Vec2::Constant(1e-12),
                               runBox.max + Vec2::Constant(1e-12)};
              ASSERT_TRUE(grown.min.x() <= box.min.x() && grown.min.y() <= box.min.y() &&
                          grown.max.x() >= box.max.x() && grown.max.y() >= box.max.y())
                  << toString(shape.type()) << " draw " << i << " stretch " << k;
            }
            ++(bounded ? boundedRuns : runs);
          }
        }
      });
  EXPECT_GT(runs, 500);
  EXPECT_GT(boundedRuns, 500);
}

}  // namespace
}  // namespace clutterplan::detail
