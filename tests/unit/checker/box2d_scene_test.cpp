// Whole scenes in Box2D: contacts that the quasi-static prediction reports as collisions happen,
// planned grasps replay as grasps, and a replay is deterministic.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>

#include "box2d_checker.hpp"
#include "box2d_replay.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/planning/grasp_check.hpp"
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/planner.hpp"
#include "test_paths.hpp"

namespace clutterplan::box2d {
namespace {

Scene loadScene(const std::string& file) {
  return loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / file);
}

// A box pushed by a point pusher straight into a wall 12.5 cm ahead of it.
Scene boxBeforeAWall() {
  Scene scene;
  scene.name = "wall";
  scene.hand = Hand("point", PusherGeometry{Circle(0.005)});
  scene.physics.pressure = {PressureDistribution::kUniform};
  scene.objects.push_back({"box", Box(Vec2(0.05, 0.05)), Pose2(0.10, 0.0, 0.0), true, std::nullopt, std::nullopt});
  scene.obstacles.push_back({"wall", Box(Vec2(0.02, 0.3)), Pose2(0.26, 0.0, 0.0)});
  return scene;
}

TEST(Box2dScene, ObjectDrivenIntoAWallTouchesItWhereTheEnginePredictsTheCollision) {
  const Scene scene = boxBeforeAWall();
  ScenePushRequest request;
  request.distance = 0.2;  // the box meets the wall after 0.195 m
  const ScenePushPrediction predicted = predictScenePush(scene, request, DirectPushModel());
  ASSERT_EQ(predicted.collisions.size(), 1u);
  EXPECT_EQ(predicted.collisions[0].a, "box");
  EXPECT_EQ(predicted.collisions[0].b, "wall");

  Box2dChecker checker;
  const ScenePushPrediction replayed =
      replayScenePush(checker, ParameterSet(checker.parameters()), scene, request);
  ASSERT_EQ(replayed.collisions.size(), 1u);
  EXPECT_EQ(replayed.collisions[0].a, "box");
  EXPECT_EQ(replayed.collisions[0].b, "wall");
  // The pusher (radius 5 mm) touches the box after 0.07 m, its front face then reaches the wall
  // after 0.125 m more. The prediction reports the first 1 mm sample with overlap; Box2D's skins
  // make the bodies touch a fraction of a millimetre early.
  EXPECT_NEAR(predicted.collisions[0].travel, 0.1955, 1e-3);
  EXPECT_NEAR(replayed.collisions[0].travel, 0.195, 5e-4);
  // The wall stops the box; the isolated prediction pushes it 5 mm into the wall.
  EXPECT_NEAR(predicted.objects.at(0).trajectory_W.back().X_H0O.x(), 0.230, 1e-3);
  EXPECT_LT(replayed.objects.at(0).trajectory_W.back().X_H0O.x(), 0.229);
}

TEST(Box2dScene, TheFootprintIsReplayedAsGivenNotAsPlanned) {
  // Planned as the 5 cm box, given as a box 4 cm longer along the push: the given one meets the
  // wall 4 cm of hand travel earlier (scenes give such pairs for polygons the planner simplifies).
  Scene scene = boxBeforeAWall();
  scene.objects[0].givenShape = Shape(Box(Vec2(0.09, 0.05)));
  ScenePushRequest request;
  request.distance = 0.2;
  Box2dChecker checker;
  const ScenePushPrediction replayed =
      replayScenePush(checker, ParameterSet(checker.parameters()), scene, request);
  ASSERT_EQ(replayed.collisions.size(), 1u);
  // The pusher meets the longer box 2 cm earlier and the wall 2 cm earlier again.
  EXPECT_NEAR(replayed.collisions[0].travel, 0.195 - 0.04, 1e-3);
}

TEST(Box2dScene, ReplayIsDeterministic) {
  const Scene scene = loadScene("table_six.yaml");
  ReplayRequest request;
  request.X_WH0 = Pose2(0.20, -0.05, degToRad(90));
  request.distance = 0.25;
  request.pressure = PressureDistribution::kPeriphery;
  request.closeFingers = true;
  const ReplayResult a = replayInBox2d(scene, request);
  const ReplayResult b = replayInBox2d(scene, request);
  ASSERT_EQ(a.trajectories_W.size(), b.trajectories_W.size());
  for (std::size_t i = 0; i < a.trajectories_W.size(); ++i) {
    ASSERT_EQ(a.trajectories_W[i].size(), b.trajectories_W[i].size());
    for (std::size_t k = 0; k < a.trajectories_W[i].size(); ++k) {
      EXPECT_EQ(a.trajectories_W[i][k].X_H0O.x(), b.trajectories_W[i][k].X_H0O.x());
      EXPECT_EQ(a.trajectories_W[i][k].X_H0O.y(), b.trajectories_W[i][k].X_H0O.y());
      EXPECT_EQ(a.trajectories_W[i][k].X_H0O.yaw(), b.trajectories_W[i][k].X_H0O.yaw());
    }
  }
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.contacts.size(), b.contacts.size());
  EXPECT_EQ(a.handTouched, b.handTouched);
}

PlannedAction toCheck(const ActionOutcome& evaluation) { return evaluation.action; }

PlanResult planShelf(const Scene& scene, bool all) {
  const PolicyGraspPrimitive clutter(PrimitiveInfo{
      "clutter_grasp", "test", {.movesTarget = true, .movesOthers = true, .graspsTarget = true}});
  PlanningContext context(scene, std::make_shared<DirectPushModel>());
  PlanRequest request;
  request.evaluateAll = all;
  request.seed = scene.planner.seed;
  return runPlanner(clutter, context, request);
}

TEST(Box2dScene, ShelfPlanReplaysAsASuccessfulGraspThatAgrees) {
  const Scene scene = loadScene("shelf.yaml");
  const PlanResult result = planShelf(scene, false);
  ASSERT_NE(result.plan(), nullptr);
  Box2dChecker checker;
  const GraspCheck check = checkGrasp(checker, ParameterSet(checker.parameters()), scene, toCheck(*result.plan()));
  ASSERT_EQ(check.pressures.size(), scene.physics.pressure.size());
  for (const auto& pressure : check.pressures) {
    SCOPED_TRACE(toString(pressure.pressure));
    EXPECT_TRUE(pressure.targetGrasped);
    EXPECT_TRUE(pressure.contacts.empty());
    for (const auto& why : pressure.disagreements) ADD_FAILURE() << why;
    for (const auto& object : pressure.objects) {
      EXPECT_LT(object.positionError, 5e-3) << object.name;
    }
  }
  EXPECT_TRUE(check.targetGrasped());
  EXPECT_TRUE(check.agrees());
}

TEST(Box2dScene, AMeshOutlineOf1024VerticesIsPlannedEnclosedAndReplaysAsAGrasp) {
  // An 80 × 60 mm oval target outlined by 1024 vertices beside a box: the planner takes at most
  // 64, so it plans the enclosing simplification; Box2D replays the 1024.
  std::string points;
  for (int i = 0; i < 1024; ++i) {
    points += fmt::format("{}[{:.9f}, {:.9f}]", i ? ", " : "", 0.04 * std::cos(2 * kPi * i / 1024),
                          0.03 * std::sin(2 * kPi * i / 1024));
  }
  const auto loaded = loadSceneString(
      "name: oval\nobjects:\n  - {name: oval, shape: {type: polygon, points: [" + points +
          "]}, pose: [0.3, 0.25, 0], target: true}\n"
          "  - {name: box, shape: {type: box, size: [0.06, 0.09]}, pose: [0.3, 0.37, 0]}\n"
          "planner: {approach_deg: {from: 0, to: 0, step: 10}, "
          "lateral_offset: {from: 0, to: 0, step: 0.01}}\n",
      "oval.yaml");
  ASSERT_TRUE(loaded.scene) << loaded.diagnostics.format();
  const Scene& scene = *loaded.scene;
  ASSERT_TRUE(scene.objects[0].givenShape);
  EXPECT_LE(scene.objects[0].shape.vertices().size(), 64u);
  const PlanResult result = planShelf(scene, false);
  ASSERT_NE(result.plan(), nullptr);
  Box2dChecker checker;
  const GraspCheck check =
      checkGrasp(checker, ParameterSet(checker.parameters()), scene, toCheck(*result.plan()));
  EXPECT_TRUE(check.targetGrasped());
  EXPECT_TRUE(check.agrees());
  for (const auto& pressure : check.pressures) {
    for (const auto& why : pressure.disagreements) ADD_FAILURE() << why;
  }
}

// The paper's Fig. 5 grasp moves the can into the bowl in the Fig. 6 scene; the planner rejects
// it for that predicted collision, and Box2D shows the contact.
TEST(Box2dScene, GraspThePlannerRejectsForACollisionTouchesInBox2d) {
  const Scene scene = loadScene("shelf_fig6_object.yaml");
  const PolicyGraspPrimitive clutter(PrimitiveInfo{
      "clutter_grasp", "test", {.movesTarget = true, .movesOthers = true, .graspsTarget = true}});
  PlanningContext context(scene, std::make_shared<DirectPushModel>());
  ActionCandidate fig5{0, 80.0, -0.02};
  const ActionOutcome evaluation = clutter.evaluate(context, fig5, {});
  ASSERT_FALSE(evaluation.feasible);
  ASSERT_EQ(evaluation.reasonCode, reason::kPushedObjectCollides);
  Box2dChecker checker;
  PlannedAction grasp = toCheck(evaluation);
  if (grasp.pushDistance <= 0.0) grasp.pushDistance = 0.2;
  const GraspCheck check = checkGrasp(checker, ParameterSet(checker.parameters()), scene, grasp);
  bool canTouchedBowl = false;
  for (const auto& pressure : check.pressures) {
    for (const auto& c : pressure.contacts) canTouchedBowl |= (c.a == "can" && c.b == "bowl") || (c.a == "bowl" && c.b == "can");
  }
  EXPECT_TRUE(canTouchedBowl);
  EXPECT_FALSE(check.agrees());
}

TEST(Box2dScene, TargetOutsideTheFingersIsNotGrasped) {
  Scene scene;
  scene.physics.pressure = {PressureDistribution::kUniform};
  scene.objects.push_back({"box", Box(Vec2(0.05, 0.05)), Pose2(0.10, 0.2, 0.0), true, std::nullopt, std::nullopt});
  Box2dChecker checker;
  const GraspCheck check = checkGrasp(checker, ParameterSet(checker.parameters()), scene,
                                      PlannedAction{"", {}, Pose2(), 0.1, {}});
  EXPECT_FALSE(check.targetGrasped());
  EXPECT_FALSE(check.agrees());
}

}  // namespace
}  // namespace clutterplan::box2d
