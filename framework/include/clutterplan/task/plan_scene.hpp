#pragma once
// One planning query on a loaded scene, the way `clutterplan plan` and `bench` run it: pick the
// primitive, set it up with the scene's parameter values, prepare the push predictions, plan,
// and replay the plan with a cross-checker if asked. Problems with the request (an unknown
// plugin, a bad `planner.params` value) are diagnostics, located where the scene wrote them.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/io/diagnostics.hpp"
#include "clutterplan/planning/grasp_check.hpp"
#include "clutterplan/planning/planner.hpp"
#include "clutterplan/planning/plugin.hpp"
#include "clutterplan/task/task_check.hpp"
#include "clutterplan/task/task_planner.hpp"

namespace clutterplan {

/// A task plan instead of a single action: the scene's planner.task, with these overrides.
struct TaskOverrides {
  std::optional<int> maxActions;      ///< nullopt: the scene's planner.task.max_actions
  std::optional<double> timeBudgetS;  ///< [s]; nullopt: the scene's planner.task.time_budget_s
  long nodeBudget = 200;  ///< TaskRequest::nodeBudget
};

/// What planScene() is to do: one action or a task plan, how to search, the push predictions,
/// and an optional cross-check of the plan found.
struct ScenePlanRequest {
  std::string primitive;  ///< empty: the scene's planner.primitive (not with `task`)
  /// Plan a sequence with the task planner (planner.task.primitives) instead of one action.
  std::optional<TaskOverrides> task;
  bool evaluateAll = false;  ///< one action: evaluate every candidate (PlanRequest::evaluateAll)
  int threads = 1;           ///< planner worker threads (≥ 1)
  std::optional<std::uint64_t> seed;  ///< order of evaluation; default: the scene's planner.seed
  /// The push predictions, made only once the request has been validated (building push tables
  /// takes long; an error in the scene should not wait for it).
  std::function<std::shared_ptr<const ObjectPushModel>(const Scene&)> pushModel;
  std::string checker;  ///< non-empty: replay the plan with this checker
  CheckTolerance tolerance;   ///< how close the checker's replay must come to the prediction
  TerminationCondition stop;  ///< cuts the planning short
};

/// Why planScene did not plan.
enum class ScenePlanError {
  kNone,
  kInvalidInput,      ///< unknown primitive, or a parameter value the scene got wrong
  kUnknownChecker,    ///< the checker asked for is not loaded (a usage error: it came from options)
  kUnknownPrimitive,  ///< ScenePlanRequest::primitive is not loaded (a usage error, like the checker)
};

/// What planScene() found: its diagnostics, and unless error, the plan and its check.
struct CLUTTERPLAN_API ScenePlan {
  /// Errors (ScenePlanError), then warnings such as `planner.params` for a plugin that is not
  /// loaded (whose values nobody checks). A plugin that is not available is an error about no
  /// file (its message lists the available ones).
  Diagnostics diagnostics;
  ScenePlanError error = ScenePlanError::kNone;  ///< why it did not plan; kNone if it did
  std::optional<PlanResult> result;  ///< a single action's, unless error
  std::optional<TaskResult> task;    ///< instead, when the request asked for a task plan
  std::optional<GraspCheck> check;   ///< with a checker, when a single action was found
  std::optional<TaskPlanCheck> taskCheck;  ///< with a checker, when a task plan was found

  /// The single action found (PlanResult::plan()), nullptr without one or for a task plan.
  const ActionOutcome* plan() const { return result ? result->plan() : nullptr; }
};

/// Plans `scene` (loaded from `sceneFile`, named in unlocated diagnostics) with the primitives and
/// checkers of `registry`. Throws InvalidArgument if the request has no pushModel.
CLUTTERPLAN_API ScenePlan planScene(const Scene& scene, const std::string& sceneFile,
                                    const PluginRegistry& registry,
                                    const ScenePlanRequest& request);

}  // namespace clutterplan
