// ActionOutcome::blockers: a rejection names the movable objects in its way (never the target),
// and rejections by the target or the obstacles alone name none.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/planner.hpp"

namespace clutterplan {
namespace {

using ::testing::ElementsAre;

constexpr PrimitiveInfo kClutterGrasp{
    "clutter_grasp", "test", {.movesTarget = true, .movesOthers = true, .graspsTarget = true}};
constexpr PrimitiveInfo kStaticGrasp{"static_grasp", "test", {.graspsTarget = true}};

// Two cans touching in front of the target (approach +y), a wall on its right.
Scene scene() {
  auto loaded = loadSceneString(R"(name: blockers
physics: {pressure: [center]}
objects:
  - {name: juice, shape: {type: box, size: [0.06, 0.09]}, pose: [0.20, 0.25, 0], target: true}
  - {name: can, shape: {type: circle, radius: 0.033}, pose: [0.233, 0.12, 0]}
  - {name: bottle, shape: {type: circle, radius: 0.033}, pose: [0.167, 0.12, 0]}
obstacles:
  - {name: wall, shape: {type: box, size: [0.02, 0.4]}, pose: [0.30, 0.25, 0]}
planner:
  approach_deg: {from: 0, to: 350, step: 10}
  lateral_offset: {from: -0.04, to: 0.04, step: 0.02}
)",
                                "blockers.yaml");
  EXPECT_TRUE(loaded.scene.has_value()) << loaded.diagnostics.format();
  return *loaded.scene;
}

PlanResult all(const PrimitiveInfo& info) {
  const Scene s = scene();
  const PlanningContext context(s, std::make_shared<DirectPushModel>());
  PlanRequest request;
  request.evaluateAll = true;
  return runPlanner(PolicyGraspPrimitive(info), context, request);
}

TEST(Blockers, CollisionsBetweenPushedObjectsNameBoth) {
  const PlanResult result = all(kClutterGrasp);
  int named = 0;
  for (const auto& e : result.evaluations) {
    for (std::size_t b : e.blockers) EXPECT_NE(b, 0u) << "the target is never a blocker";
    if (e.feasible || e.reasonCode == reason::kHandHitsObstacle ||
        e.reasonCode == reason::kTargetNotGraspable || e.reasonCode == reason::kTargetTooWide) {
      EXPECT_TRUE(e.blockers.empty()) << e.reasonCode << ": " << e.reason;
    }
    if (e.reasonCode == reason::kPushedObjectCollides &&
        e.reason.find("'can' hits 'bottle'") != std::string::npos) {
      EXPECT_THAT(e.blockers, ElementsAre(1u, 2u)) << e.reason;
      ++named;
    }
  }
  EXPECT_GT(named, 0);
}

TEST(Blockers, ATouchedObjectIsInTheWayOfAStaticGrasp) {
  const PlanResult result = all(kStaticGrasp);
  int touched = 0;
  for (const auto& e : result.evaluations) {
    if (e.reasonCode != reason::kTouchesOtherObject) continue;
    ASSERT_EQ(e.blockers.size(), 1u) << e.reason;
    const std::string name = e.blockers[0] == 1 ? "'can'" : "'bottle'";
    EXPECT_NE(e.reason.find(name), std::string::npos) << e.reason;
    ++touched;
  }
  EXPECT_GT(touched, 0);
}

}  // namespace
}  // namespace clutterplan
