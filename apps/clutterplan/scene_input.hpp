#pragma once
#include <filesystem>
#include <optional>

#include "clutterplan/io/plan_output.hpp"
#include "clutterplan/io/push_file.hpp"
#include "clutterplan/scene/scene.hpp"
#include "clutterplan/task/task_plan_file.hpp"

namespace clutterplan::app {

/// Loads a scene, printing every diagnostic (errors and warnings) to stderr. nullopt on error.
std::optional<Scene> loadSceneReporting(const std::filesystem::path& file);
/// The same for a push file (scene + `push:`) and a plan file (scene + `plan:`).
std::optional<PushFile> loadPushFileReporting(const std::filesystem::path& file);
std::optional<PlanFile> loadPlanFileReporting(const std::filesystem::path& file);
std::optional<TaskPlanFile> loadTaskPlanFileReporting(const std::filesystem::path& file);

/// Any file that holds a scene: a scene file, or a push, plan or task-plan file, each loaded whole
/// with its own loader (so its section is checked too). `kind` names it for messages ("scene",
/// "push file", "plan file", "task-plan file"); the section's content is set for the others.
struct AnySceneFile {
  Scene scene;
  std::string kind;
  std::optional<PushSpec> push;
  std::optional<PlannedAction> grasp;
  std::optional<TaskPlan> task;
};
std::optional<AnySceneFile> loadAnySceneFileReporting(const std::filesystem::path& file);

/// Writes text to `path` atomically, or to stdout when path is "-".
void writeOutput(const std::string& path, const std::string& content);

}  // namespace clutterplan::app
