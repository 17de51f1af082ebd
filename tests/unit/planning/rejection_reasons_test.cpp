// Each reason a grasp is rejected, the Fig. 6 rejections of the paper's Fig. 5 grasp, the travel
// a rejection names, and uncertainty rejecting a grasp that works without it. Predictions come
// from the engine directly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

constexpr GraspPolicy kClutter{true, true, 0.5, 5e-3};
constexpr GraspPolicy kPush{true, false, 0.5, 5e-3};
constexpr GraspPolicy kStatic{false, false, 0.5, 5e-3};

ActionOutcome evaluate(const Scene& scene, double approachDeg, double offset,
                       const GraspPolicy& policy) {
  PlanningContext context(scene, std::make_shared<DirectPushModel>());
  return evaluateGrasp(context, {0, approachDeg, offset}, policy);
}

Scene bundled(const std::string& name) {
  return loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / name);
}

// A 6 cm box target on an open table; the hand approaches along +x from the left.
Scene openTable() {
  Scene scene;
  scene.name = "table";
  scene.physics.pressure = {PressureDistribution::kCenter, PressureDistribution::kPeriphery};
  scene.objects.push_back({"box", Box(Vec2(0.06, 0.06)), Pose2(0.3, 0.3, 0.0), true, {}, {}});
  return scene;
}

TEST(GraspEvaluation, Fig5GraspMovesTheCanAndFig6RejectsIt) {
  const auto fig5 = evaluate(bundled("shelf.yaml"), 80, -0.02, kClutter);
  ASSERT_TRUE(fig5.feasible) << fig5.reason;
  bool canMoves = false;
  for (const auto& o : fig5.action.predicted) canMoves |= o.name == "can" && o.moved;
  EXPECT_TRUE(canMoves);

  const auto blocked = evaluate(bundled("shelf_fig6_object.yaml"), 80, -0.02, kClutter);
  EXPECT_FALSE(blocked.feasible);
  EXPECT_EQ(blocked.reasonCode, reason::kPushedObjectCollides);
  EXPECT_THAT(blocked.reason, HasSubstr("pushed object 'can' hits 'bowl'"));

  const auto wall = evaluate(bundled("shelf_fig6_wall.yaml"), 80, -0.02, kClutter);
  EXPECT_FALSE(wall.feasible);
  EXPECT_EQ(wall.reasonCode, reason::kPushedObjectCollides);
  EXPECT_THAT(wall.reason, HasSubstr("pushed object 'can' hits 'right_wall'"));
}

TEST(GraspEvaluation, FeasibleOnAnOpenTableForEveryPolicy) {
  const Scene scene = openTable();
  for (const auto& policy : {kClutter, kPush, kStatic}) {
    const auto e = evaluate(scene, 0, 0.0, policy);
    EXPECT_TRUE(e.feasible) << e.reason;
    // Backing up from the box's centre frees the hand once the palm clears the box's back face
    // (x = 0.27): the fingers already straddle the box and its centre is behind the fingertips,
    // so no push is needed (the paper's step 1 then step 2 with d = 0).
    EXPECT_NEAR(e.action.X_WH_start.x(), 0.27, 1e-4);
    EXPECT_NEAR(e.action.pushDistance, 0.0, 1e-3);
  }
}

TEST(GraspEvaluation, HandHitsObstacle) {
  Scene scene = openTable();
  // A post beside the box, in the path of the left finger (hand +y is world +y here).
  scene.obstacles.push_back({"post", Circle(0.01), Pose2(0.29, 0.355, 0.0)});
  const auto e = evaluate(scene, 0, 0.0, kClutter);
  EXPECT_EQ(e.reasonCode, reason::kHandHitsObstacle);
  EXPECT_THAT(e.reason, HasSubstr("hand hits 'post' after"));
}

TEST(GraspEvaluation, TargetNotGraspableWhenTooWideOrWithAPusher) {
  Scene wide = openTable();
  wide.objects[0].shape = Box(Vec2(0.06, 0.12));  // wider than the 9 cm opening
  EXPECT_EQ(evaluate(wide, 0, 0.0, kClutter).reasonCode, reason::kTargetNotGraspable);
  // static_grasp: centred, but the fingers would sweep into it.
  EXPECT_EQ(evaluate(wide, 0, 0.0, kStatic).reasonCode, reason::kTargetMoves);
  // Offset so that its centre is outside the opening.
  EXPECT_EQ(evaluate(openTable(), 0, 0.05, kStatic).reasonCode, reason::kTargetNotGraspable);
  Scene pusher = openTable();
  pusher.hand = Hand("custom", PusherGeometry{Circle(0.005)});
  const auto e = evaluate(pusher, 0, 0.0, kClutter);
  EXPECT_EQ(e.reasonCode, reason::kTargetNotGraspable);
  EXPECT_EQ(e.reason, "the hand is not a gripper");
}

TEST(GraspEvaluation, PushGraspMayNotTouchOthersButClutterGraspMay) {
  Scene scene = openTable();
  // A can where the right finger would be with the hand on the box: the hand backs up until the
  // finger clears it, then the finger pushes it on the way to the box.
  scene.objects.push_back({"can", Circle(0.02), Pose2(0.30, 0.235, 0.0), false, {}, {}});
  const auto push = evaluate(scene, 0, 0.0, kPush);
  EXPECT_EQ(push.reasonCode, reason::kTouchesOtherObject);
  EXPECT_THAT(push.reason, HasSubstr("hand touches 'can' after"));
  const auto clutter = evaluate(scene, 0, 0.0, kClutter);
  EXPECT_TRUE(clutter.feasible) << clutter.reason;
  bool canMoves = false;
  for (const auto& o : clutter.action.predicted) canMoves |= o.name == "can" && o.moved;
  EXPECT_TRUE(canMoves);
}

// The travel a rejection names is where the hand first touches what it names: swept a little
// less far from the start pose, no part overlaps it; a little farther, one does (checked on
// random cans and approaches, against the regions the library's own overlap test compares).
TEST(GraspEvaluation, TheNamedTravelIsTheHandsFirstTouch) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> lateral(-0.12, 0.12);
  std::uniform_real_distribution<double> ahead(0.05, 0.22);
  std::uniform_real_distribution<double> radius(0.01, 0.04);
  std::uniform_real_distribution<double> approach(-30.0, 30.0);
  int named = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Scene scene = openTable();
    const double deg = approach(rng);
    const Pose2 X_WT = scene.objects[0].X_WO;
    const double yaw = degToRad(deg);
    const Vec2 along(std::cos(yaw), std::sin(yaw));
    const Vec2 across(-along.y(), along.x());
    const Vec2 at = X_WT.translation() - ahead(rng) * along + lateral(rng) * across;
    scene.objects.push_back(
        {"can", Circle(radius(rng)), Pose2(at.x(), at.y(), 0.0), false, {}, {}});
    const auto e = evaluate(scene, deg, 0.0, kPush);
    if (e.reasonCode != reason::kTouchesOtherObject) continue;
    const std::string prefix = "hand touches 'can' after ";
    ASSERT_EQ(e.reason.rfind(prefix, 0), 0u) << e.reason;
    const double travel = std::stod(e.reason.substr(prefix.size()));
    const RoundedConvex can =
        RoundedConvex::fromShape(scene.objects[1].shape, scene.objects[1].X_WO);
    auto touchesBy = [&](double s) {
      for (const HandPart& part : scene.hand.parts()) {
        const RoundedConvex placed =
            RoundedConvex::fromShape(part.placed.shape, e.action.X_WH_start * part.placed.X_PS);
        if (overlapsDeeperThan(RoundedConvex::swept(placed, std::max(0.0, s) * along), can,
                               kContactTolerance)) {
          return true;
        }
      }
      return false;
    };
    // The sentence rounds to the millimetre.
    EXPECT_FALSE(touchesBy(travel - 1.5e-3)) << "trial " << trial << ": " << e.reason;
    EXPECT_TRUE(touchesBy(travel + 1.5e-3)) << "trial " << trial << ": " << e.reason;
    ++named;
  }
  EXPECT_GT(named, 50);
}

TEST(GraspEvaluation, StaticGraspMayNotMoveTheTarget) {
  Scene scene = openTable();
  // 12 cm deep: with the palm against its back face its centre is still ahead of the 5 cm
  // fingertips, so only pushing it would make it graspable.
  scene.objects[0].shape = Box(Vec2(0.12, 0.06));
  const auto e = evaluate(scene, 0, 0.0, kStatic);
  EXPECT_EQ(e.reasonCode, reason::kTargetMoves);
}

TEST(GraspEvaluation, PushedObjectCollidesWithAnother) {
  Scene scene = openTable();
  scene.objects.push_back({"can", Circle(0.02), Pose2(0.30, 0.235, 0.0), false, {}, {}});
  scene.objects.push_back({"jar", Circle(0.02), Pose2(0.345, 0.235, 0.0), false, {}, {}});
  const auto e = evaluate(scene, 0, 0.0, kClutter);
  EXPECT_EQ(e.reasonCode, reason::kPushedObjectCollides);
  EXPECT_THAT(e.reason, HasSubstr("pushed object 'can' hits 'jar'"));
}

TEST(GraspEvaluation, HandBlockedByAnObjectBetweenTheFingers) {
  Scene scene = openTable();
  scene.objects[0].shape = Box(Vec2(0.04, 0.04));
  // A small can beside the target, inside the opening: the fingers close on both.
  scene.objects.push_back({"pill", Circle(0.008), Pose2(0.31, 0.335, 0.0), false, {}, {}});
  const auto e = evaluate(scene, 0, 0.0, kClutter);
  EXPECT_EQ(e.reasonCode, reason::kHandBlocked);
  EXPECT_THAT(e.reason, HasSubstr("'pill' ends between the fingers with the target"));
}

TEST(GraspEvaluation, NoStartPoseWhenBoxedIn) {
  Scene scene = openTable();
  scene.obstacles.push_back({"cage", Box(Vec2(2.0, 2.0)), Pose2(-0.75, 0.3, 0.0)});  // behind
  const auto e = evaluate(scene, 0, 0.0, kClutter);
  EXPECT_EQ(e.reasonCode, reason::kNoStartPose);
}

TEST(GraspEvaluation, UncertaintyRejectsAGraspThatWorksWithoutIt) {
  Scene scene = openTable();
  // A can 5 mm clear of the right finger's path: the nominal grasp never touches it, but some
  // of its samples stand where the finger passes.
  scene.objects.push_back({"can", Circle(0.02), Pose2(0.30, 0.215, 0.0), false, {}, {}});
  const auto nominal = evaluate(scene, 0, 0.0, kPush);
  ASSERT_TRUE(nominal.feasible) << nominal.reason;
  scene.objects[1].uncertainty = PoseUncertainty{0.01, 0.01, 0.1};
  scene.planner.uncertaintySamples = 10;
  const auto uncertain = evaluate(scene, 0, 0.0, kPush);
  EXPECT_FALSE(uncertain.feasible);
  EXPECT_EQ(uncertain.reasonCode, reason::kTouchesOtherObject);
  EXPECT_THAT(uncertain.reason, HasSubstr(", sample "));
}

TEST(GraspEvaluation, UncertaintySamplesAreSeededAndIndependentOfOtherObjects) {
  Scene scene = openTable();
  scene.objects[0].uncertainty = PoseUncertainty{0.01, 0.01, 0.1};
  scene.planner.uncertaintySamples = 5;
  PlanningContext a(scene, std::make_shared<DirectPushModel>());
  scene.objects.push_back(
      {"far", Circle(0.02), Pose2(1.0, 1.0, 0.0), false, PoseUncertainty{0.01, 0.01, 0.1}, {}});
  PlanningContext b(scene, std::make_shared<DirectPushModel>());
  ASSERT_EQ(a.samplesOf(0).size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(a.samplesOf(0)[k].x(), b.samplesOf(0)[k].x());
    EXPECT_EQ(a.samplesOf(0)[k].yaw(), b.samplesOf(0)[k].yaw());
  }
  EXPECT_NE(a.samplesOf(0)[1].x(), a.samplesOf(0)[0].x());
}

}  // namespace
}  // namespace clutterplan
