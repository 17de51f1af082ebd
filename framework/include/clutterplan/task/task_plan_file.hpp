#pragma once
// The task-plan file `plan --task --out` writes and `check` reads: the scene, then a versioned
// `task_plan:` section with every step (what check replays) and the hand's executable trajectory
// in the world frame (what a robot runs). docs/task-planner.md, "Task-plan files".
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/io/diagnostics.hpp"
#include "clutterplan/task/task_planner.hpp"

namespace clutterplan {

/// The `task_plan.version` this build writes, and the only one it reads.
inline constexpr int kTaskPlanFileVersion = 1;

/// One command of the hand's trajectory. Poses are X_WH (the hand frame: mid palm front face, +x
/// the approach); the hand starts open, in the plane, at the first move's pose.
struct HandCommand {
  /// The kinds of command.
  enum class Kind {
    kMove,       ///< move the open hand in the plane, straight, to `X_WH` (translation, shorter turn)
    kPush,       ///< move in the plane straight along the hand's +x to `X_WH`, pushing what it meets
    kClose,      ///< close the fingers on what is between them
    kLift,       ///< raise the hand, and what it holds, above the scene
    kMoveAbove,  ///< move above the scene to over `X_WH`
    kPlace,      ///< lower the hand to the plane, setting what it holds down
    kOpen,       ///< open the fingers
    kLower,      ///< lower the open hand to the plane
  };
  Kind kind = Kind::kMove;    ///< what the hand does
  std::optional<Pose2> X_WH;  ///< for kMove, kPush and kMoveAbove
};

/// "move", "push", "close", "lift", "move_above", "place", "open", "lower".
CLUTTERPLAN_API const char* toString(HandCommand::Kind kind);
/// The kind a name of toString() stands for; nullopt for any other text.
CLUTTERPLAN_API std::optional<HandCommand::Kind> handCommandFromString(const std::string& text);

/// The plan as hand commands: per step, its transit (moves), its push, then: after a push the
/// back-out (a move); after a pick, close, lift, carry over the place pose, place, open, lift,
/// back over the rest pose and lower; after the final grasp, close and lift.
CLUTTERPLAN_API std::vector<HandCommand> handTrajectory(const TaskPlan& plan);

/// A task-plan file's content.
struct TaskPlanFile {
  int version = kTaskPlanFileVersion;  ///< `task_plan.version`
  Scene scene;                         ///< the scene the plan is for
  /// The steps and hand travel, as a replay needs them: each candidate's object, approach,
  /// offset and back-off (not its index or distance: the push is the step's push_distance), the
  /// predicted outcomes' final poses (no paths); `predicted` (the state after the plan) is not
  /// stored.
  TaskPlan plan;
  std::vector<HandCommand> trajectory;  ///< as written
};

/// The file's text: the scene (sceneToYaml), then `task_plan:` (version, hand_travel, steps,
/// trajectory).
CLUTTERPLAN_API std::string taskPlanFileToYaml(const Scene& scene, const TaskPlan& plan);

/// What loading a task-plan file gave: the file, or the errors that kept it from loading.
struct TaskPlanFileLoadResult {
  std::optional<TaskPlanFile> file;  ///< set only when it loaded without errors
  Diagnostics diagnostics;           ///< errors and warnings, located in the file
};

/// Reads and loads the task-plan file `file`; a file that cannot be read is a diagnostic.
CLUTTERPLAN_API TaskPlanFileLoadResult loadTaskPlanFile(const std::filesystem::path& file);
/// Loads a task-plan file's text `yaml`, named `displayName` in the diagnostics.
CLUTTERPLAN_API TaskPlanFileLoadResult loadTaskPlanFileString(const std::string& yaml,
                                                              const std::string& displayName);

/// Whether `file` holds a task plan (a `task_plan:` key at its top level, found without loading
/// the scene); false for any other file, and for one that cannot be read or parsed.
CLUTTERPLAN_API bool isTaskPlanFile(const std::filesystem::path& file);

}  // namespace clutterplan
