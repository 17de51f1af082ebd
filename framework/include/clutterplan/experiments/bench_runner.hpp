#pragma once
// The paper's Section III experiment: random scenes, every primitive with the same search space
// on every scene, all feasible grasps counted and the time to the first feasible one measured in
// the planner's random order. Results do not depend on the thread count (scenes run in parallel,
// each primitive on one thread, every random choice from the seed).
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/planner.hpp"
#include "clutterplan/scene/scene_generator.hpp"

namespace clutterplan {

/// Predicted vs simulated final pose of one object that moved (in the prediction or the replay),
/// under one pressure distribution.
struct BenchObjectError {
  std::string object;  ///< its name in the scene
  /// The pressure distribution it rested with in the compared prediction and replay.
  PressureDistribution pressure = PressureDistribution::kUniform;
  bool target = false;         ///< it is the scene's target
  double positionError = 0.0;  ///< [m]
  double yawErrorDeg = 0.0;    ///< [deg]
  bool yawChecked = true;      ///< false for discs, whose yaw does not change the footprint
};

/// A cross-checker's verdict on one planned grasp (the Box2D replay, `bench --check`).
struct BenchCheckVerdict {
  bool targetGrasped = false;  ///< the replay ends with the target between the closed fingers
  bool agrees = false;         ///< the replay agrees with the planner's prediction
  int contacts = 0;            ///< object–object and object–obstacle contacts in the replay
  int perturbedDraws = 0;      ///< replays on drawn true poses (bench --perturb K), 0 without
  int perturbedSucceeded = 0;  ///< of them, those that succeeded (PerturbationCheck)
  /// Every object the prediction or the replay moved, once per pressure distribution replayed.
  std::vector<BenchObjectError> movedObjects;
};

/// The differential check of one run (`bench --differential`): every candidate evaluated again
/// with the quasi-static engine predicting every push (DirectPushModel), verdict against verdict.
struct BenchDifferential {
  int engineFeasible = 0;   ///< candidates the engine's predictions make feasible
  int acceptedWrongly = 0;  ///< feasible with the run's predictions, not with the engine's
  int missed = 0;           ///< feasible with the engine's, not with the run's
};

/// Replays the plan of a run (PlanResult::plan() is never null when called). Called from the
/// runner's worker threads, so it must be safe to call concurrently; nullopt leaves the row's
/// check cells empty.
using BenchCheck = std::function<std::optional<BenchCheckVerdict>(const Scene&, const PlanResult&)>;

/// Push predictions for one scene (the database or the engine); called once per scene, in scene
/// order, before anything is timed.
using BenchPushModelFactory = std::function<std::shared_ptr<const ObjectPushModel>(const Scene&)>;

/// One of `count` interleaved parts of a benchmark (`bench --shard K/N`, with index K − 1): the
/// scenes whose index i has i mod count = index. Scene i is the same scene in every part, so the
/// parts merge into the single run (mergeBenchParts).
struct BenchShard {
  int index = 0;  ///< 0-based, below `count`
  int count = 1;  ///< parts of the benchmark (1: the whole of it)
};

/// What runBench runs: which scenes, which primitives on them, and the optional checks.
struct BenchOptions {
  int scenes = 100;  ///< scenes to generate (≥ 1 without givenScenes)
  /// Scene i is generateScene(generator) with seed generator.seed + i (so `clutterplan generate
  /// --seed S+i` with the same objects, area and --shelf writes it).
  SceneGeneratorOptions generator;
  /// When not empty: these scenes instead of generated ones (`scenes` and `generator` unused);
  /// each one's planner.seed orders its candidates.
  std::vector<Scene> givenScenes;
  std::vector<std::shared_ptr<const ActionPrimitive>> primitives;  ///< one row per scene each
  /// Defines complexity (the paper: static_grasp). Reused when it is also in `primitives`,
  /// otherwise evaluated on every candidate for the complexity alone. Null: complexity is NaN.
  std::shared_ptr<const ActionPrimitive> complexityPrimitive;
  int threads = 1;                  ///< scenes evaluated at once (≥ 1)
  BenchPushModelFactory pushModel;  ///< empty: the quasi-static engine (DirectPushModel)
  BenchCheck check;                 ///< empty: no check columns
  /// Also evaluate every candidate with the engine and compare verdicts (BenchRun::differential;
  /// slow: the engine predicts every push).
  bool differential = false;
  BenchShard shard;  ///< the part of the scenes to run (default: all of them)
  /// Progress in runs (scene × primitive) done of total; called from one thread at a time.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// One primitive on one scene.
struct BenchRun {
  int scene = 0;  ///< index, 0-based
  std::string primitive;  ///< ActionPrimitive::name()
  int candidates = 0;  ///< size of the search space (the same for every primitive)
  // All candidates evaluated (the planner's --all):
  int graspsEvaluated = 0;                ///< candidates the full pass evaluated (all of them)
  int graspsFeasible = 0;                 ///< of them, the feasible ones
  double timePerEvaluationS = 0.0;        ///< mean of individually timed evaluations
  std::map<std::string, int> rejections;  ///< reason code → count
  long predictions = 0;                   ///< object pushes predicted over all candidates
  long fallbacks = 0;                     ///< of them, answered by the engine (PlanResult::counts)
  // The paper's way: shuffled order, stop at the first feasible one:
  int evaluatedToFirst = 0;  ///< evaluations up to and including the first feasible (or all)
  bool found = false;        ///< that run found a feasible grasp
  double timeToFirstS = 0.0;  ///< PlanResult::timeToFirstS of that run, one thread
  /// The check of the grasp that run found (BenchOptions::check); empty without a check, without
  /// a grasp, or when the check returned nullopt.
  std::optional<BenchCheckVerdict> check;
  std::optional<BenchDifferential> differential;  ///< set with BenchOptions::differential
};

/// One scene of a benchmark, as the runs used it.
struct BenchScene {
  /// Index among the benchmark's scenes, 0-based (BenchRun::scene): the position in
  /// BenchResult::scenes, except in a shard, which holds every BenchShard::count-th scene.
  int index = 0;
  std::uint64_t seed = 0;   ///< its planner.seed (the generator's seed for a generated scene)
  std::string name;         ///< Scene::name
  int objects = 0;          ///< movable objects, the target included (obstacles not counted)
  int staticGrasps = -1;    ///< grasps the complexity primitive found; −1 without one
  double complexity = 0.0;  ///< sceneComplexity(staticGrasps), NaN without one
};

/// What runBench measured: the scenes, one BenchRun per scene × primitive, and what it cost.
struct BenchResult {
  std::vector<BenchScene> scenes;       ///< in scene order
  std::vector<std::string> primitives;  ///< in the order asked for
  std::vector<BenchRun> runs;           ///< scene-major, primitives in that order
  bool checked = false;                 ///< a check callback was given (check columns exist)
  bool differential = false;            ///< BenchOptions::differential (differential columns exist)
  SceneGeneratorOptions generator;      ///< the first scene's seed in generator.seed
  int threads = 1;                      ///< BenchOptions::threads
  std::string pushModel;            ///< ObjectPushModel::name() of the predictions
  double preparationSeconds = 0.0;  ///< generating scenes, loading or building push tables
  double runSeconds = 0.0;          ///< evaluating, wall time
  BenchShard shard;                 ///< BenchOptions::shard: which part of the scenes this holds
  int sceneCount = 0;               ///< scenes of the whole benchmark (all shards)

  /// The run of `primitives[primitive]` on `scenes[scene]` (indices, unchecked).
  const BenchRun& run(std::size_t scene, std::size_t primitive) const {
    return runs[scene * primitives.size() + primitive];
  }
};

/// Runs the experiment. Throws InvalidArgument for bad options (no primitive, no scene, threads
/// < 1, a scene the generator cannot place, a given scene without a target).
CLUTTERPLAN_API BenchResult runBench(const BenchOptions& options);

}  // namespace clutterplan
