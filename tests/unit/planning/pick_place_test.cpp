// The pick_place primitive's evaluation: a grasp of an object other than the target through
// clutter, lifted and set down at the nearest free pose of the place region. Predictions come
// from the engine directly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "box_and_can.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/planning/hand_clearance.hpp"
#include "clutterplan/planning/pick_place_evaluator.hpp"
#include "clutterplan/scene/task_defaults.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

// A box target at the bottom, a can above it, a place region to the right.
Scene table() {
  Scene scene = testing::boxAndCan();
  scene.planner.task.placeRegion = WorldRect{Vec2(0.70, 0.10), Vec2(0.90, 0.40)};
  return scene;
}

// `backOff`: started this much farther back (ActionCandidate::backOff), so that the hand sweeps
// what lies between.
ActionOutcome pick(const Scene& scene, double approachDeg, double offset,
                   const EvaluationRequest& request = {}, double backOff = 0.0) {
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  return evaluatePickPlace(context, {0, approachDeg, offset, 1, 0.0, backOff}, PickPlacePolicy{},
                           request);
}

TEST(PickPlace, TheObjectIsSetDownInTheRegionWithEverySampleAndTheHandClear) {
  Scene scene = table();
  scene.planner.uncertaintySamples = 3;
  scene.objects[1].uncertainty = PoseUncertainty{0.003, 0.003, 0.03};
  EvaluationRequest request;
  request.predictNextState = true;
  const ActionOutcome e = pick(scene, 0.0, 0.0, request);
  ASSERT_TRUE(e.feasible) << e.reason;
  ASSERT_TRUE(e.action.X_WH_place);
  // Carried without turning in the hand.
  EXPECT_EQ(e.action.X_WH_place->yaw(), e.action.X_WH_end().yaw());
  ASSERT_TRUE(e.next);
  EXPECT_FALSE(e.next->targetHeld);
  const WorldRect region = *scene.planner.task.placeRegion;
  const PlanningContext after(scene, *e.next, std::make_shared<DirectPushModel>());
  // Every sample (the can is between the fingers at its start pose already: not pushed, so not
  // committed to a distribution) rests inside the region, clear of everything, and the hand
  // opened around them is clear too.
  ASSERT_EQ(e.next->objects[1].size(), 4u);
  for (std::size_t k = 0; k < e.next->objects[1].size(); ++k) {
    const auto& sample = e.next->objects[1][k];
    EXPECT_FALSE(sample.pressure.has_value());
    const RoundedConvex placed = after.objectOutline(1).placed(sample.X_WO);
    EXPECT_TRUE(region.contains(placed.bounds().min) && region.contains(placed.bounds().max))
        << "sample " << k;
  }
  EXPECT_GE(handClearance(after, *e.action.X_WH_place, 0.005, 1).distance, 0.005);
  // The nearest free position to where it was picked: the region's upper left corner.
  const Vec2 nominal = e.next->objects[1][0].X_WO.translation();
  EXPECT_LT(nominal.x(), 0.78);
  EXPECT_GT(nominal.y(), 0.31);
  // The target stays where it was.
  ASSERT_EQ(e.next->objects[0].size(), 1u);
  EXPECT_EQ(e.next->objects[0][0].X_WO.translation(), scene.objects[0].X_WO.translation());
  // placedPose takes a pose where the fingers close to where it is set down.
  for (const auto& o : e.action.predicted) {
    if (o.name != "can" || o.pressure != PressureDistribution::kCenter) continue;
    EXPECT_LT((e.action.placedPose(o.final).translation() - nominal).norm(), 1e-12);
  }
}

TEST(PickPlace, WithoutAFreePoseInTheRegionItIsRejected) {
  Scene scene = table();
  scene.obstacles.push_back({"crate", Box(Vec2(0.22, 0.20)), Pose2(0.80, 0.25, 0.0), {}});
  const ActionOutcome e = pick(scene, 0.0, 0.0);
  EXPECT_FALSE(e.feasible);
  EXPECT_EQ(e.reasonCode, reason::kNoPlacePose);
  EXPECT_THAT(e.reason, HasSubstr("no free pose for 'can' in the place region"));
  // A region too small for the can, even empty.
  Scene tiny = table();
  tiny.planner.task.placeRegion = WorldRect{Vec2(0.70, 0.10), Vec2(0.75, 0.15)};
  EXPECT_EQ(pick(tiny, 0.0, 0.0).reasonCode, reason::kNoPlacePose);
}

TEST(PickPlace, ThePickFollowsTheGraspRulesAndMayNotTouchTheTarget) {
  // Started from farther back, the hand sweeps what lies between it and the can.
  Scene behindTarget = table();
  behindTarget.objects[0].X_WO = Pose2(0.16, 0.40, 0.0);
  const ActionOutcome throughTarget = pick(behindTarget, 0.0, 0.0, {}, 0.20);
  EXPECT_EQ(throughTarget.reasonCode, reason::kTargetMoves) << throughTarget.reason;
  EXPECT_THAT(throughTarget.reason, HasSubstr("hand touches the target 'box'"));
  Scene walled = table();
  walled.obstacles.push_back({"wall", Box(Vec2(0.02, 0.30)), Pose2(0.16, 0.40, 0.0), {}});
  EXPECT_EQ(pick(walled, 0.0, 0.0, {}, 0.20).reasonCode, reason::kHandHitsObstacle);
  // A mug between: pushed ahead of the hand into the can.
  Scene crowded = table();
  crowded.objects.push_back({"mug", Circle(0.03), Pose2(0.18, 0.40, 0.0), false, {}, {}});
  const ActionOutcome intoCan = pick(crowded, 0.0, 0.0, {}, 0.20);
  EXPECT_EQ(intoCan.reasonCode, reason::kPushedObjectCollides) << intoCan.reason;
  EXPECT_THAT(intoCan.blockers, ::testing::ElementsAre(2u));
  // Without them, the same pick from farther back pushes the can into the hand.
  EXPECT_TRUE(pick(table(), 0.0, 0.0, {}, 0.20).feasible);
  // The target is not an object it picks.
  const Scene scene = table();
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  EXPECT_THROW(evaluatePickPlace(context, {0, 0.0, 0.0, 0, 0.0}, PickPlacePolicy{}),
               InvalidArgument);
}

TEST(PickPlace, TheDefaultRegionIsASquareBesideEverythingInTheScene) {
  Scene scene = table();
  scene.planner.task.placeRegion.reset();
  scene.planner.approachDeg = {60.0, 120.0, 10.0};  // the hand comes from −y: the left is −x
  const WorldRect region = placeRegionOf(scene);
  EXPECT_NEAR(region.max.x() - region.min.x(), 0.30, 1e-12);
  EXPECT_NEAR(region.max.y() - region.min.y(), 0.30, 1e-12);
  EXPECT_LT(region.max.x(), 0.30 - 0.06);  // left of the objects as the hand faces +y
  const Pose2 rest = defaultRestPose(scene);
  EXPECT_NEAR(rest.yawDegrees(), 90.0, 1e-9);
  EXPECT_FALSE(region.contains(rest.translation()));
}

TEST(PickPlace, TheCandidatesAreEveryOtherObjectAtEveryApproachAndOffset) {
  Scene scene = table();
  scene.planner.approachDeg = {0.0, 90.0, 90.0};
  scene.planner.lateralOffset = {-0.01, 0.01, 0.01};
  const auto candidates = pickCandidates(scene);
  ASSERT_EQ(candidates.size(), 2u * 3u);
  for (const auto& c : candidates) EXPECT_EQ(c.object, 1u);
}

}  // namespace
}  // namespace clutterplan
