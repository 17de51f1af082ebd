// Pushes through whole scenes: isolation predictions plus the collisions that invalidate them.
#include "clutterplan/mechanics/scene_push.hpp"

#include <gtest/gtest.h>

namespace clutterplan {
namespace {

// A 6 cm box straight ahead of the PR2 hand (hand at the origin, pushing along +x).
Scene boxAhead(double boxX) {
  Scene scene;
  scene.name = "t";
  scene.physics.pressure = {PressureDistribution::kUniform};
  scene.objects.push_back({"box", Box(Vec2(0.06, 0.06)), Pose2(boxX, 0.0, 0.0), true, {}, {}});
  return scene;
}

ScenePushRequest straightPush(double distance) {
  ScenePushRequest request;
  request.X_WH0 = Pose2(0.0, 0.0, 0.0);
  request.distance = distance;
  return request;
}

const PredictedCollision* findCollision(const ScenePushPrediction& p, const std::string& a,
                                        const std::string& b) {
  for (const auto& c : p.collisions) {
    if (c.a == a && c.b == b) return &c;
  }
  return nullptr;
}

TEST(ScenePush, PushedObjectDrivenIntoAWallCollidesWhereGeometrySays) {
  Scene scene = boxAhead(0.10);
  // Wall's near face at x = 0.30. The box touches the palm after 0.07 m of travel, then moves
  // with the hand (centred push: pure translation), so its front face reaches the wall at
  // travel 0.07 + (0.30 − 0.13) = 0.24.
  scene.obstacles.push_back({"wall", Box(Vec2(0.02, 0.5)), Pose2(0.31, 0.0, 0.0)});
  DirectPushModel model;
  const auto p = predictScenePush(scene, straightPush(0.3), model);
  const auto* hit = findCollision(p, "box", "wall");
  ASSERT_NE(hit, nullptr);
  EXPECT_NEAR(hit->travel, 0.24, 1.5e-3);
  // The hand's fingers reach the wall too: fingertips at x = 0.05 meet x = 0.30 at 0.25.
  const auto* hand = findCollision(p, "hand", "wall");
  ASSERT_NE(hand, nullptr);
  EXPECT_NEAR(hand->travel, 0.25, 1e-4);
}

TEST(ScenePush, HandSweepingPastAnObstacleOnlyCollidesIfItOverlaps) {
  Scene scene = boxAhead(0.10);
  // The hand is 0.12 m wide (|y| ≤ 0.06): an obstacle at |y| ≥ 0.07 is never touched.
  scene.obstacles.push_back({"post", Circle(0.01), Pose2(0.2, 0.08, 0.0)});
  DirectPushModel model;
  EXPECT_EQ(findCollision(predictScenePush(scene, straightPush(0.3), model), "hand", "post"), nullptr);
  scene.obstacles[0].X_WO = Pose2(0.2, 0.065, 0.0);  // 5 mm into the hand's path
  const auto p = predictScenePush(scene, straightPush(0.3), model);
  const auto* hit = findCollision(p, "hand", "post");
  ASSERT_NE(hit, nullptr);
  // The left finger's tip (x = 0.05, y up to 0.06) first touches the post of radius 0.01 at
  // (0.2, 0.065): the post's lowest point y = 0.055 < 0.06, so the tip corner region meets it
  // when 0.05 + s = 0.2 − sqrt(0.01² − 0.005²).
  EXPECT_NEAR(hit->travel, 0.15 - std::sqrt(1e-4 - 0.25e-4), 1e-4);
}

TEST(ScenePush, PushedObjectHitsAStandingObject) {
  Scene scene = boxAhead(0.10);
  scene.objects.push_back({"can", Circle(0.03), Pose2(0.25, 0.0, 0.0), false, {}, {}});
  DirectPushModel model;
  const auto p = predictScenePush(scene, straightPush(0.3), model);
  const auto* hit = findCollision(p, "box", "can");
  ASSERT_NE(hit, nullptr);
  // Box front at 0.13 + (s − 0.07) meets the can's back at 0.22: s = 0.16.
  EXPECT_NEAR(hit->travel, 0.16, 1.5e-3);
}

TEST(ScenePush, UntouchedObjectsStayAndCauseNothing) {
  Scene scene = boxAhead(0.10);
  scene.objects.push_back({"far", Circle(0.03), Pose2(0.2, 0.3, 0.0), false, {}, {}});
  DirectPushModel model;
  const auto p = predictScenePush(scene, straightPush(0.2), model);
  EXPECT_TRUE(p.collisions.empty());
  ASSERT_EQ(p.objects.size(), 2u);
  EXPECT_TRUE(p.objects[0].result.moved);
  EXPECT_FALSE(p.objects[1].result.moved);
  EXPECT_NEAR(p.objects[1].trajectory_W.back().X_H0O.y(), 0.3, 1e-15);
}

TEST(ScenePush, StopsWhereTheTargetBecomesGraspable) {
  Scene scene = boxAhead(0.10);
  auto request = straightPush(0.3);
  request.stopWhenGraspable = true;
  DirectPushModel model;
  const auto p = predictScenePush(scene, request, model);
  ASSERT_TRUE(p.targetGraspableAt.has_value());
  // The COM (x = 0.10) passes the fingertip line (x = 0.05 in the hand frame) after 0.05 m.
  EXPECT_NEAR(*p.targetGraspableAt, 0.05, 1e-3);
  EXPECT_NEAR(p.distance, *p.targetGraspableAt, 1e-12);
  EXPECT_NEAR(p.objects[0].result.finalTravel(), p.distance, 1e-12);
}

TEST(ScenePush, WorldTrajectoryFollowsTheHandFrame) {
  // The same push turned by 90°: the world trajectory is the hand-frame one, turned.
  Scene scene = boxAhead(0.10);
  scene.objects[0].X_WO = Pose2(0.0, 0.10, kPi / 2);
  ScenePushRequest request;
  request.X_WH0 = Pose2(0.0, 0.0, kPi / 2);
  request.distance = 0.2;
  DirectPushModel model;
  const auto p = predictScenePush(scene, request, model);
  const Pose2 end = p.objects[0].trajectory_W.back().X_H0O;
  EXPECT_NEAR(end.x(), 0.0, 1e-9);
  EXPECT_NEAR(end.y(), 0.23, 1e-4);  // flush against the palm at x_H = 0.2 + 0.03
}

TEST(PoseAtTravel, InterpolatesAndClamps) {
  const std::vector<PushSample> t = {{0.0, Pose2(0, 0, 0)}, {1.0, Pose2(1, 2, 0.5)},
                                     {2.0, Pose2(1, 2, kPi - 0.1)}, {3.0, Pose2(1, 2, -kPi + 0.1)}};
  EXPECT_NEAR(poseAtTravel(t, 0.5).x(), 0.5, 1e-15);
  EXPECT_NEAR(poseAtTravel(t, 0.5).yaw(), 0.25, 1e-15);
  EXPECT_NEAR(poseAtTravel(t, -1).x(), 0.0, 1e-15);
  EXPECT_NEAR(poseAtTravel(t, 9).yaw(), -kPi + 0.1, 1e-15);
  // Across ±π the short way: halfway between π − 0.1 and −π + 0.1 is π.
  EXPECT_NEAR(std::abs(wrapAngle(poseAtTravel(t, 2.5).yaw())), kPi, 1e-12);
}

}  // namespace
}  // namespace clutterplan
