#include "bench_fixture.hpp"

#include <map>

#include "clutterplan/pushdb/cached_push_model.hpp"

namespace clutterplan::testing {

std::vector<std::shared_ptr<const ActionPrimitive>> graspPolicies() {
  return {
      std::make_shared<PolicyGraspPrimitive>(
          PrimitiveInfo{"clutter_grasp",
                        "test",
                        {.movesTarget = true, .movesOthers = true, .graspsTarget = true}}),
      std::make_shared<PolicyGraspPrimitive>(PrimitiveInfo{
          "push_grasp", "test", {.movesTarget = true, .movesOthers = false, .graspsTarget = true}}),
      std::make_shared<PolicyGraspPrimitive>(
          PrimitiveInfo{"static_grasp",
                        "test",
                        {.movesTarget = false, .movesOthers = false, .graspsTarget = true}})};
}

BenchOptions smallBenchOptions(int threads) {
  static auto database = std::make_shared<PushDatabase>(defaultPushCacheDir());
  BenchOptions options;
  options.scenes = 3;
  options.generator.seed = 11;
  options.primitives = graspPolicies();
  options.complexityPrimitive = options.primitives.back();
  options.threads = threads;
  options.pushModel = [](const Scene& scene) { return std::make_shared<CachedPushModel>(scene, *database); };
  return options;
}

const BenchResult& smallBench(int threads) {
  static std::map<int, BenchResult> results;
  auto it = results.find(threads);
  if (it == results.end()) it = results.emplace(threads, runBench(smallBenchOptions(threads))).first;
  return it->second;
}

}  // namespace clutterplan::testing
