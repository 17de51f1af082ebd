// Task-plan files: what `plan --task --out` writes reads back as the same plan, with the hand's
// trajectory, and a broken file gets located errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/task/task_plan_file.hpp"
#include "task_primitives.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

struct Planned {
  Scene scene;
  TaskPlan plan;
};

Planned planBundled(const std::string& name) {
  auto loaded = loadSceneFile(testing::sourceRoot() / "scenes" / name);
  EXPECT_TRUE(loaded.scene.has_value()) << loaded.diagnostics.format();
  TaskRequest request;
  request.seed = loaded.scene->planner.seed;
  request.X_WH_rest = defaultRestPose(*loaded.scene);
  request.timeBudgetS = 600.0;
  const TaskResult result = planTask(*loaded.scene, testing::graspPushAndPickPlace(),
                                     std::make_shared<DirectPushModel>(), request);
  EXPECT_TRUE(result.plan.has_value()) << result.explanation.summary;
  return {*loaded.scene, result.plan.value_or(TaskPlan{})};
}

void expectSamePose(const Pose2& a, const Pose2& b) {
  EXPECT_NEAR((a.translation() - b.translation()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(wrapAngle(a.yaw() - b.yaw()), 0.0, 1e-12);
}

TEST(TaskPlanFile, WhatIsWrittenReadsBackAsTheSamePlan) {
  for (const char* name : {"task_fig12a_touching.yaml", "task_pick_place.yaml"}) {
    const Planned p = planBundled(name);
    const std::string text = taskPlanFileToYaml(p.scene, p.plan);
    const auto loaded = loadTaskPlanFileString(text, "plan.yaml");
    ASSERT_TRUE(loaded.file) << loaded.diagnostics.format();
    const TaskPlan& back = loaded.file->plan;
    ASSERT_EQ(back.steps.size(), p.plan.steps.size()) << name;
    EXPECT_EQ(back.handTravel, p.plan.handTravel);
    for (std::size_t s = 0; s < back.steps.size(); ++s) {
      const TaskStep& a = p.plan.steps[s];
      const TaskStep& b = back.steps[s];
      EXPECT_EQ(b.action.primitive, a.action.primitive);
      EXPECT_EQ(b.action.candidate.object, a.action.candidate.object);
      EXPECT_EQ(b.action.candidate.backOff, a.action.candidate.backOff);
      expectSamePose(b.action.X_WH_start, a.action.X_WH_start);
      EXPECT_EQ(b.action.pushDistance, a.action.pushDistance);
      EXPECT_EQ(b.backOut, a.backOut);
      ASSERT_EQ(b.transit.size(), a.transit.size());
      ASSERT_EQ(b.carry.size(), a.carry.size());
      EXPECT_EQ(b.action.X_WH_place.has_value(), a.action.X_WH_place.has_value());
      ASSERT_EQ(b.action.predicted.size(), a.action.predicted.size());
      for (std::size_t i = 0; i < a.action.predicted.size(); ++i) {
        expectSamePose(b.action.predicted[i].final, a.action.predicted[i].final);
      }
    }
    // The trajectory as written is the plan's.
    const auto trajectory = handTrajectory(p.plan);
    ASSERT_EQ(loaded.file->trajectory.size(), trajectory.size());
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
      EXPECT_EQ(loaded.file->trajectory[i].kind, trajectory[i].kind) << i;
      EXPECT_EQ(loaded.file->trajectory[i].X_WH.has_value(), trajectory[i].X_WH.has_value());
    }
  }
}

TEST(TaskPlanFile, TheTrajectoryMovesPushesAndClosesInOrder) {
  const Planned p = planBundled("task_pick_place.yaml");
  const auto t = handTrajectory(p.plan);
  using Kind = HandCommand::Kind;
  std::vector<Kind> kinds;
  for (const auto& c : t) kinds.push_back(c.kind);
  // Step 1, the pick: transit, push, close, lift, carry, place, open, lift, back, lower.
  const std::size_t transit = p.plan.steps[0].transit.size();
  ASSERT_GT(kinds.size(), transit + 10);
  for (std::size_t i = 0; i < transit; ++i) EXPECT_EQ(kinds[i], Kind::kMove);
  const std::vector<Kind> pick(kinds.begin() + static_cast<long>(transit),
                               kinds.begin() + static_cast<long>(transit) + 10);
  EXPECT_THAT(pick, ::testing::ElementsAre(Kind::kPush, Kind::kClose, Kind::kLift, Kind::kMoveAbove,
                                           Kind::kPlace, Kind::kOpen, Kind::kLift, Kind::kMoveAbove,
                                           Kind::kLower, Kind::kMove));
  expectSamePose(*t[transit].X_WH, p.plan.steps[0].action.X_WH_end());
  expectSamePose(*t[transit + 3].X_WH, *p.plan.steps[0].action.X_WH_place);
  // The final grasp ends closed and lifted.
  EXPECT_EQ(kinds[kinds.size() - 2], Kind::kClose);
  EXPECT_EQ(kinds.back(), Kind::kLift);
  // After a push that backs out, the back-out is a move.
  const Planned f = planBundled("task_fig12a_touching.yaml");
  const auto u = handTrajectory(f.plan);
  const std::size_t push = f.plan.steps[0].transit.size();
  EXPECT_EQ(u[push].kind, Kind::kPush);
  if (f.plan.steps[0].backOut > 0.0) {
    EXPECT_EQ(u[push + 1].kind, Kind::kMove);
    expectSamePose(*u[push + 1].X_WH, f.plan.steps[0].X_WH_after());
  }
}

TEST(TaskPlanFile, ABrokenFileGetsLocatedErrorsAllAtOnce) {
  const Planned p = planBundled("task_fig12a_touching.yaml");
  std::string text = taskPlanFileToYaml(p.scene, p.plan);
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("version: 1", "version: 2");
  replace("object: juice", "object: jiuce");
  replace("{command: close}", "{command: squeeze}");
  const auto loaded = loadTaskPlanFileString(text, "plan.yaml");
  EXPECT_FALSE(loaded.file);
  const std::string errors = loaded.diagnostics.format();
  EXPECT_THAT(errors, HasSubstr("task_plan.version: version 2 is not one this clutterplan reads"));
  EXPECT_THAT(errors, HasSubstr("no object 'jiuce' in the scene"));
  EXPECT_THAT(errors, HasSubstr("unknown command 'squeeze'"));
  EXPECT_THAT(errors, HasSubstr("plan.yaml:"));
  // A scene or a single plan file is not a task plan; a task plan is.
  const auto dir = testing::scratchDir("task_plan_file_kind");
  EXPECT_FALSE(isTaskPlanFile(testing::sourceRoot() / "scenes" / "shelf.yaml"));
  EXPECT_FALSE(isTaskPlanFile(dir / "missing.yaml"));
  const auto file = dir / "plan.yaml";
  testing::runShell("printf '%s' '" + std::string("task_plan: {}") + "' > " + file.string());
  EXPECT_TRUE(isTaskPlanFile(file));
}

}  // namespace
}  // namespace clutterplan
