#include "clutterplan/io/push_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace clutterplan {
namespace {

using ::testing::ElementsAre;

const char* const kScene = R"(objects:
  - {name: box, shape: {type: box, size: [0.06, 0.06]}, pose: [0.1, 0, 0], target: true}
)";

std::vector<std::string> messages(const std::string& yaml) {
  const auto result = loadPushFileString(yaml, "p.yaml");
  std::vector<std::string> out;
  for (const auto& d : result.diagnostics.items()) out.push_back(d.format());
  return out;
}

TEST(PushFile, LoadsSceneAndPush) {
  const auto r = loadPushFileString(std::string(kScene) +
                                        "push: {start: [0, 0.01, 90], distance: 0.2, stop_when_graspable: true}\n",
                                    "p.yaml");
  ASSERT_TRUE(r.file.has_value()) << r.diagnostics.format();
  EXPECT_NEAR(r.file->push.X_WH0.y(), 0.01, 1e-15);
  EXPECT_NEAR(r.file->push.X_WH0.yaw(), kPi / 2, 1e-15);
  EXPECT_DOUBLE_EQ(r.file->push.distance, 0.2);
  EXPECT_TRUE(r.file->push.stopWhenGraspable);
  EXPECT_EQ(r.file->scene.objects.size(), 1u);
}

TEST(PushFile, PushSectionErrorsAreLocated) {
  EXPECT_THAT(
      messages(std::string(kScene) + "push: {start: [0, 0], distance: -1, speed: 2}\n"),
      ElementsAre(
          "p.yaml:3:15: error: push.start: expected 3 numbers, got 2",
          "p.yaml:3:33: error: push.distance: must be greater than 0 and at most 10, got -1",
          "p.yaml:3:37: error: push.speed: unknown key 'speed' (allowed here: "
          "distance, start, stop_when_graspable)"));
  EXPECT_THAT(messages(kScene), ElementsAre("p.yaml:1:1: error: push: missing required key 'push' "
                                            "({start: [x, y, yaw_deg], distance: metres})"));
}

TEST(PushFile, SceneErrorsStillReported) {
  EXPECT_THAT(messages("objects: []\npush: {start: [0, 0, 0], distance: 0.1}\n"),
              ElementsAre("p.yaml:1:10: error: objects: no object is the target: mark exactly one "
                          "with 'target: true'"));
}

}  // namespace
}  // namespace clutterplan
