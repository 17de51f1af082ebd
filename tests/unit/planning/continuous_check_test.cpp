// Pushed footprints are checked continuously along the push (docs/primitives.md, step 4c): a
// prediction that swings an object onto a post and back between two 5 mm check points is caught,
// where checking the footprint at those points alone would pass it (the fidelity issue's cause 6).
// And where the scene gives the support's extent, an object pushed over its edge fails.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clutterplan/io/primitive_parameters.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/io/scene_writer.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

// The target is drawn between the fingers and graspable after 4 cm. Object 1 drifts forward and
// outward at half the hand's speed and, between 6 and 9 mm of hand travel, swings 5 cm further
// out and back; samples every 1 mm.
class DetourModel final : public ObjectPushModel {
 public:
  double detour = 0.05;
  std::string name() const override { return "detour"; }
  PushResult predict(const Scene& scene, std::size_t object, PressureDistribution,
                     const Pose2& X_H0O, const PushOptions& options) const override {
    PushResult r;
    const bool target = scene.objects[object].target;
    const double distance = target ? std::min(options.distance, 0.04) : options.distance;
    const int n = static_cast<int>(std::round(distance / 1e-3));
    for (int i = 0; i <= n; ++i) {
      const double s = distance * i / n;
      Pose2 X = X_H0O;
      if (target) {  // drawn in between the fingers, 2 cm deep, by the end
        const double w = s / distance;
        X = Pose2((1 - w) * X_H0O.x() + w * (distance + 0.02), X_H0O.y(), X_H0O.yaw());
      } else {
        const bool aside = i >= 7 && i <= 8;
        X = Pose2(X_H0O.x() + 0.5 * s, X_H0O.y() + 0.5 * s + (aside ? detour : 0.0), X_H0O.yaw());
      }
      r.trajectory.push_back({s, X});
    }
    r.moved = true;
    if (target) r.graspableTravel = distance;
    return r;
  }
};

Scene sceneWithPost() {
  Scene scene;
  scene.name = "detour";
  scene.physics.pressure = {PressureDistribution::kCenter};
  scene.objects.push_back({"target", Box(Vec2(0.04, 0.04)), Pose2(0.3, 0.3, 0.0), true, {}, {}});
  // In the left finger's sweep, so the hand touches it.
  scene.objects.push_back({"box", Box(Vec2(0.02, 0.02)), Pose2(0.26, 0.35, 0.0), false, {}, {}});
  // 5 cm beside the box, clear of every part's sweep.
  scene.obstacles.push_back({"post", Circle(0.008), Pose2(0.262, 0.40, 0.0)});
  return scene;
}

TEST(ContinuousChecks, AFootprintSwungOntoAPostBetweenTwoCheckPointsIsCaught) {
  const Scene scene = sceneWithPost();
  auto model = std::make_shared<DetourModel>();
  PlanningContext context(scene, model);
  const GraspPolicy clutter{true, true, 0.5, 5e-3};
  const ActionOutcome e = evaluateGrasp(context, {0, 0.0, 0.0}, clutter);
  EXPECT_EQ(e.reasonCode, reason::kPushedObjectCollides) << e.reason;
  EXPECT_THAT(e.reason, HasSubstr("pushed object 'box' hits 'post' after 0.007 m"));
  // Without the swing the same grasp is feasible: the post was met only between check points.
  model->detour = 0.0;
  const ActionOutcome straight = evaluateGrasp(context, {0, 0.0, 0.0}, clutter);
  EXPECT_TRUE(straight.feasible) << straight.reasonCode << ": " << straight.reason;
}

TEST(SupportEdge, AnObjectPushedOverTheEdgeOfTheSupportFails) {
  Scene scene = sceneWithPost();
  scene.obstacles.clear();
  auto model = std::make_shared<DetourModel>();
  model->detour = 0.0;  // the box drifts outward by half the hand's travel: y = 0.35 + s/2
  const GraspPolicy clutter{true, true, 0.5, 5e-3};
  scene.support.extent = WorldRect{Vec2(0.0, 0.0), Vec2(0.8, 0.36)};
  {
    PlanningContext context(scene, model);
    const ActionOutcome e = evaluateGrasp(context, {0, 0.0, 0.0}, clutter);
    EXPECT_EQ(e.reasonCode, reason::kPushedOffSupport) << e.reason;
    EXPECT_THAT(e.reason, HasSubstr("pushed object 'box' is pushed over the support's edge after "
                                    "0.021 m (pressure center)"));
  }
  scene.support.extent->max.y() = 0.5;  // room enough
  PlanningContext context(scene, model);
  const ActionOutcome e = evaluateGrasp(context, {0, 0.0, 0.0}, clutter);
  EXPECT_TRUE(e.feasible) << e.reasonCode << ": " << e.reason;
}

TEST(SupportEdge, TheExtentIsReadAndWritten) {
  const auto result = loadSceneString(R"(name: edge
support: {friction: 0.4, extent: [0, 0, 0.8, 0.6]}
objects:
  - {name: can, shape: {type: circle, radius: 0.03}, pose: [0.3, 0.3, 0], target: true}
)",
                                      "edge.yaml");
  ASSERT_TRUE(result.scene) << result.diagnostics.format();
  ASSERT_TRUE(result.scene->support.extent);
  EXPECT_DOUBLE_EQ(result.scene->support.extent->max.x(), 0.8);
  const auto again = loadSceneString(sceneToYaml(*result.scene), "again.yaml");
  ASSERT_TRUE(again.scene) << again.diagnostics.format();
  EXPECT_DOUBLE_EQ(again.scene->support.extent->max.y(), 0.6);
  const auto bad = loadSceneString(R"(name: edge
support: {extent: [0.8, 0, 0.2, 0.6]}
objects:
  - {name: can, shape: {type: circle, radius: 0.03}, pose: [0.3, 0.3, 0], target: true}
)",
                                   "bad.yaml");
  EXPECT_FALSE(bad.scene);
  EXPECT_THAT(
      bad.diagnostics.format(),
      HasSubstr("bad.yaml:2:19: error: support.extent: expected [x_min, y_min, x_max, y_max] with "
                "x_max > x_min and y_max > y_min"));
}

TEST(ContinuousChecks, CheckStepIsDeprecatedWithALocatedWarning) {
  const auto result = loadSceneString(R"(name: old
objects:
  - {name: can, shape: {type: circle, radius: 0.03}, pose: [0.3, 0.3, 0], target: true}
planner:
  params:
    clutter_grasp: {max_push_distance: 0.3, check_step: 0.002}
)",
                                      "old.yaml");
  ASSERT_TRUE(result.scene) << result.diagnostics.format();
  Diagnostics diagnostics;
  const auto parameters =
      resolvePrimitiveParameters(*result.scene, "clutter_grasp", graspParameters(), diagnostics);
  ASSERT_TRUE(parameters) << diagnostics.format();  // still loads
  EXPECT_DOUBLE_EQ(parameters->getDouble("max_push_distance"), 0.3);
  EXPECT_THAT(
      diagnostics.format(),
      HasSubstr("old.yaml:6:57: warning: planner.params.clutter_grasp.check_step: 'check_step' is "
                "deprecated: predicted footprints are checked continuously"));
}

}  // namespace
}  // namespace clutterplan
