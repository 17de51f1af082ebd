// A shard's part file: every field survives the round trip exactly, a damaged or foreign file is
// refused naming what is wrong, and the merge puts the scenes back in order.
#include "clutterplan/experiments/bench_part.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

// A part of `count` shards holding scene `index` of `scenes`, with every optional field set.
BenchPart partOf(int index, int count, int scenes) {
  BenchPart part;
  part.host = "node7";
  part.summary.command = "clutterplan bench --scenes 3";
  part.summary.machine = "2 cores";
  part.summary.startTime = "2026-12-17T07:00:0" + std::to_string(index) + "Z";
  part.summary.version = "0.1.0";
  part.summary.precomputation = "1 table built";
  part.summary.totalSeconds = 0.1 + index;
  part.summary.peakResidentBytes = 1000u + static_cast<unsigned>(index);
  part.summary.mostComplex = 60;
  BenchResult& r = part.result;
  r.shard = {index, count};
  r.sceneCount = scenes;
  r.primitives = {"clutter_grasp", "static_grasp"};
  r.checked = true;
  r.differential = true;
  r.generator.seed = 40;
  r.generator.uncertainty = PoseUncertainty{0.005, 0.004, 0.05};
  r.generator.uncertaintySamples = 10;
  r.pushModel = "push database";
  r.preparationSeconds = 0.25;
  r.runSeconds = 1.0 / 3.0;
  r.scenes.push_back({index, 40u + static_cast<std::uint64_t>(index), "s", 6, index, 0.0});
  r.scenes.back().complexity = index > 0 ? 1.0 / index : INFINITY;
  for (const auto& primitive : r.primitives) {
    BenchRun run;
    run.scene = index;
    run.primitive = primitive;
    run.candidates = 468;
    run.graspsEvaluated = 468;
    run.graspsFeasible = 12;
    run.timePerEvaluationS = 3.1e-5 / 3.0;
    run.rejections = {{"target_not_graspable", 400}, {"hand_hits_obstacle", 56}};
    run.predictions = 9000000000L;
    run.fallbacks = 123;
    run.evaluatedToFirst = 7;
    run.found = true;
    run.timeToFirstS = 0.1 / 7.0;
    BenchCheckVerdict check;
    check.targetGrasped = true;
    check.contacts = 2;
    check.perturbedDraws = 10;
    check.perturbedSucceeded = 9;
    check.movedObjects.push_back(
        {"can", PressureDistribution::kPeriphery, false, 0.1 / 3.0, 1.0 / 7.0, false});
    run.check = check;
    run.differential = BenchDifferential{11, 1, 0};
    r.runs.push_back(run);
  }
  return part;
}

void expectSameRuns(const BenchResult& a, const BenchResult& b) {
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    const BenchRun& x = a.runs[i];
    const BenchRun& y = b.runs[i];
    EXPECT_EQ(x.scene, y.scene);
    EXPECT_EQ(x.primitive, y.primitive);
    EXPECT_EQ(x.timePerEvaluationS, y.timePerEvaluationS);  // exactly: doubles round-trip
    EXPECT_EQ(x.timeToFirstS, y.timeToFirstS);
    EXPECT_EQ(x.rejections, y.rejections);
    EXPECT_EQ(x.predictions, y.predictions);
    EXPECT_EQ(x.fallbacks, y.fallbacks);
    ASSERT_TRUE(y.check && y.differential);
    EXPECT_EQ(x.check->perturbedSucceeded, y.check->perturbedSucceeded);
    ASSERT_EQ(y.check->movedObjects.size(), 1u);
    EXPECT_EQ(y.check->movedObjects[0].pressure, PressureDistribution::kPeriphery);
    EXPECT_EQ(x.check->movedObjects[0].positionError, y.check->movedObjects[0].positionError);
    EXPECT_EQ(x.check->movedObjects[0].yawChecked, y.check->movedObjects[0].yawChecked);
    EXPECT_EQ(x.differential->acceptedWrongly, y.differential->acceptedWrongly);
  }
}

TEST(BenchPart, EveryFieldSurvivesTheRoundTripExactly) {
  const BenchPart part = partOf(2, 3, 3);
  const BenchPart back = readBenchPart(benchPartJson(part), "p.json");
  EXPECT_EQ(back.host, "node7");
  EXPECT_EQ(back.summary.command, part.summary.command);
  EXPECT_EQ(back.summary.totalSeconds, part.summary.totalSeconds);
  EXPECT_EQ(back.summary.peakResidentBytes, part.summary.peakResidentBytes);
  EXPECT_EQ(back.result.shard.index, 2);
  EXPECT_EQ(back.result.shard.count, 3);
  EXPECT_EQ(back.result.sceneCount, 3);
  EXPECT_EQ(back.result.runSeconds, 1.0 / 3.0);
  ASSERT_TRUE(back.result.generator.uncertainty);
  EXPECT_EQ(back.result.generator.uncertainty->sigmaYaw, 0.05);
  EXPECT_EQ(back.result.generator.uncertaintySamples, 10);
  ASSERT_EQ(back.result.scenes.size(), 1u);
  EXPECT_EQ(back.result.scenes[0].complexity, 0.5);  // recomputed from the count, as runBench does
  expectSameRuns(part.result, back.result);
  // A scene without grasps has infinite complexity, which JSON cannot hold: it comes back too.
  EXPECT_TRUE(
      std::isinf(readBenchPart(benchPartJson(partOf(0, 3, 3)), "p").result.scenes[0].complexity));
}

TEST(BenchPart, ADamagedOrForeignFileIsRefusedSayingWhat) {
  const std::string good = benchPartJson(partOf(0, 1, 1));
  auto problem = [](const std::string& text) {
    try {
      readBenchPart(text, "p.json");
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(problem("{not json"), "p.json: (document): not JSON");
  EXPECT_EQ(problem(R"({"kind": "plan"})"),
            "p.json: kind: expected 'bench_part': a bench part written by bench --shard");
  std::string future = good;
  future.replace(future.find("\"schema_version\":1"), 18, "\"schema_version\":2");
  EXPECT_THAT(problem(future),
              HasSubstr("this clutterplan reads version 1, the file is version 2"));
  std::string noRuns = good;
  noRuns.replace(noRuns.find("\"runs\""), 6, "\"rums\"");
  EXPECT_EQ(problem(noRuns), "p.json: result: missing 'runs'");
  std::string badCount = good;
  badCount.replace(badCount.find("\"grasps_feasible\":12"), 20, "\"grasps_feasible\":\"12\"");
  EXPECT_EQ(problem(badCount), "p.json: result.runs[0].grasps_feasible: expected an integer");
  std::string badShard = good;
  badShard.replace(badShard.find("\"shard\":[1,1]"), 13, "\"shard\":[2,1]");
  EXPECT_EQ(problem(badShard), "p.json: shard: expected [K, N] with 1 <= K <= N");
}

TEST(BenchPart, TheMergePutsScenesBackInOrderAndSumsTheCost) {
  const BenchPart merged = mergeBenchParts({partOf(2, 3, 3), partOf(0, 3, 3), partOf(1, 3, 3)});
  const BenchResult& r = merged.result;
  ASSERT_EQ(r.scenes.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.scenes[static_cast<std::size_t>(i)].index, i);
    EXPECT_EQ(r.run(static_cast<std::size_t>(i), 1).scene, i);
    EXPECT_EQ(r.run(static_cast<std::size_t>(i), 1).primitive, "static_grasp");
  }
  EXPECT_EQ(r.shard.count, 1);
  EXPECT_DOUBLE_EQ(r.preparationSeconds, 0.75);
  EXPECT_DOUBLE_EQ(merged.summary.totalSeconds, 0.1 + 1.1 + 2.1);
  EXPECT_EQ(merged.summary.peakResidentBytes, 1002u);           // the largest part's
  EXPECT_EQ(merged.summary.startTime, "2026-12-17T07:00:00Z");  // the earliest
  EXPECT_THAT(merged.summary.precomputation, HasSubstr("shard 1: 1 table built; shard 2:"));

  auto why = [](std::vector<BenchPart> parts) {
    try {
      mergeBenchParts(std::move(parts));
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("merged");
  };
  EXPECT_EQ(why({}), "nothing to merge: no bench part given");
  EXPECT_EQ(why({partOf(0, 3, 3), partOf(2, 3, 3)}), "shard 2 of 3 is missing");
  EXPECT_EQ(why({partOf(0, 3, 3), partOf(0, 3, 3), partOf(1, 3, 3), partOf(2, 3, 3)}),
            "shard 1 of 3 is given twice");
  BenchPart other = partOf(1, 3, 3);
  other.summary.version = "0.2.0";
  EXPECT_EQ(why({partOf(0, 3, 3), other, partOf(2, 3, 3)}),
            "shard 2 of 3 belongs to another benchmark: another clutterplan version (0.1.0 and "
            "0.2.0)");
  BenchPart wrongScene = partOf(1, 3, 3);  // claims scene 0, which shard 1 holds
  wrongScene.result.scenes[0].index = 0;
  EXPECT_EQ(why({partOf(0, 3, 3), wrongScene, partOf(2, 3, 3)}),
            "scene 1 is missing or given twice");
}

}  // namespace
}  // namespace clutterplan
