// Complexity as the paper defines it: 1 / the grasps static_grasp finds, infinite when none.
#include <gtest/gtest.h>

#include <cmath>

#include "bench_fixture.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/experiments/scene_complexity.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

TEST(SceneComplexity, IsTheInverseOfTheStaticGraspCount) {
  EXPECT_DOUBLE_EQ(sceneComplexity(4), 0.25);
  EXPECT_DOUBLE_EQ(sceneComplexity(1), 1.0);
  EXPECT_TRUE(std::isinf(sceneComplexity(0)));
  EXPECT_THROW(sceneComplexity(-1), InvalidArgument);
}

TEST(SceneComplexity, OrdersLeastComplexFirstAndKeepsTiesInIndexOrder) {
  const double inf = sceneComplexity(0);
  EXPECT_EQ(orderByComplexity({inf, 0.5, inf, 0.1}), (std::vector<std::size_t>{3, 1, 0, 2}));
}

// A lone can on an open table: the hand reaches it from every side alike, so static_grasp finds
// the same number of grasps along each of the 4 approach directions. The shelf of the paper's
// Fig. 1 needs a push for every grasp: no static grasp, complexity infinite.
TEST(SceneComplexity, OfHandMadeScenes) {
  const auto lone = loadSceneString(R"(name: lone_can
hand: pr2
objects:
  - name: can
    shape: {type: circle, radius: 0.033}
    pose: [0.2, 0.25, 0]
    target: true
planner:
  approach_deg: {from: 0, to: 270, step: 90}
  lateral_offset: {from: -0.02, to: 0.02, step: 0.01}
  seed: 3
)", "lone_can.yaml");
  ASSERT_TRUE(lone.scene) << lone.diagnostics.format();
  BenchOptions options;
  options.givenScenes = {*lone.scene, loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / "shelf.yaml")};
  options.primitives = {testing::graspPolicies().back()};
  options.complexityPrimitive = options.primitives.front();
  const BenchResult result = runBench(options);
  ASSERT_EQ(result.scenes.size(), 2u);
  const BenchScene& can = result.scenes[0];
  EXPECT_GT(can.staticGrasps, 0);
  EXPECT_EQ(can.staticGrasps % 4, 0) << can.staticGrasps;
  EXPECT_EQ(can.staticGrasps, result.run(0, 0).graspsFeasible);
  EXPECT_DOUBLE_EQ(can.complexity, 1.0 / can.staticGrasps);
  EXPECT_EQ(result.scenes[1].staticGrasps, 0);
  EXPECT_TRUE(std::isinf(result.scenes[1].complexity));
}

// Complexity comes from the complexity primitive even when it is not among those compared.
TEST(SceneComplexity, IsComputedWhenStaticGraspIsNotCompared) {
  BenchOptions options = testing::smallBenchOptions(1);
  options.primitives = {options.primitives.front()};
  const BenchResult result = runBench(options);
  const BenchResult& full = testing::smallBench(1);
  ASSERT_EQ(result.scenes.size(), full.scenes.size());
  for (std::size_t i = 0; i < result.scenes.size(); ++i) {
    EXPECT_EQ(result.scenes[i].staticGrasps, full.scenes[i].staticGrasps);
    EXPECT_EQ(result.scenes[i].staticGrasps, full.run(i, 2).graspsFeasible);
  }
}

}  // namespace
}  // namespace clutterplan
