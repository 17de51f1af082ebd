// planner.task, the task planner's settings: read strictly (every mistake located at once) and
// written back only where a scene set them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/io/scene_writer.hpp"

namespace clutterplan {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string withTask(const std::string& task) {
  return R"(name: t
objects:
  - {name: box, shape: {type: box, size: [0.06, 0.09]}, pose: [0.20, 0.25, 0], target: true}
planner:
  task:
)" + task;
}

TEST(TaskSettings, DefaultsWhenTheSceneSaysNothing) {
  const auto result = loadSceneString(R"(name: t
objects:
  - {name: box, shape: {type: box, size: [0.06, 0.09]}, pose: [0.20, 0.25, 0], target: true}
)",
                                      "s.yaml");
  ASSERT_TRUE(result.scene.has_value()) << result.diagnostics.format();
  const TaskSettings& task = result.scene->planner.task;
  EXPECT_EQ(task.maxActions, 3);
  EXPECT_EQ(task.timeBudgetS, 10.0);
  EXPECT_THAT(task.primitives, ElementsAre("clutter_grasp", "push"));
  EXPECT_FALSE(task.restPose.has_value());
  EXPECT_EQ(task.transitClearance, 0.005);
  EXPECT_EQ(task.pushClearance, 0.001);
  // A scene without planner.task is written without it.
  EXPECT_THAT(sceneToYaml(*result.scene), ::testing::Not(HasSubstr("task:")));
}

TEST(TaskSettings, ReadsEveryKeyAndWritesThemBack) {
  const auto result = loadSceneString(withTask(R"(    max_actions: 4
    time_budget_s: 2.5
    primitives: [push, clutter_grasp]
    rest_pose: [-0.3, 0.1, 90]
    transit_clearance: 0.01
    push_clearance: 0.002
)"),
                                      "s.yaml");
  ASSERT_TRUE(result.scene.has_value()) << result.diagnostics.format();
  const TaskSettings& task = result.scene->planner.task;
  EXPECT_EQ(task.maxActions, 4);
  EXPECT_EQ(task.timeBudgetS, 2.5);
  EXPECT_THAT(task.primitives, ElementsAre("push", "clutter_grasp"));
  ASSERT_TRUE(task.restPose.has_value());
  EXPECT_NEAR(task.restPose->yawDegrees(), 90.0, 1e-12);
  EXPECT_EQ(task.transitClearance, 0.01);
  EXPECT_EQ(task.pushClearance, 0.002);

  const auto again = loadSceneString(sceneToYaml(*result.scene), "again.yaml");
  ASSERT_TRUE(again.scene.has_value()) << again.diagnostics.format();
  const TaskSettings& back = again.scene->planner.task;
  EXPECT_EQ(back.maxActions, 4);
  EXPECT_EQ(back.timeBudgetS, 2.5);
  EXPECT_EQ(back.primitives, task.primitives);
  ASSERT_TRUE(back.restPose.has_value());
  EXPECT_NEAR(back.restPose->y(), 0.1, 1e-12);
  EXPECT_EQ(back.transitClearance, 0.01);
  EXPECT_EQ(back.pushClearance, 0.002);
}

TEST(TaskSettings, EveryMistakeIsLocatedAtOnce) {
  const auto result = loadSceneString(withTask(R"(    max_actions: 0
    time_budget_s: -1
    primitives: [push, push]
    transit_clearance: 0.5
    push_clearance: -0.001
    rest_pos: [0, 0, 0]
)"),
                                      "s.yaml");
  EXPECT_FALSE(result.scene.has_value());
  std::vector<std::string> messages;
  for (const auto& d : result.diagnostics.items()) messages.push_back(d.format());
  ASSERT_EQ(messages.size(), 6u) << result.diagnostics.format();
  EXPECT_THAT(messages[0], HasSubstr("s.yaml:6:18: error: planner.task.max_actions"));
  EXPECT_THAT(messages[1], HasSubstr("s.yaml:7:20: error: planner.task.time_budget_s"));
  EXPECT_THAT(messages[2], HasSubstr("planner.task.primitives[1]: 'push' is listed twice"));
  EXPECT_THAT(messages[3], HasSubstr("planner.task.transit_clearance"));
  EXPECT_THAT(messages[4], HasSubstr("s.yaml:10:21: error: planner.task.push_clearance"));
  EXPECT_THAT(messages[5], HasSubstr("rest_pos"));
}

TEST(TaskSettings, AnEmptyPrimitiveListIsRefused) {
  const auto result = loadSceneString(withTask("    primitives: []\n"), "s.yaml");
  EXPECT_FALSE(result.scene.has_value());
  EXPECT_THAT(result.diagnostics.format(), HasSubstr("list at least one primitive"));
}

}  // namespace
}  // namespace clutterplan
