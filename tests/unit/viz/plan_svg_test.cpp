// Plan, push and check pictures explain every mark they draw: legends, counts that match the
// title, colours that cannot be confused, the world's axes.
#include "clutterplan/viz/plan_svg.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/plugin.hpp"
#include "clutterplan/viz/check_svg.hpp"
#include "clutterplan/viz/push_svg.hpp"
#include "clutterplan/viz/scene_svg.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

// "#rrggbb" → its three channels.
std::array<int, 3> rgb(const std::string& hex) {
  return {std::stoi(hex.substr(1, 2), nullptr, 16), std::stoi(hex.substr(3, 2), nullptr, 16),
          std::stoi(hex.substr(5, 2), nullptr, 16)};
}

double distance(const std::string& a, const std::string& b) {
  const auto x = rgb(a);
  const auto y = rgb(b);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) sum += std::pow(x[i] - y[i], 2);
  return std::sqrt(sum);
}

TEST(PlanSvg, PressureColoursAreFarFromEveryReasonColour) {
  for (auto pressure : {PressureDistribution::kCenter, PressureDistribution::kPeriphery,
                        PressureDistribution::kUniform}) {
    for (const char* code :
         {"", reason::kHandHitsObstacle, reason::kPushedObjectCollides, reason::kPushedOffSupport,
          reason::kTargetTooWide, reason::kTargetNotHeld, reason::kTargetNotGraspable,
          reason::kHandBlocked, reason::kTouchesOtherObject, reason::kTargetMoves,
          reason::kNoStartPose}) {
      EXPECT_GE(distance(pressureColour(pressure), reasonColour(code)), 80.0)
          << toString(pressure) << " vs '" << code << "'";
    }
  }
}

// A plan of the shelf with every candidate, from fabricated evaluations: two feasible, the
// first chosen, and one rejection.
PlanResult fabricatedPlan(const Scene& scene) {
  PlanResult result;
  result.primitive = "clutter_grasp";
  for (double offset : {0.0, 0.01, 0.02}) {
    ActionOutcome e;
    e.action.primitive = "clutter_grasp";
    e.action.candidate.approachDeg = 90;
    e.action.candidate.lateralOffset = offset;
    e.action.X_WH_start = Pose2(scene.target().X_WO.x() + offset, 0.03, degToRad(90));
    e.action.pushDistance = 0.03;
    e.feasible = offset < 0.015;
    if (!e.feasible) e.reasonCode = reason::kHandHitsObstacle;
    result.evaluations.push_back(e);
  }
  result.feasibleCount = 2;
  result.firstFeasible = 0;
  return result;
}

TEST(PlanSvg, TheLegendExplainsEveryMarkAndCountsTheChosenGrasp) {
  const Scene scene = loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / "shelf.yaml");
  const std::string svg = renderPlanSvg(scene, fabricatedPlan(scene));
  EXPECT_THAT(svg, HasSubstr("(3 evaluated, 2 feasible)"));
  EXPECT_THAT(svg, HasSubstr(">feasible (2, the chosen one drawn as the hand)</text>"));
  EXPECT_THAT(svg, HasSubstr(">hand_hits_obstacle (1)</text>"));
  EXPECT_THAT(svg, HasSubstr(">hand where the push starts (dashed)</text>"));
  EXPECT_THAT(svg, HasSubstr(">area the hand sweeps</text>"));
  EXPECT_THAT(svg, HasSubstr(">path and final pose, center pressure</text>"));
  EXPECT_THAT(svg, HasSubstr(">world frame</text>"));
  // The feasible candidate's arrow is drawn after (over) the rejected one's.
  const auto group = svg.substr(svg.find("<g id=\"candidates\">"));
  EXPECT_LT(group.find(reasonColour(reason::kHandHitsObstacle)), group.find(reasonColour("")));
}

TEST(CheckSvg, DrawsPredictedAndSimulatedPosesAndMarksWhatDisagrees) {
  const Scene scene = loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / "shelf.yaml");
  const PlanResult plan = fabricatedPlan(scene);
  GraspCheck check;
  check.engine = "box2d";
  PressureCheck p;
  p.pressure = PressureDistribution::kCenter;
  p.objectPressures.assign(scene.objects.size(), p.pressure);
  p.targetGrasped = true;
  ObjectCheck bottle;
  bottle.name = "bottle";
  bottle.pressure = p.pressure;
  bottle.predictedFinal = Pose2(0.10, 0.14, 0.0);
  bottle.simulatedFinal = Pose2(0.10, 0.19, 0.0);  // 5 cm off
  bottle.positionError = 0.05;
  bottle.predictedMoved = bottle.simulatedMoved = true;
  p.objects.push_back(bottle);
  p.contacts.push_back({"bottle", "left_wall", 0.02, false});
  p.disagreements.push_back("'bottle' ends 50.0 mm from its predicted pose");
  check.pressures.push_back(p);
  const std::string svg = renderCheckSvg(scene, plan.plan()->action, check);
  EXPECT_THAT(svg, HasSubstr("DISAGREES with the plan (0 of 1 replays agree"));
  EXPECT_THAT(svg, HasSubstr(">predicted final pose (dashed)</text>"));
  EXPECT_THAT(
      svg, HasSubstr(">center: &apos;bottle&apos; touches &apos;left_wall&apos; at 2.0 cm</text>"));
  EXPECT_THAT(svg,
              HasSubstr(">center: &apos;bottle&apos; ends 50.0 mm from its predicted pose</text>"));
  EXPECT_THAT(svg, HasSubstr("stroke=\"#d50000\""));  // the line between the two poses
}

TEST(PushSvg, OnePairThatMeetsGetsOneLabelNamingEveryDistribution) {
  const Scene scene = loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / "shelf.yaml");
  ScenePushRequest request;
  request.X_WH0 = Pose2(0.2, 0.0, degToRad(90));
  request.distance = 0.1;
  ScenePushPrediction prediction;
  prediction.distance = 0.1;
  for (auto pressure : {PressureDistribution::kCenter, PressureDistribution::kPeriphery}) {
    prediction.collisions.push_back({"bottle", "left_wall", pressure, 0.05});
  }
  const std::string svg = renderPushSvg(scene, request, prediction, "quasistatic");
  EXPECT_THAT(svg, HasSubstr(">bottle hits left_wall from 5.0 cm (center, periphery)</text>"));
  EXPECT_EQ(svg.find("hits left_wall"), svg.rfind("hits left_wall"));  // one label
  EXPECT_THAT(svg, HasSubstr(">hand at the start (dashed)</text>"));
  EXPECT_THAT(svg, HasSubstr(">predicted collision</text>"));
}

}  // namespace
}  // namespace clutterplan
