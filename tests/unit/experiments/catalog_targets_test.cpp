// The generator's targets must be graspable at all: alone on the table, clutter_grasp finds a
// grasp for every kind marked canBeTarget (a benchmark scene whose target no grasp can hold
// measures the object set, not the clutter). The cracker box is the kind that is not.
#include <gtest/gtest.h>

#include "bench_fixture.hpp"
#include "clutterplan/scene/scene_generator.hpp"

namespace clutterplan {
namespace {

TEST(CatalogTargets, EveryTargetKindIsGraspableAlone) {
  BenchOptions options = testing::smallBenchOptions(2);
  options.primitives = {testing::graspPolicies().front()};
  options.complexityPrimitive = nullptr;
  for (const CatalogObject& kind : householdCatalog()) {
    Scene scene;
    scene.name = "lone_" + kind.name;
    scene.objects.push_back({kind.name, kind.shape, Pose2(0.2, 0.25, 0.3), true, {}, {}});
    options.givenScenes.push_back(scene);
  }
  const BenchResult result = runBench(options);
  for (std::size_t i = 0; i < householdCatalog().size(); ++i) {
    const CatalogObject& kind = householdCatalog()[i];
    if (kind.canBeTarget) EXPECT_GT(result.run(i, 0).graspsFeasible, 0) << kind.name;
    if (kind.name == "cracker_box") EXPECT_EQ(result.run(i, 0).graspsFeasible, 0);
  }
}

}  // namespace
}  // namespace clutterplan
