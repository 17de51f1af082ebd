// Grasp-evaluation benchmarks (issue 5, docs/benchmarks.md): time per evaluateGrasp call of
// each grasp policy over every candidate of a scene, with the push database's predictions, and
// the time to the first feasible candidate in the planner's shuffled order (one thread).
//
//   bench_planning [google-benchmark flags]
//
// Scenes: scenes/shelf.yaml (3 objects, walls), scenes/table_six.yaml (6 objects, open table) and
// table_six with uncertainty [0.01 m, 0.01 m, 5.7°] on every object and 10 samples each.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/planner.hpp"
#include "clutterplan/pushdb/cached_push_model.hpp"

namespace clutterplan {
namespace {

using bench::sourceRoot;

struct Policy {
  const char* name;
  bool targetMayMove;
  bool othersMayMove;
};
constexpr Policy kPolicies[] = {
    {"clutter", true, true}, {"push", true, false}, {"static", false, false}};

class PolicyPrimitive final : public PolicyGraspPrimitive {
 public:
  explicit PolicyPrimitive(const Policy& policy)
      : PolicyGraspPrimitive({policy.name,
                              "benchmark policy",
                              {.movesTarget = policy.targetMayMove,
                               .movesOthers = policy.othersMayMove,
                               .graspsTarget = true}}) {}
};

Scene withUncertainty(Scene scene) {
  for (auto& object : scene.objects) {
    object.uncertainty = PoseUncertainty{0.01, 0.01, degToRad(5.7)};
  }
  scene.planner.uncertaintySamples = 10;
  return scene;
}

// One scene with its push model and planning context, prepared once (tables built outside the
// timed loops, in a temporary cache directory removed at exit).
struct Fixture {
  std::string name;
  Scene scene;
  std::shared_ptr<const ObjectPushModel> model;
  std::unique_ptr<PlanningContext> context;
  std::vector<ActionCandidate> candidates;
};

struct Fixtures {
  std::filesystem::path cacheDir;
  std::unique_ptr<PushDatabase> database;
  std::vector<std::unique_ptr<Fixture>> all;

  Fixtures() {
    cacheDir = std::filesystem::temp_directory_path() /
               fmt::format("clutterplan-bench-planning-{}", ::getpid());
    database = std::make_unique<PushDatabase>(cacheDir);
    const auto root = sourceRoot();
    const Scene shelf = loadSceneFileOrThrow(root / "scenes" / "shelf.yaml");
    const Scene six = loadSceneFileOrThrow(root / "scenes" / "table_six.yaml");
    add("shelf", shelf);
    add("table_six", six);
    add("table_six_uncertain", withUncertainty(six));
  }
  ~Fixtures() {
    std::error_code ec;
    std::filesystem::remove_all(cacheDir, ec);
  }

  void add(std::string name, Scene scene) {
    auto f = std::make_unique<Fixture>();
    f->name = std::move(name);
    f->scene = std::move(scene);
    f->model = std::make_shared<CachedPushModel>(f->scene, *database);
    f->context = std::make_unique<PlanningContext>(f->scene, f->model);
    f->candidates = gridCandidates(f->scene);
    all.push_back(std::move(f));
  }
};

Fixtures& fixtures() {
  static Fixtures instance;
  return instance;
}

// Every candidate once per iteration. per_eval: mean time per evaluation; median_us: median over
// the candidates of one pass (rejections are often cheaper than the feasible ones).
void BM_Evaluate(benchmark::State& state, int sceneIndex, int policyIndex) {
  const Fixture& f = *fixtures().all[static_cast<std::size_t>(sceneIndex)];
  const Policy& p = kPolicies[policyIndex];
  const GraspPolicy policy =
      graspPolicyFrom(ParameterSet(graspParameters()), p.targetMayMove, p.othersMayMove);
  int feasible = 0;
  std::vector<double> seconds(f.candidates.size());  // of the last pass, for the median
  for (auto _ : state) {
    feasible = 0;
    for (std::size_t i = 0; i < f.candidates.size(); ++i) {
      const auto start = std::chrono::steady_clock::now();
      const ActionOutcome e = evaluateGrasp(*f.context, f.candidates[i], policy);
      seconds[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      feasible += e.feasible ? 1 : 0;
      benchmark::DoNotOptimize(e.action.pushDistance);
    }
  }
  std::nth_element(seconds.begin(), seconds.begin() + seconds.size() / 2, seconds.end());
  state.counters["median_us"] = 1e6 * seconds[seconds.size() / 2];
  const auto evaluations = static_cast<double>(state.iterations() * f.candidates.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(evaluations));
  state.counters["per_eval"] =
      benchmark::Counter(evaluations, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["candidates"] = static_cast<double>(f.candidates.size());
  state.counters["feasible"] = feasible;
}

// The planner's way: shuffled order, stop at the first feasible one, one thread.
void BM_TimeToFirst(benchmark::State& state, int sceneIndex, int policyIndex) {
  const Fixture& f = *fixtures().all[static_cast<std::size_t>(sceneIndex)];
  const PolicyPrimitive primitive(kPolicies[policyIndex]);
  PlanRequest request;
  request.evaluateAll = false;
  request.threads = 1;
  request.seed = f.scene.planner.seed;
  std::size_t evaluated = 0;
  bool found = false;
  for (auto _ : state) {
    const PlanResult result = runPlanner(primitive, *f.context, request);
    evaluated = result.evaluations.size();
    found = result.firstFeasible.has_value();
    benchmark::DoNotOptimize(result.feasibleCount);
  }
  state.counters["evaluated"] = static_cast<double>(evaluated);
  state.counters["found"] = found ? 1.0 : 0.0;
}

void registerAll() {
  const char* scenes[] = {"shelf", "table_six", "table_six_uncertain"};
  for (int s = 0; s < 3; ++s) {
    for (int p = 0; p < 3; ++p) {
      benchmark::RegisterBenchmark(
          fmt::format("BM_Evaluate/{}/{}", scenes[s], kPolicies[p].name).c_str(), BM_Evaluate, s, p)
          ->Unit(benchmark::kMillisecond);
    }
  }
  for (int s = 0; s < 3; ++s) {
    for (int p = 0; p < 3; ++p) {
      benchmark::RegisterBenchmark(
          fmt::format("BM_TimeToFirst/{}/{}", scenes[s], kPolicies[p].name).c_str(), BM_TimeToFirst,
          s, p)
          ->Unit(benchmark::kMicrosecond);
    }
  }
}

// Registered at start-up: the names are built from the scene and policy tables.
const bool kRegistered = (registerAll(), true);

}  // namespace
}  // namespace clutterplan

BENCHMARK_MAIN();
