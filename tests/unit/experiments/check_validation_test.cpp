// What `bench --check` writes: checks.csv rows and the validation.md tables, from a hand-made
// benchmark result.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "clutterplan/experiments/bench_statistics.hpp"
#include "clutterplan/experiments/check_validation.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

TEST(CheckValidation, PercentileInterpolatesBetweenOrderStatistics) {
  EXPECT_TRUE(std::isnan(percentile({}, 50)));
  EXPECT_DOUBLE_EQ(percentile({3.0}, 90), 3.0);
  EXPECT_DOUBLE_EQ(percentile({4.0, 1.0, 3.0, 2.0}, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentile({0.0, 10.0}, 90), 9.0);
  EXPECT_DOUBLE_EQ(percentile({0.0, 10.0}, 150), 10.0);  // clamped
}

BenchResult twoScenesOneChecked() {
  BenchResult result;
  result.primitives = {"clutter_grasp"};
  result.checked = true;
  for (int i = 0; i < 3; ++i) {
    BenchScene scene;
    scene.index = i;
    scene.name = "scene_" + std::to_string(i);
    result.scenes.push_back(scene);
    BenchRun run;
    run.scene = i;
    run.primitive = "clutter_grasp";
    if (i < 2) {  // scene 2 has no plan: no check
      BenchCheckVerdict verdict;
      verdict.targetGrasped = i == 0;
      verdict.agrees = i == 0;
      verdict.contacts = i == 1 ? 1 : 0;
      verdict.movedObjects.push_back({"box", PressureDistribution::kCenter, true, 0.002, 3.0, true});
      verdict.movedObjects.push_back({"can", PressureDistribution::kCenter, false, 0.004, 40.0, false});
      run.check = verdict;
    }
    result.runs.push_back(run);
  }
  return result;
}

TEST(CheckValidation, ChecksCsvHasOneRowPerMovedObjectOfEachCheckedPlan) {
  const std::string csv = benchChecksCsv(twoScenesOneChecked());
  EXPECT_THAT(csv, ::testing::StartsWith(
                       "scene,primitive,object,pressure,target,position_error,yaw_error_deg,yaw_checked\n"));
  EXPECT_THAT(csv, HasSubstr("scene_0,clutter_grasp,box,center,true,0.002000,3.0000,true\n"));
  EXPECT_THAT(csv, HasSubstr("scene_1,clutter_grasp,can,center,false,0.004000,40.0000,false\n"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // header + 2 plans × 2 objects
}

TEST(CheckValidation, MarkdownCountsPlansAndLeavesUncheckedYawsOut) {
  const std::string md = checkValidationMarkdown(twoScenesOneChecked(), "clutterplan bench --check");
  EXPECT_THAT(md, HasSubstr("| clutter_grasp | 2 | 1 (50.0 %) | 1 (50.0 %) | 1 |"));
  // Positions of all four moved objects: 2, 4, 2, 4 mm; the discs' 40° yaws do not count.
  EXPECT_THAT(md, HasSubstr("| clutter_grasp, all moved: position | 4 | 3.00 mm |"));
  EXPECT_THAT(md, HasSubstr("| clutter_grasp, all moved: yaw | 2 | 3.00 deg |"));
  EXPECT_THAT(md, HasSubstr("| clutter_grasp, moved non-targets: position | 2 | 4.00 mm |"));
  EXPECT_THAT(md, ::testing::Not(HasSubstr("moved non-targets: yaw")));  // only discs: no row
}

}  // namespace
}  // namespace clutterplan
