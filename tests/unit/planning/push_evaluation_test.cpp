// The push primitive's evaluation: a push of one object other than the target over a chosen
// distance, with clutter_grasp's validity rules. Predictions come from the engine directly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "box_and_can.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/planning/push_evaluator.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

// A box target at the bottom, a can above it; the hand may come from anywhere.
Scene table() { return testing::boxAndCan(); }

ActionOutcome push(const Scene& scene, double approachDeg, double offset, double distance,
                   const EvaluationRequest& request = {}) {
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  return evaluatePush(context, {0, approachDeg, offset, 1, distance}, PushPolicy{}, request);
}

const ObjectOutcome& outcomeOf(const ActionOutcome& e, const std::string& name,
                               PressureDistribution pressure) {
  for (const auto& o : e.action.predicted) {
    if (o.name == name && o.pressure == pressure) return o;
  }
  throw std::runtime_error("no outcome for " + name);
}

TEST(PushEvaluation, APushMovesTheObjectAlongTheApproachAndLeavesTheTarget) {
  EvaluationRequest request;
  request.predictNextState = true;
  const ActionOutcome e = push(table(), 0.0, 0.0, 0.10, request);
  ASSERT_TRUE(e.feasible) << e.reason;
  EXPECT_EQ(e.action.pushDistance, 0.10);
  for (const auto pressure : table().physics.pressure) {
    const ObjectOutcome& can = outcomeOf(e, "can", pressure);
    EXPECT_TRUE(can.moved);
    EXPECT_GT(can.final.x() - can.initial.x(), 0.05);
    EXPECT_FALSE(outcomeOf(e, "box", pressure).moved);
  }
  ASSERT_TRUE(e.next);
  EXPECT_FALSE(e.next->targetHeld);
  ASSERT_EQ(e.next->objects[1].size(), 2u);  // one outcome per distribution, committed to it
  EXPECT_EQ(e.next->objects[1][0].pressure, PressureDistribution::kCenter);
  EXPECT_EQ(e.next->objects[1][1].pressure, PressureDistribution::kPeriphery);
  ASSERT_EQ(e.next->objects[0].size(), 1u);
  EXPECT_FALSE(e.next->objects[0][0].pressure);
}

TEST(PushEvaluation, RejectionsSayWhy) {
  Scene walled = table();
  walled.obstacles.push_back({"wall", Box(Vec2(0.02, 0.30)), Pose2(0.45, 0.40, 0.0)});
  const ActionOutcome intoWall = push(walled, 0.0, 0.0, 0.15);
  EXPECT_EQ(intoWall.reasonCode, reason::kHandHitsObstacle);
  EXPECT_EQ(intoWall.reason, "hand hits 'wall' after 0.120 m");

  Scene mug = table();
  mug.objects.push_back({"mug", Circle(0.03), Pose2(0.42, 0.40, 0.0), false, {}, {}});
  const ActionOutcome intoMug = push(mug, 0.0, 0.0, 0.15);
  EXPECT_EQ(intoMug.reasonCode, reason::kPushedObjectCollides);
  EXPECT_THAT(intoMug.reason, HasSubstr("pushed object 'can' hits 'mug' after"));

  // Pushed into the target, the can hits it; pushed on, the hand reaches it.
  const ActionOutcome intoTarget = push(table(), 270.0, 0.0, 0.25);
  EXPECT_EQ(intoTarget.reasonCode, reason::kPushedObjectCollides);
  EXPECT_THAT(intoTarget.reason, HasSubstr("pushed object 'can' hits 'box' after"));
  const ActionOutcome reachesTarget = push(table(), 270.0, 0.0, 0.36);
  EXPECT_EQ(reachesTarget.reasonCode, reason::kTargetMoves) << reachesTarget.reason;

  const ActionOutcome miss = push(table(), 0.0, 0.2, 0.10);
  EXPECT_EQ(miss.reasonCode, reason::kObjectNotMoved);
  EXPECT_EQ(miss.reason, "the hand does not touch 'can' within 0.100 m");
}

// With a push clearance, what the push moves keeps it from what it did not start that close to:
// a mug 0.5 mm beyond where the can stops passes without one and is too close with 1 mm.
TEST(PushEvaluation, APushClearanceKeepsWhatItMovesThatFarFromTheRest) {
  EvaluationRequest predict;
  predict.predictNextState = true;
  const ActionOutcome free = push(table(), 0.0, 0.0, 0.10, predict);
  ASSERT_TRUE(free.feasible) << free.reason;
  double front = 0.0;
  for (const auto pressure : table().physics.pressure) {
    const ObjectOutcome& can = outcomeOf(free, "can", pressure);
    EXPECT_NEAR(can.final.y(), 0.40, 1e-3);  // straight on: the mug stays on its line
    front = std::max(front, can.final.x() + 0.03);
  }
  Scene mug = table();
  mug.objects.push_back(
      {"mug", Circle(0.015), Pose2(front + 0.0005 + 0.015, 0.40, 0.0), false, {}, {}});
  EXPECT_TRUE(push(mug, 0.0, 0.0, 0.10).feasible);
  EvaluationRequest clear;
  clear.pushClearance = 0.001;
  const ActionOutcome tooClose = push(mug, 0.0, 0.0, 0.10, clear);
  EXPECT_EQ(tooClose.reasonCode, reason::kPushedObjectCollides);
  EXPECT_THAT(tooClose.reason, HasSubstr("pushed object 'can' comes within 1.0 mm of 'mug'"));
}

// Objects that touch before the push are held to touching only: two small cans side by side,
// both between the fingers, pushed together by the palm stay as close as they were.
TEST(PushEvaluation, APushClearanceHoldsObjectsThatTouchBeforeThePushToTouchingOnly) {
  Scene pair = table();
  pair.objects[1].shape = Circle(0.02);
  pair.objects[1].X_WO = Pose2(0.30, 0.38, 0.0);
  pair.objects.push_back({"cup", Circle(0.02), Pose2(0.30, 0.42, 0.0), false, {}, {}});
  EvaluationRequest clear;
  clear.pushClearance = 0.001;
  clear.predictNextState = true;
  const ActionOutcome e = push(pair, 0.0, 0.02, 0.10, clear);
  ASSERT_TRUE(e.feasible) << e.reason;
  for (const auto pressure : pair.physics.pressure) {
    EXPECT_GT(outcomeOf(e, "can", pressure).final.x(), 0.35);
    EXPECT_GT(outcomeOf(e, "cup", pressure).final.x(), 0.35);
  }
  // Half the clearance apart before the push, they are held to touching too.
  pair.objects.back().X_WO = Pose2(0.30, 0.4205, 0.0);
  EXPECT_TRUE(push(pair, 0.0, 0.02, 0.10, clear).feasible);
}

TEST(PushEvaluation, CandidatesAreEveryOtherObjectTimesTheGridTimesTheDistances) {
  Scene scene = table();
  scene.objects.push_back({"mug", Circle(0.03), Pose2(0.50, 0.40, 0.0), false, {}, {}});
  ParameterSet values(pushParameters());
  ASSERT_FALSE(values.set("max_distance", 0.2));
  const auto distances = pushDistancesFrom(values);
  EXPECT_THAT(distances, ::testing::ElementsAre(0.05, 0.1, 0.15, 0.2));
  const auto candidates = pushCandidates(scene, distances);
  const std::size_t grid =
      scene.planner.approachDeg.values().size() * scene.planner.lateralOffset.values().size();
  ASSERT_EQ(candidates.size(), 2 * grid * distances.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    EXPECT_EQ(candidates[i].index, static_cast<int>(i));
    EXPECT_NE(candidates[i].object, scene.targetIndex());
  }
  EXPECT_EQ(candidates.front().object, 1u);
  EXPECT_EQ(candidates.back().object, 2u);
  ASSERT_FALSE(values.set("min_distance", 0.3));
  EXPECT_THROW(pushDistancesFrom(values), InvalidArgument);
}

TEST(PushEvaluation, APushOnTheTargetOrOfNoDistanceIsAProgrammingError) {
  const Scene scene = table();
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  EXPECT_THROW(evaluatePush(context, {0, 0.0, 0.0, 0, 0.1}, PushPolicy{}), InvalidArgument);
  EXPECT_THROW(evaluatePush(context, {0, 0.0, 0.0, 1, 0.0}, PushPolicy{}), InvalidArgument);
}

}  // namespace
}  // namespace clutterplan
