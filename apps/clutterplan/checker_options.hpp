#pragma once
// The options and steps every command that cross-checks shares (`check`, `plan --check`,
// `simulate --engine`): which checker, its parameters from the scene, the agreement tolerance, and
// the human-readable report.
#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>

#include "clutterplan/planning/grasp_check.hpp"
#include "clutterplan/planning/plugin.hpp"
#include "clutterplan/task/task_check.hpp"

namespace clutterplan::app {

struct CheckerOptions {
  std::string checker = "box2d";
  CheckTolerance tolerance;
};

/// Adds `--checker NAME`, `--position-tolerance M` and `--yaw-tolerance DEG` to `command`.
std::shared_ptr<CheckerOptions> addCheckerOptions(CLI::App& command);

/// A checker ready to run: the instance and its parameters (declared defaults, overridden by the
/// scene's `planner.params.<checker>`).
struct ReadyChecker {
  std::shared_ptr<PlanChecker> checker;
  ParameterSet parameters;
};

/// Whether checker `name` is loaded; if not, logs an error listing the available checkers and
/// the load problems of a library that would have provided it (callers exit with kUsageError).
bool checkerAvailableReporting(const PluginRegistry& registry, const std::string& name);

/// The available checker `name` with the scene's parameters, or nullopt after printing the
/// located parameter errors (callers exit with kInvalidInput).
std::optional<ReadyChecker> prepareCheckerReporting(const PluginRegistry& registry,
                                                    const std::string& name, const Scene& scene);

/// The report `check` prints: the verdict, then per pressure distribution the contacts and every
/// object's predicted and simulated final pose.
void printCheckSummary(const GraspCheck& check);

/// The report of a whole task plan's replays: how many agree, and every disagreement.
void printTaskCheck(const TaskPlanCheck& check);

}  // namespace clutterplan::app
