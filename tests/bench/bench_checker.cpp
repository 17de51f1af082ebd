// Cross-checking cost (issue 6, docs/benchmarks.md): the time to replay one planned grasp in
// Box2D (push, close the fingers, under each of the scene's pressure distributions) beside the
// time to evaluate the same grasp from the push database. Run both in one invocation and quote
// the ratio of their medians:
//
//   bench_checker --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Grasps: the first feasible clutter_grasp of scenes/shelf.yaml and of scenes/table_six.yaml.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "box2d_checker.hpp"
#include "bench_support.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/grasp_check.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/planner.hpp"
#include "clutterplan/pushdb/cached_push_model.hpp"

namespace clutterplan {
namespace {

using bench::sourceRoot;

// A scene, its push database context and its planned grasp, prepared before any timing.
struct PlannedScene {
  Scene scene;
  std::unique_ptr<PlanningContext> context;
  ActionCandidate candidate;
  PlannedAction grasp;
};

struct Fixtures {
  std::filesystem::path cacheDir;
  std::unique_ptr<PushDatabase> database;
  PolicyGraspPrimitive clutter{
      PrimitiveInfo{"clutter_grasp",
                    "benchmark",
                    {.movesTarget = true, .movesOthers = true, .graspsTarget = true}}};
  std::vector<std::unique_ptr<PlannedScene>> scenes;

  Fixtures() {
    cacheDir = std::filesystem::temp_directory_path() / fmt::format("clutterplan-bench-checker-{}", ::getpid());
    database = std::make_unique<PushDatabase>(cacheDir);
    for (const char* file : {"shelf.yaml", "table_six.yaml"}) add(loadSceneFileOrThrow(sourceRoot() / "scenes" / file));
  }
  ~Fixtures() {
    std::error_code ec;
    std::filesystem::remove_all(cacheDir, ec);
  }

  void add(Scene scene) {
    auto s = std::make_unique<PlannedScene>();
    s->scene = std::move(scene);
    s->context = std::make_unique<PlanningContext>(
        s->scene, std::make_shared<CachedPushModel>(s->scene, *database));
    PlanRequest request;
    request.seed = s->scene.planner.seed;
    const PlanResult result = runPlanner(clutter, *s->context, request);
    if (!result.plan()) throw std::runtime_error(s->scene.name + ": no feasible grasp to replay");
    s->candidate = result.plan()->action.candidate;
    s->grasp = result.plan()->action;
    scenes.push_back(std::move(s));
  }
};

Fixtures& fixtures() {
  static Fixtures instance;
  return instance;
}

void BM_CachedEvaluation(benchmark::State& state, int index) {
  const PlannedScene& s = *fixtures().scenes[static_cast<std::size_t>(index)];
  for (auto _ : state) {
    const ActionOutcome e = fixtures().clutter.evaluate(*s.context, s.candidate, {});
    if (!e.feasible) state.SkipWithError("the planned grasp is no longer feasible");
    benchmark::DoNotOptimize(e.action.pushDistance);
  }
}

void BM_Box2dReplay(benchmark::State& state, int index) {
  const PlannedScene& s = *fixtures().scenes[static_cast<std::size_t>(index)];
  const box2d::Box2dChecker checker;
  const ParameterSet parameters(checker.parameters());
  int steps = 0;
  for (auto _ : state) {
    const GraspCheck check = checkGrasp(checker, parameters, s.scene, s.grasp);
    if (!check.targetGrasped()) state.SkipWithError("the replay does not grasp the target");
    steps = 0;
    for (const auto& p : check.pressures) steps += p.steps;
    benchmark::DoNotOptimize(steps);
  }
  state.counters["box2d_steps"] = steps;
  state.counters["push_m"] = s.grasp.pushDistance;
}

const int kRegistered = [] {
  const char* names[] = {"shelf", "table_six"};
  for (int i = 0; i < 2; ++i) {
    benchmark::RegisterBenchmark(fmt::format("BM_CachedEvaluation/{}", names[i]).c_str(), BM_CachedEvaluation, i)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(fmt::format("BM_Box2dReplay/{}", names[i]).c_str(), BM_Box2dReplay, i)
        ->Unit(benchmark::kMillisecond);
  }
  return 0;
}();

}  // namespace
}  // namespace clutterplan

BENCHMARK_MAIN();
