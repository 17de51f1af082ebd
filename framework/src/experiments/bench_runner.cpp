#include "clutterplan/experiments/bench_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

#include "clutterplan/core/error.hpp"
#include "clutterplan/experiments/scene_complexity.hpp"
#include "clutterplan/planning/planning_context.hpp"
#include "core/parallel_for.hpp"

namespace clutterplan {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Both runs shuffle with the same seed, so the stop-at-first run must end on the all run's first
// feasible candidate: a cheap proof that the two measurements describe the same search.
void checkSameFirst(const PlanResult& all, const PlanResult& first) {
  CLUTTERPLAN_INVARIANT(all.firstFeasible.has_value() == first.firstFeasible.has_value(),
                        "the stop-at-first run disagrees with the full run on feasibility");
  if (!all.firstFeasible) return;
  CLUTTERPLAN_INVARIANT(
      first.evaluations.size() == *all.firstFeasible + 1 &&
          first.plan()->action.candidate.index == all.plan()->action.candidate.index,
      "the stop-at-first run stopped at another candidate than the full run");
}

struct SceneOutcome {
  std::vector<BenchRun> runs;
  int staticGrasps = -1;
};

// Verdict against verdict, candidate by candidate (both plans evaluated every candidate).
BenchDifferential differentialOf(const PlanResult& run, const PlanResult& engine) {
  std::map<int, bool> engineFeasible;
  for (const auto& e : engine.evaluations) engineFeasible[e.action.candidate.index] = e.feasible;
  BenchDifferential out;
  out.engineFeasible = engine.feasibleCount;
  for (const auto& e : run.evaluations) {
    const auto it = engineFeasible.find(e.action.candidate.index);
    const bool byEngine = it != engineFeasible.end() && it->second;
    out.acceptedWrongly += e.feasible && !byEngine;
    out.missed += byEngine && !e.feasible;
  }
  return out;
}

SceneOutcome runScene(const BenchOptions& options, const Scene& scene, int index,
                      const std::shared_ptr<const ObjectPushModel>& model,
                      const std::function<void()>& onRunDone) {
  SceneOutcome outcome;
  PlanRequest all;
  all.evaluateAll = true;
  all.seed = scene.planner.seed;
  PlanRequest first;
  first.seed = scene.planner.seed;
  const ActionPrimitive* complexity = options.complexityPrimitive.get();
  bool complexityDone = complexity == nullptr;
  for (const auto& primitive : options.primitives) {
    const PlanningContext context(scene, model);
    const PlanResult everything = runPlanner(*primitive, context, all);
    const PlanResult paperWay = runPlanner(*primitive, context, first);
    checkSameFirst(everything, paperWay);
    BenchRun run;
    run.scene = index;
    run.primitive = primitive->name();
    run.candidates = everything.candidates;
    run.graspsEvaluated = static_cast<int>(everything.evaluations.size());
    run.graspsFeasible = everything.feasibleCount;
    run.timePerEvaluationS = everything.timePerEvaluationS;
    run.rejections = everything.rejections;
    run.predictions = everything.counts.predictions;
    run.fallbacks = everything.counts.fallbacks;
    run.evaluatedToFirst = static_cast<int>(paperWay.evaluations.size());
    run.found = paperWay.plan() != nullptr;
    run.timeToFirstS = paperWay.timeToFirstS;
    if (options.check && run.found) run.check = options.check(scene, paperWay);
    if (options.differential) {
      const PlanningContext engine(scene, std::make_shared<DirectPushModel>());
      run.differential = differentialOf(everything, runPlanner(*primitive, engine, all));
    }
    if (!complexityDone && primitive->name() == complexity->name()) {
      outcome.staticGrasps = run.graspsFeasible;
      complexityDone = true;
    }
    outcome.runs.push_back(std::move(run));
    onRunDone();
  }
  if (!complexityDone) {
    const PlanningContext context(scene, model);
    outcome.staticGrasps = runPlanner(*complexity, context, all).feasibleCount;
  }
  return outcome;
}

}  // namespace

BenchResult runBench(const BenchOptions& options) {
  const bool given = !options.givenScenes.empty();
  if (!given && options.scenes < 1) throw InvalidArgument("a benchmark needs at least one scene");
  if (options.primitives.empty()) throw InvalidArgument("a benchmark needs at least one primitive");
  if (options.threads < 1) throw InvalidArgument("threads must be at least 1");
  for (const auto& primitive : options.primitives) {
    CLUTTERPLAN_INVARIANT(primitive != nullptr, "null primitive");
  }
  const BenchShard& shard = options.shard;
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw InvalidArgument(fmt::format("shard {} of {}: must be 1 to {}", shard.index + 1,
                                      shard.count, std::max(shard.count, 1)));
  }
  BenchResult result;
  result.generator = options.generator;
  result.threads = options.threads;
  result.checked = static_cast<bool>(options.check);
  result.differential = options.differential;
  result.shard = shard;
  for (const auto& primitive : options.primitives) result.primitives.push_back(primitive->name());

  // Preparation, untimed by the runs: every scene and its push predictions (building a push
  // table is the paper's one-off pre-computation). A shard prepares only its own scenes.
  const auto prepareStart = std::chrono::steady_clock::now();
  const auto total = given ? options.givenScenes.size() : static_cast<std::size_t>(options.scenes);
  result.sceneCount = static_cast<int>(total);
  std::vector<std::size_t> indices;  // the benchmark's index of each scene run here
  for (std::size_t i = static_cast<std::size_t>(shard.index); i < total;
       i += static_cast<std::size_t>(shard.count)) {
    indices.push_back(i);
  }
  if (indices.empty()) {
    throw InvalidArgument(fmt::format("shard {} of {} has no scene: the benchmark has {}",
                                      shard.index + 1, shard.count, total));
  }
  const std::size_t count = indices.size();
  std::vector<Scene> scenes;
  scenes.reserve(count);  // contexts keep references: never reallocated after this
  std::vector<std::shared_ptr<const ObjectPushModel>> models;
  for (const std::size_t i : indices) {
    if (given) {
      scenes.push_back(options.givenScenes[i]);
    } else {
      SceneGeneratorOptions generator = options.generator;
      generator.seed = options.generator.seed + i;
      scenes.push_back(generateScene(generator));
    }
    const Scene& scene = scenes.back();
    (void)scene.target();  // throws InvalidArgument when there is none
    models.push_back(options.pushModel ? options.pushModel(scene) : std::make_shared<DirectPushModel>());
    result.scenes.push_back({static_cast<int>(i), scene.planner.seed, scene.name,
                             static_cast<int>(scene.objects.size()), -1,
                             std::numeric_limits<double>::quiet_NaN()});
  }
  result.pushModel = models.front()->name();
  result.preparationSeconds = secondsSince(prepareStart);

  std::vector<SceneOutcome> outcomes(count);  // one slot per scene: order is the scene order
  std::mutex progressMutex;
  std::size_t runsDone = 0;
  const std::size_t runsTotal = count * options.primitives.size();
  auto onRunDone = [&] {
    if (!options.progress) return;
    const std::lock_guard lock(progressMutex);
    options.progress(++runsDone, runsTotal);
  };
  const auto runStart = std::chrono::steady_clock::now();
  detail::ParallelLoop(options.threads).run(count, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      outcomes[k] =
          runScene(options, scenes[k], static_cast<int>(indices[k]), models[k], onRunDone);
    }
  });
  result.runSeconds = secondsSince(runStart);

  for (std::size_t i = 0; i < count; ++i) {
    if (options.complexityPrimitive) {
      result.scenes[i].staticGrasps = outcomes[i].staticGrasps;
      result.scenes[i].complexity = sceneComplexity(outcomes[i].staticGrasps);
    }
    for (auto& run : outcomes[i].runs) result.runs.push_back(std::move(run));
  }
  return result;
}

}  // namespace clutterplan
