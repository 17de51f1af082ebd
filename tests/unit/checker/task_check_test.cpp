// A whole task plan replayed in Box2D, step after step: the plans of the Fig. 12 scenes come
// true, and a transit through an object or a prediction that is off disagrees, naming its step.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "box2d_checker.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/push_evaluator.hpp"
#include "clutterplan/scene/scene_generator.hpp"
#include "clutterplan/task/task_check.hpp"
#include "task_primitives.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

using testing::graspAndPush;

struct Planned {
  Scene scene;
  TaskPlan plan;
};

Planned planBundled(
    const std::string& name,
    const std::vector<std::shared_ptr<const ActionPrimitive>>& primitives = graspAndPush()) {
  auto loaded = loadSceneFile(testing::sourceRoot() / "scenes" / name);
  EXPECT_TRUE(loaded.scene.has_value()) << loaded.diagnostics.format();
  const Scene& scene = *loaded.scene;
  TaskRequest request;
  request.maxActions = scene.planner.task.maxActions;
  request.seed = scene.planner.seed;
  request.X_WH_rest = defaultRestPose(scene);
  request.timeBudgetS = 600.0;
  const TaskResult result =
      planTask(scene, primitives, std::make_shared<DirectPushModel>(), request);
  EXPECT_TRUE(result.plan.has_value()) << result.explanation.summary;
  return {scene, result.plan.value_or(TaskPlan{})};
}

TaskPlanCheck check(const Planned& p) {
  const box2d::Box2dChecker checker;
  return checkTaskPlan(checker, ParameterSet(checker.parameters()), p.scene, p.plan);
}

TEST(TaskCheck, APickIsReplayedAsAGraspOfWhatItLiftsAndItsPlaceChecked) {
  const Planned p = planBundled("task_pick_place.yaml", testing::graspPushAndPickPlace());
  ASSERT_EQ(p.plan.steps.size(), 2u);
  const TaskPlanCheck c = check(p);
  EXPECT_TRUE(c.agrees());
  for (const auto& r : c.replays) {
    ASSERT_EQ(r.steps.size(), 2u);
    EXPECT_TRUE(r.steps[0].targetGrasped);  // the can, held by the pick
    EXPECT_TRUE(r.targetGrasped);           // the juice, at the end
  }
  // Set down onto an obstacle, the plan disagrees at its first step.
  Planned onto = p;
  const Pose2 X_WO = *p.plan.steps[0].action.X_WH_place;
  onto.scene.obstacles.push_back({"crate", Box(Vec2(0.20, 0.20)), X_WO, {}});
  const TaskPlanCheck bad = check(onto);
  EXPECT_FALSE(bad.agrees());
  ASSERT_FALSE(bad.replays[0].disagreements.empty());
  EXPECT_THAT(bad.replays[0].disagreements[0], HasSubstr("step 1: 'can' is set down on 'crate'"));
}

TEST(TaskCheck, AMultiStepPlanComesTrueInBox2d) {
  for (const char* name : {"task_fig12a_touching.yaml", "task_fig12b_no_room_behind.yaml"}) {
    const Planned p = planBundled(name);
    ASSERT_GE(p.plan.steps.size(), 2u) << name;
    const TaskPlanCheck c = check(p);
    ASSERT_FALSE(c.replays.empty());
    for (const auto& r : c.replays) {
      EXPECT_TRUE(r.agrees) << name << ": " << (r.disagreements.empty() ? "" : r.disagreements[0]);
      EXPECT_TRUE(r.targetGrasped) << name;
      EXPECT_EQ(r.steps.size(), p.plan.steps.size());
    }
    EXPECT_TRUE(c.agrees()) << name;
  }
}

// bench --task's 15-cylinder shelf 1: its plan's approach into a start pose ran along a cylinder
// that no action moves, sunk in it by less than a millimetre, which the replay counts as a touch.
// The approach now touches nothing but within kTouchingEnd of the start, as the replay checks.
TEST(TaskCheck, AnApproachAlongACylinderKeepsOffItAsTheReplayChecks) {
  DenseShelfOptions shelf;
  shelf.cylinders = 15;
  shelf.seed = 1;
  const Scene scene = generateDenseShelf(shelf);
  TaskRequest request = taskRequestFor(scene);
  request.timeBudgetS = 600.0;
  const TaskResult result = planTask(scene, testing::graspPushAndPickPlace(),
                                     std::make_shared<DirectPushModel>(), request);
  ASSERT_TRUE(result.plan.has_value()) << result.explanation.summary;
  ASSERT_GE(result.plan->steps.size(), 2u);
  const TaskPlanCheck c = check({scene, *result.plan});
  ASSERT_FALSE(c.replays.empty());
  for (const auto& r : c.replays) {
    EXPECT_TRUE(r.agrees) << (r.disagreements.empty() ? "" : r.disagreements[0]);
  }
}

TEST(TaskCheck, ATransitThroughAnObjectDisagreesAtItsStep) {
  Planned p = planBundled("task_fig12a_touching.yaml");
  ASSERT_GE(p.plan.steps.size(), 2u);
  // Send the grasp's transit straight through the can.
  auto& transit = p.plan.steps.back().transit;
  const Pose2 can = p.scene.findObject("can")->X_WO;
  transit.insert(transit.end() - 1, Pose2(can.translation(), transit.back().yaw()));
  const TaskPlanCheck c = check(p);
  EXPECT_FALSE(c.agrees());
  EXPECT_THAT(
      c.replays[0].disagreements[0],
      HasSubstr(fmt::format("step {}: the hand's transit touches 'can'", p.plan.steps.size())));
}

TEST(TaskCheck, APredictionThatIsOffDisagreesAtItsStep) {
  Planned p = planBundled("task_fig12a_touching.yaml");
  for (auto& o : p.plan.steps.front().action.predicted) {
    if (o.moved) o.final = Pose2(o.final.translation() + Vec2(0.05, 0.0), o.final.yaw());
  }
  const TaskPlanCheck c = check(p);
  EXPECT_FALSE(c.agrees());
  bool named = false;
  for (const auto& why : c.replays[0].disagreements) {
    named = named || why.rfind("step 1: ", 0) == 0;
  }
  EXPECT_TRUE(named);
}

}  // namespace
}  // namespace clutterplan
