#pragma once
// `bench --task`: the task planner on dense shelves beside a single grasp primitive alone
// (task.csv, task.md).
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "clutterplan/experiments/task_study.hpp"
#include "clutterplan/planning/grasp_check.hpp"
#include "plugin_options.hpp"
#include "push_model_options.hpp"

namespace clutterplan::app {

struct TaskBenchOptions {
  bool enabled = false;
  std::vector<int> cylinders = {10, 15, 20, 25};
  int scenes = 20;
  std::vector<std::string> primitives = {"clutter_grasp", "push"};
  std::string single = "clutter_grasp";
  int maxActions = TaskStudyOptions{}.maxActions;
  double timeBudgetS = 10.0;
  long nodeBudget = 200;
  int threads = 1;  ///< per task plan (TaskRequest::threads); the plans are the same for any count
  double pushClearance = TaskSettings{}.pushClearance;  ///< TaskRequest::pushClearance [m]
};

void addTaskBenchOptions(CLI::App& command, TaskBenchOptions& options);

/// With `checker` non-empty, every found plan is replayed by it (checkTaskPlan, default
/// parameters, `tolerance`).
int runTaskBenchCommand(const TaskBenchOptions& options, std::uint64_t seed, const std::string& out,
                        bool noProgress, const PluginOptions& plugins,
                        const PushModelOptions& models, const std::string& checker,
                        const CheckTolerance& tolerance);

}  // namespace clutterplan::app
