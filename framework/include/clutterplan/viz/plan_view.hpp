#pragma once
// `clutterplan view`: a scene, a push, a plan or a task plan as one self-contained HTML page (no
// network, no external scripts or fonts) that plays it: the hand moves along its transits and
// pushes, the objects move as predicted under each pressure distribution (selectable), beside the
// cross-checker's replay when there is one; a time slider, play/pause, names and poses on hover,
// a legend, and the plan's rejection map as a layer (docs/viewer.md).
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/parameters.hpp"
#include "clutterplan/planning/plan_checker.hpp"
#include "clutterplan/planning/planner.hpp"
#include "clutterplan/task/task_planner.hpp"

namespace clutterplan {

/// What to show: a scene alone, or with one of a push, a grasp or a task plan.
struct ViewContent {
  std::optional<ScenePushRequest> push;  ///< a push file's push
  std::optional<PlannedAction> grasp;    ///< a plan file's, or the plan of a scene
  std::optional<TaskPlan> task;          ///< a task-plan file's
  /// Every evaluated candidate of the scene (evaluateAll), for the rejection-map layer.
  std::optional<PlanResult> candidates;
};

/// The cross-checker whose replay is shown beside the prediction (`view --check`).
struct ViewReplay {
  const PlanChecker* checker = nullptr;      ///< replays every push shown; not owned
  const ParameterSet* parameters = nullptr;  ///< the checker's parameter values; not owned
};

/// The page. `model` predicts every push shown; `title` heads it (the file viewed).
CLUTTERPLAN_API std::string renderViewHtml(const Scene& scene, const ViewContent& content,
                                           const ObjectPushModel& model,
                                           const std::optional<ViewReplay>& replay,
                                           const std::string& title);

}  // namespace clutterplan
