#pragma once
// What `clutterplan plan --task --json` prints (docs/cli.md, "plan --task"): one line.
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/task/task_check.hpp"
#include "clutterplan/task/task_planner.hpp"

namespace clutterplan {

/// `schema_version` of the task report; 2 added `uncertainty_samples` and gives a report without
/// a plan the same keys (`actions` 0, `hand_travel` and `time_to_first_plan_s` null).
inline constexpr int kTaskJsonSchemaVersion = 2;
/// `schema_version` of a task plan's check alone (`check --json` on a task-plan file).
inline constexpr int kTaskCheckJsonSchemaVersion = 1;

/// With `check`, its replays under "check": {"engine", "agrees", "position_tolerance",
/// "yaw_tolerance_deg", "replays": [{"object_pressures", "agrees", "target_grasped",
/// "disagreements"}]}.
CLUTTERPLAN_API std::string taskResultToJson(const Scene& scene, const TaskResult& result,
                                             const TaskPlanCheck* check = nullptr, int indent = -1);

/// A task plan's check alone (`check --json` on a task-plan file): schema_version, "mode":
/// "task", then the fields of taskResultToJson's "check".
CLUTTERPLAN_API std::string taskPlanCheckToJson(const TaskPlanCheck& check, int indent = -1);

/// Each object's pose after the plan under each pressure distribution (its nominal sample), and
/// whether the plan moved it: `predicted_final` in the JSON, the last lines of the text report.
struct FinalPose {
  std::string name;                                                ///< the object's name
  PressureDistribution pressure = PressureDistribution::kUniform;  ///< the distribution assumed
  Pose2 X_WO;          ///< the object's pose in the world after the plan
  bool moved = false;  ///< it differs from the scene's initial pose (by more than 1e-9 m or rad)
};
/// The FinalPose of each object under each of the scene's distributions in `state`, object-major;
/// an object with no nominal sample under a distribution is left out for it.
CLUTTERPLAN_API std::vector<FinalPose> finalPoses(const Scene& scene, const SceneState& state);

}  // namespace clutterplan
