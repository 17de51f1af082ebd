// The push table: contact region geometry, lookup against direct simulation, keys, determinism.
// Coarse grids and short pushes keep this fast; the paper's grid is in bench_pushdb.
#include "clutterplan/pushdb/push_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/core/error.hpp"
#include "pushdb/table_format.hpp"

namespace clutterplan {
namespace {

// A stored sample is the engine's rounded to the table's quantisation steps (docs/pushdb.md).
constexpr double kStoredPosition = 0.5 * pushdb_detail::kPositionQuantum + 1e-9;
constexpr double kStoredYaw = 0.5 * pushdb_detail::kYawQuantum + 1e-9;

PushTableInputs coarseInputs(Shape shape = Box(Vec2(0.06, 0.09)),
                             PressureDistribution pressure = PressureDistribution::kCenter) {
  PushTableInputs in;
  in.hand = Hand::pr2();
  in.object = std::move(shape);
  in.pressure = pressure;
  in.friction = 0.6;
  in.grid.yStep = 0.01;
  in.grid.yawStep = degToRad(30.0);
  in.grid.distance = 0.15;
  in.grid.sampleSpacing = 0.002;
  in.grid.simulationStep = 0.001;
  return in;
}

PushOptions optionsOf(const PushGridSpec& grid, double distance) {
  PushOptions o;
  o.distance = distance;
  o.step = grid.simulationStep;
  o.sampleSpacing = grid.sampleSpacing;
  return o;
}

double minHandDistance(const Hand& hand, const Shape& object, const Pose2& X_HO) {
  double d = std::numeric_limits<double>::infinity();
  for (const HandPart& part : hand.parts()) {
    d = std::min(d, signedDistance(part.placed.shape, part.placed.X_PS, object, X_HO));
  }
  return d;
}

// ---------------------------------------------------------------------------------------------

TEST(ContactRegion, SimpleCasesOfTheGripper) {
  const Hand hand = Hand::pr2();  // fingers 5 cm long, inner faces at ±4.5 cm, outer at ±6 cm
  const Shape box = Box(Vec2(0.06, 0.04));
  // Between the fingers: the box's rear face touches the palm.
  auto iv = pushContactInterval(hand, box, 0.0, 0.0);
  ASSERT_TRUE(iv);
  EXPECT_NEAR(iv->contact, 0.03, 1e-12);
  EXPECT_NEAR(iv->rear, -0.03 - 0.03, 1e-12);  // its front face at the palm's back
  // Overlapping the left finger in y: touches the fingertip.
  iv = pushContactInterval(hand, box, 0.05, 0.0);
  ASSERT_TRUE(iv);
  EXPECT_NEAR(iv->contact, 0.05 + 0.03, 1e-12);
  // Beyond the hand's outer edge: never touched.
  EXPECT_FALSE(pushContactInterval(hand, box, 0.06 + 0.02 + 1e-6, 0.0));
  // Beside the outer finger corner, 1 cm off its edge: a disc of 2 cm touches the corner.
  iv = pushContactInterval(hand, Circle(0.02), 0.06 + 0.01, 0.0);
  ASSERT_TRUE(iv);
  EXPECT_NEAR(iv->contact, 0.05 + std::sqrt(0.02 * 0.02 - 0.01 * 0.01), 1e-12);
}

TEST(ContactRegion, AgreesWithSignedDistanceForGeneralShapes) {
  const Hand hand = Hand::pr2();
  const std::vector<Shape> shapes = {
      Box(Vec2(0.06, 0.09)), Circle(0.033),
      ConvexPolygon({Vec2(-0.03, -0.035), Vec2(0.045, 0.0), Vec2(-0.03, 0.035)}),
      ConvexPolygon({Vec2(-0.02, -0.03), Vec2(0.03, -0.02), Vec2(0.04, 0.01), Vec2(0.0, 0.04),
                     Vec2(-0.03, 0.01)})};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uy(-0.1, 0.1);
  std::uniform_real_distribution<double> uyaw(-kPi, kPi);
  for (const Shape& shape : shapes) {
    int touched = 0;
    for (int i = 0; i < 200; ++i) {
      const double y = uy(rng);
      const double yaw = uyaw(rng);
      const auto iv = pushContactInterval(hand, shape, y, yaw);
      if (!iv) {
        // Never touched: far ahead and far behind alike, the swept hand misses it.
        EXPECT_FALSE(sweptOverlaps(hand.parts()[0].placed.shape, hand.parts()[0].placed.X_PS,
                                   Vec2(1.0, 0.0), shape, Pose2(0.3, y, yaw)));
        continue;
      }
      ++touched;
      EXPECT_NEAR(minHandDistance(hand, shape, Pose2(iv->contact, y, yaw)), 0.0, 1e-6)
          << "y=" << y << " yaw=" << yaw;
      EXPECT_GT(minHandDistance(hand, shape, Pose2(iv->contact + 1e-4, y, yaw)), 0.0);
      EXPECT_LT(minHandDistance(hand, shape, Pose2(iv->contact - 1e-4, y, yaw)), 0.0);
      EXPECT_NEAR(minHandDistance(hand, shape, Pose2(iv->rear, y, yaw)), 0.0, 1e-6);
    }
    EXPECT_GT(touched, 100);
  }
}

// ---------------------------------------------------------------------------------------------

TEST(PushGridSpec, ValidatesAndRoundsTheYawStep) {
  PushGridSpec g;
  EXPECT_NO_THROW(g.validate());
  EXPECT_EQ(g.yawCount(), 36);
  g.yawStep = degToRad(7.0);
  EXPECT_EQ(g.yawCount(), 51);
  EXPECT_NEAR(g.effectiveYawStep() * g.yawCount(), 2 * kPi, 1e-12);
  g = PushGridSpec{};
  g.yStep = -1;
  EXPECT_THROW(g.validate(), InvalidArgument);
  g = PushGridSpec{};
  g.distance = 0.5005;
  g.sampleSpacing = 0.002;
  EXPECT_THROW(g.validate(), InvalidArgument);
  g = PushGridSpec{};
  g.simulationStep = 0.002;
  EXPECT_THROW(g.validate(), InvalidArgument);
}

TEST(PushTableKey, EveryContentInputChangesTheKey) {
  const PushTableInputs base = coarseInputs();
  const PushTableKey k0 = pushTableKey(base);
  EXPECT_EQ(k0, pushTableKey(base));
  EXPECT_EQ(k0.hex().size(), 32u);

  auto changed = [&](auto edit) {
    PushTableInputs in = base;
    edit(in);
    return pushTableKey(in);
  };
  EXPECT_NE(k0, changed([](auto& in) { in.friction = 0.61; }));
  EXPECT_NE(k0, changed([](auto& in) { in.object = Box(Vec2(0.06, 0.091)); }));
  EXPECT_NE(k0, changed([](auto& in) { in.object = Circle(0.045); }));
  EXPECT_NE(k0, changed([](auto& in) { in.pressure = PressureDistribution::kPeriphery; }));
  EXPECT_NE(k0, changed([](auto& in) { in.grid.yStep = 0.005; }));
  EXPECT_NE(k0, changed([](auto& in) { in.grid.yawStep = degToRad(10); }));
  EXPECT_NE(k0, changed([](auto& in) { in.grid.distance = 0.2; }));
  EXPECT_NE(k0, changed([](auto& in) { in.grid.sampleSpacing = 0.001; }));
  EXPECT_NE(k0, changed([](auto& in) { in.grid.simulationStep = 0.0005; }));
  EXPECT_NE(k0, changed([](auto& in) {
              GripperGeometry g;
              g.opening = 0.08;
              in.hand = Hand("pr2", g);
            }));
  EXPECT_NE(k0, changed([](auto& in) { in.hand = Hand("pusher", PusherGeometry{}); }));
  // Only geometry counts: the same gripper under another name shares the table.
  EXPECT_EQ(k0, changed([](auto& in) { in.hand = Hand("my_gripper", *Hand::pr2().gripper()); }));
  // A yaw step that rounds to the same grid is the same grid.
  EXPECT_EQ(k0, changed([](auto& in) { in.grid.yawStep = degToRad(30.0) + 1e-9; }));
}

// ---------------------------------------------------------------------------------------------

class PushTableLookup : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { table_ = PushTable::build(coarseInputs()); }
  static void TearDownTestSuite() { table_.reset(); }
  static std::shared_ptr<const PushTable> table_;
};
std::shared_ptr<const PushTable> PushTableLookup::table_;

TEST_F(PushTableLookup, EqualsDirectSimulationOnGridPoses) {
  const PushTable& t = *table_;
  const PushTableInputs& in = t.inputs();
  PushSimulator simulator(in.hand, in.object, in.pressure, in.friction);
  int rows = 0;
  for (int j = 0; j < t.yCount(); ++j) {
    for (int k = 0; k < t.yawCount(); ++k) {
      const auto G = t.contactPose(j, k);
      if (!G) continue;
      ++rows;
      const PushResult direct = simulator.push(*G, optionsOf(in.grid, in.grid.distance));
      const auto looked = t.trajectory(*G, in.grid.distance);
      ASSERT_EQ(looked.size(), direct.trajectory.size());
      for (std::size_t i = 0; i < looked.size(); ++i) {
        EXPECT_NEAR(looked[i].travel, direct.trajectory[i].travel, 1e-12);
        const Pose2& a = looked[i].X_H0O;
        const Pose2& b = direct.trajectory[i].X_H0O;
        ASSERT_NEAR(a.x(), b.x(), kStoredPosition) << "row " << j << "," << k << " sample " << i;
        ASSERT_NEAR(a.y(), b.y(), kStoredPosition);
        ASSERT_NEAR(wrapAngle(a.yaw() - b.yaw()), 0.0, kStoredYaw);
      }
      // A shorter push is a prefix; its graspable travel is the simulation's.
      const double d = 0.1;
      const PushResult shorter = simulator.push(*G, optionsOf(in.grid, d));
      const PushPrediction p = t.predict(*G, d);
      EXPECT_EQ(p.outcome, PushOutcome::kPushed);
      EXPECT_NEAR(p.contactTravel, 0.0, 1e-12);
      EXPECT_NEAR((p.X_H0O.translation() - shorter.finalPose().translation()).norm(), 0.0,
                  std::sqrt(2.0) * kStoredPosition);
      EXPECT_NEAR(wrapAngle(p.X_H0O.yaw() - shorter.finalPose().yaw()), 0.0, kStoredYaw);
      ASSERT_EQ(p.graspableTravel.has_value(), shorter.graspableTravel.has_value())
          << "row " << j << "," << k;
      // The lookup's graspable travel is where its own (sampled) pose crosses the fingertip
      // line, interpolated between stored samples: within a sample spacing of the engine's,
      // which interpolates within its integration step.
      if (p.graspableTravel) {
        EXPECT_NEAR(*p.graspableTravel, *shorter.graspableTravel, in.grid.sampleSpacing + 1e-9);
      }
    }
  }
  EXPECT_GT(rows, 50);
  EXPECT_EQ(static_cast<std::size_t>(rows), t.rowsInContact());
}

TEST_F(PushTableLookup, FreeTravelOverlapAndMisses) {
  const PushTable& t = *table_;
  const auto G = t.contactPose(t.yCount() / 2, 0);  // y = 0, yaw 0: between the fingers
  ASSERT_TRUE(G);
  const Pose2 ahead(G->x() + 0.04, G->y(), G->yaw());
  // Before contact the object stays put.
  PushPrediction p = t.predict(ahead, 0.03);
  EXPECT_EQ(p.outcome, PushOutcome::kUntouched);
  EXPECT_NEAR(p.contactTravel, 0.04, 1e-12);
  EXPECT_EQ(p.X_H0O.x(), ahead.x());
  // After it, the stored trajectory shifted by the free travel.
  p = t.predict(ahead, 0.04 + 0.05);
  EXPECT_EQ(p.outcome, PushOutcome::kPushed);
  const PushPrediction fromContact = t.predict(*G, 0.05);
  EXPECT_NEAR(p.X_H0O.x(), fromContact.X_H0O.x() + 0.04, 1e-12);
  EXPECT_NEAR(p.X_H0O.y(), fromContact.X_H0O.y(), 1e-12);
  // Graspable from free travel: the COM crosses the fingertip line before the palm touches it.
  const Pose2 far(0.19, 0.0, kPi / 2);  // 6 cm wide across the fingers: fits between them
  p = t.predict(far, 0.15);
  EXPECT_NEAR(p.contactTravel, 0.19 - 0.045, 1e-12);
  ASSERT_TRUE(p.graspableTravel);
  EXPECT_NEAR(*p.graspableTravel, 0.19 - 0.05, 1e-12);
  // Inside the hand, beside it, behind it, too long.
  EXPECT_EQ(t.predict(Pose2(G->x() - 0.01, 0.0, 0.0), 0.1).outcome, PushOutcome::kOverlapping);
  EXPECT_EQ(t.predict(Pose2(0.1, 0.3, 0.0), 0.1).outcome, PushOutcome::kUntouched);
  EXPECT_EQ(t.predict(Pose2(0.1, 0.3, 0.0), 0.1).X_H0O.x(), 0.1);
  EXPECT_EQ(t.predict(Pose2(-0.2, 0.0, 0.0), 0.1).outcome, PushOutcome::kUntouched);
  EXPECT_EQ(t.predict(*G, t.inputs().grid.distance + 0.01).outcome, PushOutcome::kBeyondTable);
  EXPECT_THROW(t.predict(*G, -1.0), InvalidArgument);
}

// Off-grid error for this coarse grid (10 mm / 30°, 0.15 m push, 0.12 m queries): docs/pushdb.md
// states the measured figures (median 4.2 mm, p95 23 mm, yaw median 7°) and these bounds; the
// paper grid's figures are measured by bench_pushdb --errors.
TEST_F(PushTableLookup, OffGridErrorWithinTheDocumentedBound) {
  const PushTable& t = *table_;
  const PushTableInputs& in = t.inputs();
  PushSimulator simulator(in.hand, in.object, in.pressure, in.friction);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uy(t.y(0), t.y(t.yCount() - 1));
  std::uniform_real_distribution<double> uyaw(-kPi, kPi);
  std::uniform_real_distribution<double> uahead(0.0, 0.03);
  std::vector<double> pos;
  std::vector<double> yaw;
  while (pos.size() < 100) {
    const double y = uy(rng);
    const double a = uyaw(rng);
    const auto xc = t.contactX(y, a);
    if (!xc) continue;
    const Pose2 X(*xc + uahead(rng), y, a);
    const double d = 0.12;
    const Pose2 truth = simulator.push(X, optionsOf(in.grid, d)).finalPose();
    const Pose2 predicted = t.predict(X, d).X_H0O;
    pos.push_back((predicted.translation() - truth.translation()).norm());
    yaw.push_back(std::abs(wrapAngle(predicted.yaw() - truth.yaw())));
  }
  std::sort(pos.begin(), pos.end());
  std::sort(yaw.begin(), yaw.end());
  EXPECT_LT(pos[50], 0.008);
  EXPECT_LT(pos[95], 0.050);
  EXPECT_LT(yaw[50], degToRad(12.0));
}

TEST(PushTableBuild, SameBytesForOneAndTwoThreads) {
  const PushTableInputs in = coarseInputs(Circle(0.033), PressureDistribution::kPeriphery);
  const auto one = PushTable::build(in, {1, {}});
  const auto two = PushTable::build(in, {2, {}});
  ASSERT_EQ(one->bytes().size(), two->bytes().size());
  EXPECT_TRUE(std::equal(one->bytes().begin(), one->bytes().end(), two->bytes().begin()));
}

TEST(PushTableBuild, ReportsProgressUpToTheRowCount) {
  std::size_t last = 0;
  std::size_t total = 0;
  bool monotonic = true;
  PushBuildOptions options;
  options.threads = 2;
  options.progress = [&](std::size_t done, std::size_t all) {
    monotonic = monotonic && done > last;
    last = done;
    total = all;
  };
  const auto table = PushTable::build(coarseInputs(Circle(0.03)), options);
  EXPECT_TRUE(monotonic);
  EXPECT_EQ(last, total);
  EXPECT_EQ(total, static_cast<std::size_t>(table->yCount() * table->yawCount()));
}

TEST(PushTableBuild, RejectsInvalidInputs) {
  PushTableInputs in = coarseInputs();
  in.friction = -0.1;
  EXPECT_THROW(PushTable::build(in), InvalidArgument);
  in = coarseInputs();
  EXPECT_THROW(PushTable::build(in, {0, {}}), InvalidArgument);
}

TEST(PushTableBuild, WorksForAPusherAndAPolygon) {
  PushTableInputs in =
      coarseInputs(ConvexPolygon({Vec2(-0.03, -0.035), Vec2(0.045, 0.0), Vec2(-0.03, 0.035)}));
  in.hand = Hand("pusher", PusherGeometry{Circle(0.01)});
  const auto table = PushTable::build(in);
  EXPECT_GT(table->rowsInContact(), 0u);
  PushSimulator simulator(in.hand, in.object, in.pressure, in.friction);
  const auto G = table->contactPose(table->yCount() / 2, 1);
  ASSERT_TRUE(G);
  const Pose2 truth = simulator.push(*G, optionsOf(in.grid, 0.1)).finalPose();
  const Pose2 looked = table->predict(*G, 0.1).X_H0O;
  EXPECT_NEAR((looked.translation() - truth.translation()).norm(), 0.0,
              std::sqrt(2.0) * kStoredPosition);
  EXPECT_FALSE(table->predict(*G, 0.1).graspableTravel);  // a pusher never grasps
}

}  // namespace
}  // namespace clutterplan
