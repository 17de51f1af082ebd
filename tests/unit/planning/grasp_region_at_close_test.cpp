// The fingers close at the push distance d, the longest over every prediction of the target to
// become graspable. A prediction that was graspable earlier may be outside the grasp region again
// by d; the evaluator rejects such grasps (docs/primitives.md, step 2). The predictions that set
// d are graspable there by definition and are not checked again.
#include <gtest/gtest.h>

#include <regex>

#include "clutterplan/mechanics/push_simulator.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/pushdb/cached_push_model.hpp"
#include "clutterplan/scene/scene_generator.hpp"

namespace clutterplan {
namespace {

TEST(GraspRegionAtClose, RejectedTargetsWereGraspableButAreOutsideTheFingersAtD) {
  int checked = 0;
  // Scenes with a cheese wedge among five others gave a dozen such rejections before lookups
  // became consistent; fewer remain, so several seeds are searched.
  for (std::uint64_t seed = 7; seed < 27 && checked < 3; ++seed) {
    SceneGeneratorOptions options;
    options.seed = seed;
    const Scene scene = generateScene(options);
    PolicyGraspPrimitive clutter(PrimitiveInfo{
        "clutter_grasp", "test", {.movesTarget = true, .movesOthers = true, .graspsTarget = true}});
    PushDatabase database(defaultPushCacheDir());  // the build tree's test cache under CTest
    const auto model = std::make_shared<CachedPushModel>(scene, database);
    // Without bounded lookups, every prediction is one the model stands by alone (a bounded first
    // pass may call a target graspable that the engine, asked again, does not).
    ParameterSet parameters(clutter.parameters());
    ASSERT_FALSE(parameters.set("bounded_lookups", false));
    clutter.setup(parameters);
    PlanningContext context(scene, model);
    const SceneObject& target = scene.target();
    std::size_t targetIndex = 0;
    while (!scene.objects[targetIndex].target) ++targetIndex;
    const GraspRegion region = *graspRegionOf(scene.hand);
    const std::regex sentence(R"(close at ([0-9.]+) m \(pressure (\w+)\))");
    for (const auto& candidate : clutter.candidates(context)) {
      const ActionOutcome e = clutter.evaluate(context, candidate, {});
      if (e.feasible || e.reason.find("leaves the grasp region again") == std::string::npos)
        continue;
      EXPECT_EQ(e.reasonCode, reason::kTargetNotGraspable);
      std::smatch match;
      ASSERT_TRUE(std::regex_search(e.reason, match, sentence)) << e.reason;
      const double d =
          e.action.pushDistance;  // set on this rejection: where the fingers would close
      EXPECT_NEAR(std::stod(match[1].str()), d, 5e-4);
      const PressureDistribution pressure = *pressureFromString(match[2].str());
      const Pose2 X_H0O = e.action.X_WH_start.inverse() * target.X_WO;
      PushOptions push;
      push.distance = d;
      const PushResult result = model->predict(scene, targetIndex, pressure, X_H0O, push);
      // Graspable on the way…
      ASSERT_TRUE(result.graspableTravel.has_value()) << e.reason;
      EXPECT_LT(*result.graspableTravel, d);
      // …but not where the fingers close (within the evaluator's tolerance).
      const Vec2 com_H = result.finalPose().translation() - Vec2(result.finalTravel(), 0.0);
      EXPECT_NEAR(result.finalTravel(), d, 1e-12);
      EXPECT_FALSE(region.contains(com_H - Vec2(kGraspRegionTolerance, 0.0)))
          << e.reason << ": COM at " << com_H.transpose();
      if (++checked == 3) break;
    }
  }
  // Consistent lookups (docs/pushdb.md) made these rejections rare: where one occurs it must
  // have the property above.
  if (checked == 0) GTEST_SKIP() << "no 'leaves the grasp region again' rejection in 20 scenes";
}

}  // namespace
}  // namespace clutterplan
