// Lookups the planner can trust (docs/pushdb.md, "When the table is not trusted"): on the
// paper's grid, a lookup without a doubt never places the object more than
// kLookupPenetrationLimit inside the hand, its graspable travel is where its own pose is
// graspable, grazes are doubted or right, and yaws are blended modulo the footprint's symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/pushdb/push_database.hpp"
#include "random_push_queries.hpp"

namespace clutterplan {
namespace {

using testing::paperTable;
using testing::RandomPushQueries;

std::vector<Shape> shapes() { return testing::propertyShapes(); }

double deepestPenetration(const Hand& hand, const Shape& object, const Pose2& X_HO) {
  double deepest = 0.0;
  for (const HandPart& part : hand.parts()) {
    deepest = std::min(deepest, signedDistance(part.placed.shape, part.placed.X_PS, object, X_HO));
  }
  return -deepest;
}

TEST(LookupFidelity, TrustedLookupsStayOutOfTheHandAndAreGraspableWhereTheySay) {
  const Hand hand = Hand::pr2();
  const auto region = graspRegionOf(hand);
  for (const Shape& shape : shapes()) {
    for (auto pressure : {PressureDistribution::kCenter, PressureDistribution::kPeriphery}) {
      const auto table = paperTable(shape, pressure);
      RandomPushQueries queries(table, 7, 0.0, 0.3);
      int pushed = 0;
      int trusted = 0;
      double worst = 0.0;
      for (int i = 0; i < 10000; ++i) {
        const auto query = queries.next();
        if (!query) continue;
        const Pose2& X_HO = query->X_HO;
        const double distance = query->distance;
        const PushPrediction p = table->predict(X_HO, distance);
        if (p.outcome != PushOutcome::kPushed) continue;
        ++pushed;
        if (p.doubt != PushLookupDoubt::kNone) continue;
        ++trusted;
        const Pose2 X_HdO(p.X_H0O.x() - distance, p.X_H0O.y(), p.X_H0O.yaw());
        const double depth = deepestPenetration(hand, shape, X_HdO);
        worst = std::max(worst, depth);
        ASSERT_LE(depth, kLookupPenetrationLimit)
            << toString(shape.type()) << " " << toString(pressure) << " query " << X_HO.x() << ", "
            << X_HO.y() << ", " << X_HO.yaw() << " distance " << distance;
        if (p.graspableTravel && *p.graspableTravel > 0.0) {
          const double g = *p.graspableTravel;
          const Pose2 at = table->predict(X_HO, g).X_H0O;
          const Vec2 com_H(at.x() - g, at.y());
          EXPECT_LT(com_H.x(), region->fingertipX + 1e-4) << "graspable travel " << g;
          EXPECT_LT(std::abs(com_H.y()), region->halfOpening);
        }
      }
      EXPECT_GT(pushed, 2000);
      EXPECT_GT(trusted, pushed / 3) << "most lookups should be answered by the table";
      RecordProperty(std::string(toString(shape.type())) + "_" + toString(pressure) + "_trusted",
                     std::to_string(trusted) + "/" + std::to_string(pushed));
    }
  }
}

// Where the table's rows are in doubt, the refined grids (docs/pushdb.md, "Refined rows") answer
// many of those lookups, under the same rule: a refined lookup without a doubt stays out of the
// hand too.
TEST(LookupFidelity, RefinedLookupsWithoutADoubtStayOutOfTheHand) {
  const Hand hand = Hand::pr2();
  for (const Shape& shape : shapes()) {
    for (auto pressure : {PressureDistribution::kCenter, PressureDistribution::kPeriphery}) {
      const auto table = paperTable(shape, pressure);
      RandomPushQueries queries(table, 11, 0.0, 0.3);
      int doubted = 0;
      int settled = 0;
      for (int i = 0; i < 10000 && doubted < 1500; ++i) {
        const auto query = queries.next();
        if (!query) continue;
        const PushPrediction p = table->predict(query->X_HO, query->distance);
        if (p.outcome != PushOutcome::kPushed || p.doubt == PushLookupDoubt::kNone) continue;
        ++doubted;
        for (int level = 1; level <= PushTable::kMaxRefinement; ++level) {
          const PushQuery q =
              table->query(query->X_HO, PushLookupMethod::kBilinearBodyOffset, level);
          if (q.doubtAt(query->distance) != PushLookupDoubt::kNone) continue;
          ++settled;
          const Pose2 X = q.poseAt(query->distance);
          const Pose2 X_HdO(X.x() - query->distance, X.y(), X.yaw());
          ASSERT_LE(deepestPenetration(hand, shape, X_HdO), kLookupPenetrationLimit)
              << toString(shape.type()) << " " << toString(pressure) << " level " << level;
          break;
        }
      }
      EXPECT_GT(doubted, 300);
      EXPECT_GT(settled, doubted / 4) << "the refined grids should settle many doubts";
      RecordProperty(std::string(toString(shape.type())) + "_" + toString(pressure) + "_settled",
                     std::to_string(settled) + "/" + std::to_string(doubted));
    }
  }
}

TEST(LookupFidelity, GrazesAreDoubtedOrRight) {
  // A 60 × 88 mm box clipped by 1.5 mm of a finger's outer edge: the engine turns it a lot, a
  // row 5 mm further out never touches it.
  const Shape box = Box(Vec2(0.06, 0.088));
  const Hand hand = Hand::pr2();
  for (auto pressure : {PressureDistribution::kCenter, PressureDistribution::kPeriphery}) {
    const auto table = paperTable(box, pressure);
    for (double yawDeg : {0.0, 7.0, 23.0, 41.0, 66.0, 90.0}) {
      const double yaw = degToRad(yawDeg);
      // The outermost y at which a push along +x touches the box, by bisection.
      double inside = 0.0;
      double outside = 0.3;
      for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (inside + outside);
        (table->contactX(mid, yaw) ? inside : outside) = mid;
      }
      const double y = inside - 0.0015;
      const Pose2 X_HO(*table->contactX(y, yaw) + 0.01, y, yaw);
      const PushPrediction p = table->predict(X_HO, 0.2);
      ASSERT_EQ(p.outcome, PushOutcome::kPushed);
      if (p.doubt != PushLookupDoubt::kNone) continue;
      PushOptions options;
      options.distance = 0.2;
      const PushResult engine = simulatePush(hand, box, pressure, 0.6, X_HO, options);
      const Pose2& truth = engine.finalPose();
      EXPECT_LT((truth.translation() - p.X_H0O.translation()).norm(), 0.01)
          << "yaw " << yawDeg << " " << toString(pressure);
      EXPECT_LT(std::abs(wrapAngle(2.0 * (truth.yaw() - p.X_H0O.yaw()))) / 2.0, degToRad(10.0))
          << "yaw " << yawDeg << " " << toString(pressure);
    }
  }
}

TEST(LookupFidelity, RotationalSymmetryOfFootprints) {
  EXPECT_DOUBLE_EQ(Shape(Circle(0.02)).rotationalSymmetry(), 0.0);
  EXPECT_DOUBLE_EQ(Shape(Box(Vec2(0.05, 0.05))).rotationalSymmetry(), kPi / 2);
  EXPECT_DOUBLE_EQ(Shape(Box(Vec2(0.05, 0.07))).rotationalSymmetry(), kPi);
  EXPECT_NEAR(shapes()[2].rotationalSymmetry(), kPi / 3, 1e-12);
  const Shape wedge = ConvexPolygon({Vec2(0, 0), Vec2(0.04, 0), Vec2(0, 0.03)});
  EXPECT_DOUBLE_EQ(wedge.rotationalSymmetry(), 2 * kPi);
}

TEST(LookupFidelity, EngineFingerprintChangesTheKey) {
  // The key hashes the end poses of three short pushes of the very object: inputs that change
  // the engine's behaviour for it change the key, and so does an engine change that changes
  // those pushes. Here the behaviour is changed through the limit surface (pressure) and μ.
  PushTableInputs a;
  a.object = Box(Vec2(0.06, 0.088));
  PushTableInputs b = a;
  b.friction = 0.61;
  PushTableInputs c = a;
  c.pressure = PressureDistribution::kPeriphery;
  EXPECT_NE(pushTableKey(a), pushTableKey(b));
  EXPECT_NE(pushTableKey(a), pushTableKey(c));
  EXPECT_EQ(pushTableKey(a), pushTableKey(a));
}

// The planar answers (for poses that are only moved to the world) are poseAt()'s and boundsAt()'s
// numbers bit for bit, and moving one to the world gives Pose2's composition's numbers.
TEST(LookupFidelity, PlanarAnswersAreThePosesNumbers) {
  auto same = [](const PlanarPose& a, const Pose2& b) {
    return a.p.x() == b.x() && a.p.y() == b.y() && a.yaw == b.yaw();
  };
  const Pose2 X_WH0(0.3, -0.2, 2.5);
  for (const Shape& shape : shapes()) {
    const auto table = paperTable(shape, PressureDistribution::kPeriphery);
    RandomPushQueries queries(table, 13, 0.0, 0.3);
    int withBounds = 0;
    for (int i = 0; i < 2000; ++i) {
      const auto draw = queries.next();
      if (!draw) continue;
      const PushQuery query = table->query(draw->X_HO);
      for (const double s : {0.0, 0.5 * draw->distance, draw->distance, 0.6}) {
        const Pose2 pose = query.poseAt(s);
        ASSERT_TRUE(same(query.planarPoseAt(s), pose)) << "travel " << s;
        ASSERT_TRUE(same(query.planarPoseAt(s).composedAfter(X_WH0), X_WH0 * pose));
        BoundPoses bound;
        const int n = query.boundsAt(s, bound);
        PlanarBoundPoses planar;
        ASSERT_EQ(query.planarBoundsAt(s, planar, true), n);
        ASSERT_EQ(query.planarBoundsAt(s, planar, false), n - 1);
        for (int j = 1; j < n; ++j) {
          ASSERT_TRUE(
              same(planar[static_cast<std::size_t>(j - 1)], bound[static_cast<std::size_t>(j)]))
              << "bound pose " << j << " at travel " << s;
        }
        withBounds += n > 1;
      }
    }
    EXPECT_GT(withBounds, 100) << toString(shape.type());
  }
}

// The broad phase's box over a stretch of travel (PushQuery::positionBounds) holds the position
// planarPoseAt() gives at every travel in it, for both lookup methods and a refined level, and
// stays close to them: within the rows' offsets, not the whole push.
TEST(LookupFidelity, PositionBoundsHoldEveryPositionOfTheirStretch) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> startOf(0.0, 0.5);
  std::uniform_real_distribution<double> lengthOf(0.0, 0.02);
  for (const Shape& shape : shapes()) {
    const auto table = paperTable(shape, PressureDistribution::kCenter);
    RandomPushQueries queries(table, 31, 0.0, 0.3);
    int moving = 0;
    for (int i = 0; i < 1500; ++i) {
      const auto draw = queries.next();
      if (!draw) continue;
      for (const auto& [method, level] : {std::pair{PushLookupMethod::kBilinearBodyOffset, 0},
                                          std::pair{PushLookupMethod::kNearestHandOffset, 0},
                                          std::pair{PushLookupMethod::kBilinearBodyOffset, 1}}) {
        const PushQuery query = table->query(draw->X_HO, method, level);
        const double from = i % 7 == 0 ? 0.0 : startOf(rng);
        const double to = i % 11 == 0 ? 0.6 : from + lengthOf(rng);
        Aabb box;
        ASSERT_TRUE(query.positionBounds(from, to, box));
        Aabb seen;
        for (int k = 0; k <= 200; ++k) {
          const double t = from + (to - from) * k / 200.0;
          const Vec2 p = query.planarPoseAt(t).p;
          seen.extend(Aabb{p, p});
          ASSERT_TRUE(p.x() >= box.min.x() && p.x() <= box.max.x() && p.y() >= box.min.y() &&
                      p.y() <= box.max.y())
              << toString(shape.type()) << " travel " << t << " in [" << from << ", " << to
              << "], method " << static_cast<int>(method) << ", level " << level;
        }
        // Where the lookup is trusted, loose by little more than the rows' spread (kSpreadSteps
        // grid steps; the samples just outside the stretch and the turn's sagitta besides).
        if (query.doubtAt(to) == PushLookupDoubt::kNone && to > query.contactTravel()) {
          const double slack = 2.0 * 0.011;
          EXPECT_LE(box.max.x() - box.min.x(), seen.max.x() - seen.min.x() + slack)
              << from << " " << to << " box " << box.min.transpose() << " / " << box.max.transpose()
              << " seen " << seen.min.transpose() << " / " << seen.max.transpose();
          EXPECT_LE(box.max.y() - box.min.y(), seen.max.y() - seen.min.y() + slack);
        }
        moving += seen.max.x() - seen.min.x() > 1e-3;
      }
    }
    EXPECT_GT(moving, 200) << toString(shape.type());
  }
}

}  // namespace
}  // namespace clutterplan
