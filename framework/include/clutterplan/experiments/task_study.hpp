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
#include "clutterplan/task/task_planner.hpp"

namespace clutterplan {

struct TaskStudyOptions {
  std::vector<int> cylinders = {10, 15, 20, 25};  ///< the target included
  int scenesPerCount = 20;                        ///< scene k of a count: seed + k
  std::uint64_t seed = 1;
  /// What the task planner sequences (set up; at least one grasps the target).
  std::vector<std::shared_ptr<const ActionPrimitive>> primitives;
  /// The single-action baseline (set up; grasps the target), planned as `plan` does.
  std::shared_ptr<const ActionPrimitive> single;
  int maxActions = 3;
  double timeBudgetS = 10.0;
  long nodeBudget = 200;
  int threads = 1;                  ///< per plan (one scene at a time: timings are the point)
  BenchPushModelFactory pushModel;  ///< empty: the engine
  /// Replays a found plan with a cross-checker (checkTaskPlan) and says whether it agrees;
  /// empty: no check column.
  std::function<bool(const Scene&, const TaskPlan&)> check;
  std::function<void(std::size_t done, std::size_t total)> progress;  ///< in scenes
};

/// One scene's outcome.
struct TaskStudyRun {
  int cylinders = 0;
  std::uint64_t seed = 0;
  bool singleSolved = false;
  double singleTimeS = 0.0;
  bool taskSolved = false;
  int actions = 0;  ///< of the task plan, 0 without
  double taskTimeS = 0.0;
  double taskFirstPlanS = 0.0;  ///< until its first plan (TaskResult::timeToFirstPlanS)
  long nodesExpanded = 0;
  bool terminated = false;
  double handTravel = 0.0;
  double fallbackShare = 0.0;
  std::optional<bool> agrees;  ///< the cross-check of a found plan, with a check
};

struct TaskStudyRow {
  int cylinders = 0;
  int scenes = 0;
  int singleSolved = 0;
  int taskSolved = 0;
  double medianTaskTimeS = 0.0;  ///< over every scene, solved or not
  double p90TaskTimeS = 0.0;
  double medianFirstPlanS = 0.0;  ///< over solved scenes: until the first plan
  double meanActions = 0.0;       ///< over solved scenes
  int terminated = 0;             ///< scenes whose search a budget cut
  int checked = 0;                ///< found plans replayed by the cross-checker
  int agreed = 0;                 ///< of them, agreeing
};

struct TaskStudyResult {
  std::vector<TaskStudyRun> runs;
  std::vector<TaskStudyRow> rows;  ///< one per cylinder count
  std::string single;              ///< the baseline's name
  std::vector<std::string> primitives;
  bool checked = false;  ///< a check ran
  double seconds = 0.0;
};

/// Throws InvalidArgument for an empty count list, a count below 1, or missing primitives.
CLUTTERPLAN_API TaskStudyResult runTaskStudy(const TaskStudyOptions& options);

CLUTTERPLAN_API std::string taskStudyCsv(const TaskStudyResult& result);
CLUTTERPLAN_API std::string taskStudyMarkdown(const TaskStudyResult& result,
                                              const std::string& command);

}  // namespace clutterplan
