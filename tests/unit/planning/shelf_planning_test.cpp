// The paper's shelf (Fig. 1, 5, 6) planned with the three grasp policies, using the engine
// directly (the push database gives the same predictions faster; see the pushdb tests).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/planner.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

Scene shelf(const std::string& file) {
  return loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / file);
}

PlanResult planWith(const Scene& scene, const PolicyGraspPrimitive& primitive, bool all) {
  PlanningContext context(scene, std::make_shared<DirectPushModel>());
  PlanRequest request;
  request.evaluateAll = all;
  request.seed = scene.planner.seed;
  return runPlanner(primitive, context, request);
}

const PolicyGraspPrimitive kClutter(PrimitiveInfo{
    "clutter_grasp", "test", {.movesTarget = true, .movesOthers = true, .graspsTarget = true}});
const PolicyGraspPrimitive kPush(PrimitiveInfo{
    "push_grasp", "test", {.movesTarget = true, .movesOthers = false, .graspsTarget = true}});
const PolicyGraspPrimitive kStatic(PrimitiveInfo{
    "static_grasp", "test", {.movesTarget = false, .movesOthers = false, .graspsTarget = true}});

TEST(ShelfPlanning, ClutterGraspMovesObstaclesWhereStaticGraspFindsNothing) {
  const Scene scene = shelf("shelf.yaml");
  const auto clutter = planWith(scene, kClutter, true);
  const auto stat = planWith(scene, kStatic, true);
  const auto push = planWith(scene, kPush, true);
  EXPECT_EQ(stat.feasibleCount, 0);
  EXPECT_GT(clutter.feasibleCount, 0);
  EXPECT_GE(clutter.feasibleCount, push.feasibleCount);
  EXPECT_GE(push.feasibleCount, stat.feasibleCount);
  // At least one feasible clutter grasp moves an object other than the target.
  bool movesObstacle = false;
  for (const auto& e : clutter.evaluations) {
    if (!e.feasible) continue;
    for (const auto& o : e.action.predicted) movesObstacle |= o.moved && o.name != "juice";
  }
  EXPECT_TRUE(movesObstacle);
  std::string counts;
  for (const auto& [code, n] : clutter.rejections) counts += code + "=" + std::to_string(n) + " ";
  RecordProperty("clutter_rejections", counts);
}

}  // namespace
}  // namespace clutterplan
