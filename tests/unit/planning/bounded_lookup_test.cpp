// Bounded lookups (docs/primitives.md, "Bounded lookups"): where the rows a lookup blends
// disagree, the planner first checks the region holding every row's own answer, grown by
// kBoundMargin, the bulge of their turn and half their spread, and asks the engine only where that
// region cannot decide. This holds only if the engine's answer lies in that region; measured here
// on the paper's grid against the engine itself.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"
#include "clutterplan/pushdb/push_database.hpp"
#include "random_push_queries.hpp"

namespace clutterplan {
namespace {

using testing::paperTable;
using testing::RandomPushQueries;

// How far the footprint at X_HO sticks out of `region` (0 when inside): over its outline's
// points, or 32 points around a disc.
double protrusion(const Shape& shape, const Pose2& X_HO, const RoundedConvex& region) {
  std::vector<Vec2> points;
  if (const auto* circle = shape.asCircle()) {
    for (int i = 0; i < 32; ++i) {
      const double a = 2.0 * kPi * i / 32;
      points.push_back(X_HO.translation() + circle->radius() * Vec2(std::cos(a), std::sin(a)));
    }
  } else {
    for (const Vec2& v : shape.vertices()) points.push_back(X_HO * v);
  }
  double worst = 0.0;
  for (const Vec2& p : points) {
    const RoundedConvex point = RoundedConvex::fromShape(Circle(1e-9), Pose2(p.x(), p.y(), 0.0));
    worst = std::max(worst, separation(point, region));
  }
  return worst;
}

TEST(RoundedConvexHull, HoldsEveryRegionAndGrowsByTheMargin) {
  const Shape box = Box(Vec2(0.06, 0.088));
  const std::array<RoundedConvex, 3> regions = {
      RoundedConvex::fromShape(box, Pose2(0.0, 0.0, 0.0)),
      RoundedConvex::fromShape(box, Pose2(0.02, 0.01, 0.5)),
      RoundedConvex::fromShape(Circle(0.03), Pose2(-0.03, 0.02, 0.0))};
  const RoundedConvex hull = RoundedConvex::hullOf(regions.data(), 3, 0.002);
  EXPECT_DOUBLE_EQ(hull.radius(), 0.03 + 0.002);
  for (const Vec2& v : box.vertices()) {
    EXPECT_EQ(protrusion(Circle(1e-6), Pose2(0.02, 0.01, 0.5) * Pose2(v.x(), v.y(), 0.0), hull),
              0.0);
  }
  // A point 1 mm outside the first box is inside the hull only thanks to the margin.
  EXPECT_EQ(protrusion(Circle(1e-6), Pose2(0.031, -0.044 - 0.001, 0.0), hull), 0.0);
  // More vertices than a region holds: the bounding box stands in.
  std::vector<RoundedConvex> many;
  std::vector<Vec2> ring;
  for (int i = 0; i < 32; ++i)
    ring.emplace_back(0.05 * std::cos(i * kPi / 16), 0.05 * std::sin(i * kPi / 16));
  for (int k = 0; k < 4; ++k)
    many.push_back(RoundedConvex::fromShape(ConvexPolygon(ring), Pose2(0.01 * k, 0.0, 0.1 * k)));
  const RoundedConvex boxed = RoundedConvex::hullOf(many.data(), 4, 0.0);
  EXPECT_LE(boxed.size(), RoundedConvex::kMaxVertices);
  for (const auto& r : many) {
    EXPECT_LE(boxed.bounds().min.x(), r.bounds().min.x());
    EXPECT_GE(boxed.bounds().max.y(), r.bounds().max.y());
  }
}

TEST(BoundedLookups, TheEngineEndsWithinTheBoundOfTheRows) {
  const Hand hand = Hand::pr2();
  const std::vector<Shape> shapes = testing::propertyShapes();
  for (const Shape& shape : shapes) {
    for (auto pressure : {PressureDistribution::kCenter, PressureDistribution::kPeriphery}) {
      const auto table = paperTable(shape, pressure);
      PushSimulator engine(hand, shape, pressure, 0.6);
      const ShapeOutline outline(shape);
      RandomPushQueries queries(table, 11, 0.01, 0.3);
      int bounded = 0;
      int within = 0;
      int within5 = 0;
      int narrower = 0;  // the engine's width across the hand within the bound's
      for (int i = 0; i < 3000 && bounded < 300; ++i) {
        const auto draw = queries.next();
        if (!draw) continue;
        const Pose2& X_HO = draw->X_HO;
        const double distance = draw->distance;
        const PushQuery query = table->query(X_HO);
        if (query.outcomeAt(distance) != PushOutcome::kPushed || !query.boundable()) continue;
        if (query.doubtAt(distance) == PushLookupDoubt::kNone) continue;
        ++bounded;
        BoundPoses bound;
        const int n = query.boundsAt(distance, bound);
        RoundedConvex region;
        boundedFootprint(outline, bound.data(), n, region);
        PushOptions options;
        options.distance = distance;
        const Pose2 truth = engine.push(X_HO, options).finalPose();
        const double out = protrusion(shape, truth, region);
        within += out == 0.0;
        within5 += out <= 5e-3;
        narrower += outline.widthAlongYOverTurn(truth.yaw(), truth.yaw()) <=
                    boundedWidthAlongY(outline, bound.data(), n) + 1e-9;
      }
      const std::string name = std::string(toString(shape.type())) + "_" + toString(pressure);
      RecordProperty(name + "_bounded", bounded);
      RecordProperty(name + "_within", within);
      ASSERT_GT(bounded, 50) << name;
      // The rows' bound is a model of the engine, not a proof: at least 97 % of its answers lie
      // inside it (98.7–100 % when written), and 99 % within 5 mm of it.
      EXPECT_GE(within, 0.97 * bounded) << name;
      EXPECT_GE(within5, 0.99 * bounded) << name;
      EXPECT_GE(narrower, 0.97 * bounded) << name;
      std::printf("%s: %d bounded, %d within (%.1f %%), %d within 5 mm, %d narrower (%.1f %%)\n",
                  name.c_str(), bounded, within, 100.0 * within / bounded, within5, narrower,
                  100.0 * narrower / bounded);
    }
  }
}

}  // namespace
}  // namespace clutterplan
