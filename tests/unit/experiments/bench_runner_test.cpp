// The benchmark runner: rows, counts that do not depend on the thread count, the two passes
// agreeing, and the --check hook.
#include <gtest/gtest.h>

#include <atomic>

#include "bench_fixture.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/experiments/bench_statistics.hpp"
#include "clutterplan/scene/scene_generator.hpp"

namespace clutterplan {
namespace {

TEST(BenchRunner, HasOneRunPerSceneAndPrimitiveInSceneMajorOrder) {
  const BenchResult& r = testing::smallBench(1);
  ASSERT_EQ(r.scenes.size(), 3u);
  ASSERT_EQ(r.primitives, (std::vector<std::string>{"clutter_grasp", "push_grasp", "static_grasp"}));
  ASSERT_EQ(r.runs.size(), 9u);
  for (std::size_t s = 0; s < 3; ++s) {
    EXPECT_EQ(r.scenes[s].seed, 11 + s);
    EXPECT_EQ(r.scenes[s].name, generateScene({6, 0.4, 0.5, 11 + s, false, 10000}).name);
    for (std::size_t p = 0; p < 3; ++p) {
      const BenchRun& run = r.run(s, p);
      EXPECT_EQ(run.scene, static_cast<int>(s));
      EXPECT_EQ(run.primitive, r.primitives[p]);
      // The same search space for every primitive, every candidate evaluated.
      EXPECT_EQ(run.candidates, r.run(s, 0).candidates);
      EXPECT_EQ(run.graspsEvaluated, run.candidates);
      EXPECT_EQ(run.found, run.graspsFeasible > 0);
      EXPECT_LE(run.evaluatedToFirst, run.candidates);
      if (!run.found) EXPECT_EQ(run.evaluatedToFirst, run.candidates);
      int rejected = 0;
      for (const auto& [code, n] : run.rejections) rejected += n;
      EXPECT_EQ(rejected + run.graspsFeasible, run.graspsEvaluated);
      EXPECT_FALSE(run.check.has_value());
    }
    EXPECT_EQ(r.scenes[s].staticGrasps, r.run(s, 2).graspsFeasible);
  }
  EXPECT_EQ(r.pushModel, "pushdb");
  EXPECT_FALSE(r.checked);
}

TEST(BenchRunner, CountsDoNotDependOnTheThreadCount) {
  const BenchResult& one = testing::smallBench(1);
  const BenchResult& two = testing::smallBench(2);
  ASSERT_EQ(one.runs.size(), two.runs.size());
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    const BenchRun& a = one.runs[i];
    const BenchRun& b = two.runs[i];
    EXPECT_EQ(a.scene, b.scene);
    EXPECT_EQ(a.primitive, b.primitive);
    EXPECT_EQ(a.graspsFeasible, b.graspsFeasible) << i;
    EXPECT_EQ(a.evaluatedToFirst, b.evaluatedToFirst) << i;
    EXPECT_EQ(a.found, b.found);
    EXPECT_EQ(a.rejections, b.rejections);
  }
  for (std::size_t s = 0; s < one.scenes.size(); ++s) {
    EXPECT_EQ(one.scenes[s].staticGrasps, two.scenes[s].staticGrasps);
  }
}

TEST(BenchRunner, TheCheckHookSeesEveryPlanAndFillsTheVerdicts) {
  BenchOptions options = testing::smallBenchOptions(2);
  std::atomic<int> calls{0};
  options.check = [&calls](const Scene&, const PlanResult& plan) -> std::optional<BenchCheckVerdict> {
    EXPECT_NE(plan.plan(), nullptr);
    ++calls;
    return BenchCheckVerdict{true, plan.plan()->action.candidate.index % 2 == 0};
  };
  const BenchResult r = runBench(options);
  EXPECT_TRUE(r.checked);
  int found = 0;
  for (const BenchRun& run : r.runs) {
    found += run.found ? 1 : 0;
    EXPECT_EQ(run.check.has_value(), run.found);
  }
  EXPECT_EQ(calls.load(), found);
}

TEST(BenchRunner, RejectsOptionsItCannotRun) {
  BenchOptions options = testing::smallBenchOptions(1);
  options.threads = 0;
  EXPECT_THROW(runBench(options), InvalidArgument);
  options = testing::smallBenchOptions(1);
  options.primitives.clear();
  EXPECT_THROW(runBench(options), InvalidArgument);
  options = testing::smallBenchOptions(1);
  options.generator.objects = 200;  // cannot fit in 0.4 m × 0.5 m
  options.generator.maxAttemptsPerObject = 50;
  EXPECT_THROW(runBench(options), InvalidArgument);
}

TEST(BenchStatistics, MediansMeansAndSubsets) {
  EXPECT_DOUBLE_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_DOUBLE_EQ(mean({1.0, 2.0, 6.0}), 3.0);
  const BenchResult& r = testing::smallBench(1);
  const PrimitiveStats s = primitiveStats(r, 0, allScenes(r));
  EXPECT_EQ(s.scenes, 3);
  double sum = 0;
  for (std::size_t i = 0; i < 3; ++i) sum += r.run(i, 0).graspsFeasible;
  EXPECT_DOUBLE_EQ(s.meanGraspsFeasible, sum / 3);
  EXPECT_EQ(mostComplexScenes(r, 2).size(), 2u);
  EXPECT_EQ(mostComplexScenes(r, 10).size(), 3u);
  const auto order = mostComplexScenes(r, 3);
  EXPECT_LE(r.scenes[order[0]].complexity, r.scenes[order[2]].complexity);
  EXPECT_EQ(paperTableI().size(), 3u);
  EXPECT_DOUBLE_EQ(paperTableI()[0].timeToFirstS, 0.62);
}

}  // namespace
}  // namespace clutterplan
