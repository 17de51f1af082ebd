// Per-object pressure distributions in the replay (docs/validation.md, "Pressure combinations"):
// each object rests with its own distribution, and a check replays the combinations in which
// two moved objects differ.
#include <gtest/gtest.h>

#include "box2d_replay.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/planning/grasp_check.hpp"

namespace clutterplan::box2d {
namespace {

constexpr auto kC = PressureDistribution::kCenter;
constexpr auto kP = PressureDistribution::kPeriphery;

// A point pusher 2 cm off the centre line of a box (so that it turns, by how much depends on
// its pressure distribution) and a second box far off the push that is never touched.
Scene offsetPushAndABystander() {
  Scene scene;
  scene.name = "offset";
  scene.hand = Hand("point", PusherGeometry{Circle(0.005)});
  scene.physics.pressure = {kC, kP};
  scene.objects.push_back(
      {"box", Box(Vec2(0.06, 0.06)), Pose2(0.10, 0.02, 0.0), true, std::nullopt, std::nullopt});
  scene.objects.push_back(
      {"far", Box(Vec2(0.05, 0.05)), Pose2(0.10, 0.30, 0.0), false, std::nullopt, std::nullopt});
  return scene;
}

Pose2 finalOf(const ReplayResult& replay, std::size_t object) {
  return replay.trajectories_W.at(object).back().X_H0O;
}

TEST(PressureCombinations, EachObjectRestsWithItsOwnDistribution) {
  const Scene scene = offsetPushAndABystander();
  ReplayRequest request;
  request.distance = 0.12;
  request.pressure = kC;
  const Pose2 center = finalOf(replayInBox2d(scene, request), 0);
  request.pressure = kP;
  const Pose2 periphery = finalOf(replayInBox2d(scene, request), 0);
  // The distribution matters to this push: the box turns by different amounts.
  ASSERT_GT(std::abs(wrapAngle(center.yaw() - periphery.yaw())), degToRad(1.0));

  // The box on its rim, the bystander on its centre, `pressure` saying centre: the box moves as
  // under the periphery distribution alone.
  request.pressure = kC;
  request.objectPressures = {kP, kC};
  const Pose2 mixed = finalOf(replayInBox2d(scene, request), 0);
  EXPECT_NEAR(mixed.x(), periphery.x(), 1e-6);
  EXPECT_NEAR(mixed.y(), periphery.y(), 1e-6);
  EXPECT_NEAR(mixed.yaw(), periphery.yaw(), 1e-6);
  EXPECT_EQ(request.pressureOf(0), kP);
  EXPECT_EQ(request.pressureOf(1), kC);

  request.objectPressures = {kP};
  EXPECT_THROW(replayInBox2d(scene, request), InvalidArgument);
}

ObjectOutcome outcome(const std::string& name, PressureDistribution p, bool moved) {
  ObjectOutcome o;
  o.name = name;
  o.pressure = p;
  o.moved = moved;
  return o;
}

TEST(PressureCombinations, MixedOnlyOverTheObjectsThePlanMoves) {
  Scene scene;
  scene.physics.pressure = {kC, kP};
  for (const char* name : {"a", "b", "c"}) {
    scene.objects.push_back(
        {name, Box(Vec2(0.05, 0.05)), Pose2(), false, std::nullopt, std::nullopt});
  }
  // Only "a" moves: one replay per distribution.
  std::vector<ObjectOutcome> predicted = {outcome("a", kC, true), outcome("a", kP, true),
                                          outcome("b", kC, false), outcome("c", kP, false)};
  using Combos = std::vector<std::vector<PressureDistribution>>;
  EXPECT_EQ(replayPressureCombinations(scene, predicted), (Combos{{kC, kC, kC}, {kP, kP, kP}}));
  // "a" and "c" move (c under one distribution only): their two mixed assignments follow; "b",
  // left alone, rests with a's distribution.
  predicted.push_back(outcome("c", kC, true));
  EXPECT_EQ(replayPressureCombinations(scene, predicted),
            (Combos{{kC, kC, kC}, {kP, kP, kP}, {kP, kP, kC}, {kC, kC, kP}}));
  // One distribution: one replay, whatever moves.
  scene.physics.pressure = {kC};
  EXPECT_EQ(replayPressureCombinations(scene, predicted).size(), 1u);

  // Six objects that all move under two distributions: 64 assignments are more than the cap, so
  // the shared ones and every mixed pair (15 pairs × 2 orders).
  scene.physics.pressure = {kC, kP};
  scene.objects.clear();
  predicted.clear();
  for (int i = 0; i < 6; ++i) {
    const std::string name = "o" + std::to_string(i);
    scene.objects.push_back(
        {name, Box(Vec2(0.05, 0.05)), Pose2(), false, std::nullopt, std::nullopt});
    predicted.push_back(outcome(name, kC, true));
  }
  const Combos many = replayPressureCombinations(scene, predicted);
  EXPECT_EQ(many.size(), 2u + 15u * 2u);
  // Four moving objects: all 16 assignments, the two shared ones first.
  scene.objects.erase(scene.objects.begin() + 4, scene.objects.end());
  predicted.erase(predicted.begin() + 4, predicted.end());
  const Combos four = replayPressureCombinations(scene, predicted);
  ASSERT_EQ(four.size(), 16u);
  EXPECT_EQ(four[0], std::vector<PressureDistribution>(4, kC));
  EXPECT_EQ(four[1], std::vector<PressureDistribution>(4, kP));
}

// A checker that moves nothing, grasps the target, and reports "a" touching "b" only where their
// distributions differ: the collision of two pushed objects under mixed distributions.
class MixedContactChecker final : public PlanChecker {
 public:
  std::string name() const override { return "mixed"; }
  std::string description() const override { return "test"; }
  ReplayResult replay(const Scene& scene, const ParameterSet&,
                      const ReplayRequest& request) const override {
    requests.push_back(request);
    ReplayResult r;
    for (const auto& o : scene.objects) r.trajectories_W.push_back({{0.0, o.X_WO}});
    r.targetGrasped = true;
    if (request.pressureOf(1) != request.pressureOf(2))
      r.contacts.push_back({"a", "b", 0.1, false});
    return r;
  }
  mutable std::vector<ReplayRequest> requests;
};

TEST(PressureCombinations, ACheckSeesAContactThatHappensOnlyUnderMixedDistributions) {
  Scene scene;
  scene.hand = Hand::pr2();
  scene.physics.pressure = {kC, kP};
  for (const char* name : {"target", "a", "b"}) {
    scene.objects.push_back(
        {name, Box(Vec2(0.05, 0.05)), Pose2(), false, std::nullopt, std::nullopt});
  }
  scene.objects[0].target = true;
  PlannedAction grasp;
  for (auto p : {kC, kP}) {
    for (const char* name : {"a", "b"}) grasp.predicted.push_back(outcome(name, p, true));
  }
  const MixedContactChecker checker;
  const GraspCheck check = checkGrasp(checker, ParameterSet(checker.parameters()), scene, grasp);
  ASSERT_EQ(check.pressures.size(), 4u);
  EXPECT_TRUE(check.pressures[0].agrees);
  EXPECT_TRUE(check.pressures[1].agrees);
  EXPECT_FALSE(check.pressures[0].mixed());
  EXPECT_TRUE(check.pressures[2].mixed());
  EXPECT_FALSE(check.pressures[2].agrees);
  EXPECT_FALSE(check.agrees());
  EXPECT_TRUE(check.targetGrasped());
  ASSERT_EQ(checker.requests.size(), 4u);
  EXPECT_EQ(checker.requests[3].objectPressures, (std::vector<PressureDistribution>{kC, kC, kP}));
  // Each object is compared with its own distribution's prediction.
  EXPECT_EQ(check.pressures[3].objects[2].pressure, kP);
  EXPECT_EQ(check.pressures[3].objects[1].pressure, kC);
}

}  // namespace
}  // namespace clutterplan::box2d
