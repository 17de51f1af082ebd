#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "clutterplan/io/plan_output.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

PlanResult fakeResult(const Scene& scene) {
  ActionOutcome e;
  e.action.primitive = "clutter_grasp";
  e.action.candidate = {3, 80.0, -0.02, scene.targetIndex()};
  e.feasible = true;
  e.action.X_WH_start = Pose2(0.21, 0.03, degToRad(80.0));
  e.action.pushDistance = 0.036;
  for (const auto& o : scene.objects) {
    e.action.predicted.push_back({o.name,
                                  PressureDistribution::kCenter,
                                  o.X_WO,
                                  Pose2(o.X_WO.x() + 0.01, o.X_WO.y(), 0.2),
                                  true,
                                  {o.X_WO}});
  }
  PlanResult result;
  result.primitive = "clutter_grasp";
  result.evaluations.push_back(e);
  result.firstFeasible = 0;
  result.feasibleCount = 1;
  result.candidates = 169;
  return result;
}

TEST(PlanFile, RoundTripsSceneAndGrasp) {
  const Scene scene = loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / "shelf.yaml");
  const PlannedAction grasp = fakeResult(scene).plan()->action;
  const std::string yaml = planFileToYaml(scene, grasp);
  const auto loaded = loadPlanFileString(yaml, "plan.yaml");
  ASSERT_TRUE(loaded.file.has_value()) << loaded.diagnostics.format() << yaml;
  EXPECT_EQ(loaded.file->scene.objects.size(), scene.objects.size());
  const PlannedAction& back = loaded.file->grasp;
  EXPECT_EQ(back.primitive, "clutter_grasp");
  EXPECT_EQ(back.candidate.approachDeg, 80.0);
  EXPECT_EQ(back.candidate.lateralOffset, -0.02);
  EXPECT_EQ(back.candidate.object, scene.targetIndex());
  EXPECT_EQ(back.pushDistance, 0.036);
  EXPECT_NEAR(back.X_WH_start.yaw(), degToRad(80.0), 1e-15);
  ASSERT_EQ(back.predicted.size(), scene.objects.size());
  EXPECT_EQ(back.predicted[1].final.x(), grasp.predicted[1].final.x());
  EXPECT_EQ(back.predicted[1].initial.x(), scene.objects[1].X_WO.x());
  EXPECT_TRUE(back.predicted[1].moved);
}

TEST(PlanFile, ErrorsAreLocated) {
  const Scene scene = loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / "shelf.yaml");
  std::string yaml = planFileToYaml(scene, fakeResult(scene).plan()->action);
  yaml.replace(yaml.find("push_distance: 0.036"), 20, "push_distance: far");
  const auto loaded = loadPlanFileString(yaml, "plan.yaml");
  EXPECT_FALSE(loaded.file.has_value());
  EXPECT_THAT(loaded.diagnostics.format(),
              ::testing::HasSubstr("error: plan.push_distance: expected a number, got 'far'"));
}

TEST(PlanJson, HasTheDocumentedFields) {
  const Scene scene = loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / "shelf.yaml");
  const std::string json = planResultToJson(scene, fakeResult(scene), {true, -1});
  EXPECT_THAT(
      json,
      ::testing::StartsWith(
          R"({"schema_version":2,"status":"found","primitive":"clutter_grasp","scene":"shelf","uncertainty_samples":0,"grasps_evaluated":1,"grasps_feasible":1)"));
  EXPECT_THAT(json, ::testing::HasSubstr(R"("grasp":{"approach_deg":80.0,"lateral_offset":-0.02,"start_pose":[0.21,0.03,80.0])"));
  EXPECT_THAT(json, ::testing::HasSubstr(R"("push_distance":0.036})"));
  EXPECT_THAT(json, ::testing::HasSubstr(R"("evaluations":[{"approach_deg":80.0,"lateral_offset":-0.02,"feasible":true)"));
  // A feasible candidate carries its whole grasp and predictions.
  EXPECT_THAT(
      json,
      ::testing::HasSubstr(
          R"("reason":"","grasp":{"approach_deg":80.0,"lateral_offset":-0.02,"start_pose":[0.21,0.03,80.0])"));
}

TEST(PlanFile, CarriesItsVersionAndRefusesAnother) {
  const Scene scene = loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / "shelf.yaml");
  std::string yaml = planFileToYaml(scene, fakeResult(scene).plan()->action);
  const auto at = yaml.find("plan:\n  version: 1\n");
  ASSERT_NE(at, std::string::npos) << yaml;
  EXPECT_TRUE(loadPlanFileString(yaml, "plan.yaml").file.has_value());
  std::string older = yaml;  // written before plan files had versions
  older.erase(at + 6, 13);
  EXPECT_TRUE(loadPlanFileString(older, "plan.yaml").file.has_value());
  yaml.replace(at, 19, "plan:\n  version: 7\n");
  const auto loaded = loadPlanFileString(yaml, "plan.yaml");
  EXPECT_FALSE(loaded.file.has_value());
  const auto line = std::count(yaml.begin(), yaml.begin() + static_cast<long>(at), '\n') + 2;
  EXPECT_THAT(loaded.diagnostics.format(),
              ::testing::HasSubstr(fmt::format("plan.yaml:{}:12: error: plan.version: version 7 "
                                               "is not one this clutterplan reads (it reads 1)",
                                               line)));
}

}  // namespace
}  // namespace clutterplan
