#pragma once
// What `clutterplan plan --task --json` prints (docs/cli.md, "plan --task"): one line, schema
// version 1.
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/task/task_check.hpp"
#include "clutterplan/task/task_planner.hpp"

namespace clutterplan {

/// With `check`, its replays under "check": {"engine", "agrees", "replays": [{"object_pressures",
/// "agrees", "target_grasped", "disagreements"}]}.
CLUTTERPLAN_API std::string taskResultToJson(const Scene& scene, const TaskResult& result,
                                             const TaskPlanCheck* check = nullptr, int indent = -1);

/// A task plan's check alone (`check --json` on a task-plan file): schema_version 1, "mode":
/// "task", then the fields of taskResultToJson's "check".
CLUTTERPLAN_API std::string taskPlanCheckToJson(const TaskPlanCheck& check, int indent = -1);

/// Each object's pose after the plan under each pressure distribution (its nominal sample), and
/// whether the plan moved it: `predicted_final` in the JSON, the last lines of the text report.
struct FinalPose {
  std::string name;
  PressureDistribution pressure = PressureDistribution::kUniform;
  Pose2 X_WO;
  bool moved = false;
};
CLUTTERPLAN_API std::vector<FinalPose> finalPoses(const Scene& scene, const SceneState& state);

}  // namespace clutterplan
