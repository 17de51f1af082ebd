#pragma once
// `bench --task`: the task planner on dense shelves in the style of Papallas & Dogar (2020), N
// cylinders of 3 cm radius in a 0.59 × 0.60 m shelf walled on three sides, the target at the
// back, beside a single grasp primitive alone (docs/benchmarks.md, "The task planner").
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/experiments/bench_runner.hpp"
#include "clutterplan/scene/scene_generator.hpp"
#include "clutterplan/task/task_planner.hpp"

namespace clutterplan {

/// What runTaskStudy runs: shelves of every cylinder count, each planned by the task planner and
/// by a single primitive alone.
struct TaskStudyOptions {
  std::vector<int> cylinders = {10, 15, 20, 25};  ///< the target included
  int scenesPerCount = 20;                        ///< scene k of a count: seed + k
  std::uint64_t seed = 1;                         ///< seed of each count's first shelf
  /// What the task planner sequences (set up; at least one grasps the target).
  std::vector<std::shared_ptr<const ActionPrimitive>> primitives;
  /// The single-action baseline (set up; grasps the target), planned as `plan` does.
  std::shared_ptr<const ActionPrimitive> single;
  /// TaskRequest::maxActions, as the shelves' planner.task.max_actions.
  int maxActions = DenseShelfOptions{}.maxActions;
  double timeBudgetS = 10.0;  ///< TaskRequest::timeBudgetS [s]
  long nodeBudget = 200;      ///< TaskRequest::nodeBudget
  int threads = 1;            ///< per plan (one scene at a time: timings are the point)
  double pushClearance = TaskSettings{}.pushClearance;  ///< TaskRequest::pushClearance [m]
  BenchPushModelFactory pushModel;                      ///< empty: the engine
  /// Replays a found plan with a cross-checker (checkTaskPlan) and says whether it agrees;
  /// empty: no check column.
  std::function<bool(const Scene&, const TaskPlan&)> check;
  std::function<void(std::size_t done, std::size_t total)> progress;  ///< in scenes
};

/// One scene's outcome.
struct TaskStudyRun {
  int cylinders = 0;          ///< on the shelf, the target included
  std::uint64_t seed = 0;     ///< DenseShelfOptions::seed of the shelf
  bool singleSolved = false;  ///< the single primitive found a grasp
  double singleTimeS = 0.0;   ///< its planning time, wall [s]
  /// The single primitive found a grasp the hand reaches from its rest pose: the task planner
  /// with it alone and one action.
  bool singleReached = false;
  bool taskSolved = false;      ///< the task planner found a plan
  int actions = 0;              ///< of the task plan, 0 without
  double taskTimeS = 0.0;       ///< the task planner's time, wall [s]
  double taskFirstPlanS = 0.0;  ///< until its first plan (TaskResult::timeToFirstPlanS)
  long nodesExpanded = 0;       ///< TaskResult::nodesExpanded
  bool terminated = false;      ///< a budget cut the search (TaskResult::terminated)
  double handTravel = 0.0;      ///< of the task plan [m], 0 without
  /// Share of the task planner's push predictions the engine answered
  /// (PredictionCounts::fallbackShare).
  double fallbackShare = 0.0;
  std::optional<bool> agrees;  ///< the cross-check of a found plan, with a check
};

/// The runs of one cylinder count, summed up.
struct TaskStudyRow {
  int cylinders = 0;              ///< per shelf, the target included
  int scenes = 0;                 ///< shelves planned
  int singleSolved = 0;           ///< of them, solved by the single primitive
  int singleReached = 0;          ///< of them, by the single primitive with a reachable start
  int taskSolved = 0;             ///< of them, solved by the task planner
  double medianTaskTimeS = 0.0;   ///< over every scene, solved or not [s]
  double p90TaskTimeS = 0.0;      ///< 90th percentile of the same [s]
  double medianFirstPlanS = 0.0;  ///< over solved scenes: until the first plan [s] (0 for none)
  double meanActions = 0.0;       ///< over solved scenes
  int terminated = 0;             ///< scenes whose search a budget cut
  int checked = 0;                ///< found plans replayed by the cross-checker
  int agreed = 0;                 ///< of them, agreeing
};

/// What runTaskStudy measured.
struct TaskStudyResult {
  std::vector<TaskStudyRun> runs;  ///< count by count in the order asked for, then scene by scene
  std::vector<TaskStudyRow> rows;  ///< one per cylinder count
  std::string single;              ///< the baseline's name
  std::vector<std::string> primitives;  ///< the task planner's primitives, by name
  bool checked = false;                 ///< a check ran
  double seconds = 0.0;                 ///< the whole study, wall time [s]
};

/// Throws InvalidArgument for an empty count list, a count below 1, or missing primitives.
CLUTTERPLAN_API TaskStudyResult runTaskStudy(const TaskStudyOptions& options);

/// One CSV row per run, header included; `agrees` is empty for a run not cross-checked.
CLUTTERPLAN_API std::string taskStudyCsv(const TaskStudyResult& result);
/// One table row per cylinder count, under `command` (how it was run) and the study's time.
CLUTTERPLAN_API std::string taskStudyMarkdown(const TaskStudyResult& result,
                                              const std::string& command);

}  // namespace clutterplan
