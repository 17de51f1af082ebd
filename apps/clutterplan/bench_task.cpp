#include "bench_task.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

#include "checker_options.hpp"
#include "clutterplan/core/atomic_file.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/experiments/task_study.hpp"
#include "clutterplan/io/scene_limits.hpp"
#include "clutterplan/task/task_check.hpp"
#include "progress_bar.hpp"

namespace clutterplan::app {

void addTaskBenchOptions(CLI::App& command, TaskBenchOptions& options) {
  command.add_flag("--task", options.enabled,
                   "Instead of the benchmark: the task planner on dense shelves of cylinders, "
                   "beside a single grasp primitive");
  command
      .add_option("--task-cylinders", options.cylinders,
                  "Cylinders per shelf (the target included)")
      ->delimiter(',')
      ->capture_default_str();
  command.add_option("--task-scenes", options.scenes, "Shelves per cylinder count")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  command
      .add_option("--task-primitives", options.primitives, "Primitives the task planner sequences")
      ->delimiter(',')
      ->capture_default_str();
  command
      .add_option("--task-single", options.single, "The single grasp primitive it is compared with")
      ->capture_default_str();
  command.add_option("--max-actions", options.maxActions, "Most actions per task plan")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  command.add_option("--time-budget", options.timeBudgetS, "Wall-clock budget per task plan [s]")
      ->check(CLI::Range(0.001, 3600.0))
      ->capture_default_str();
  command.add_option("--node-budget", options.nodeBudget, "Most states expanded per task plan")
      ->check(CLI::Range(1L, 100000L))
      ->capture_default_str();
  command
      .add_option("--task-threads", options.threads,
                  "Threads per task plan, one shelf at a time (the plans are the same for any "
                  "count; default 1: single-thread timings)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  command
      .add_option("--task-push-clearance", options.pushClearance,
                  "Metres pushed objects keep from what they did not start that close to, in "
                  "every action a later one builds on (planner.task.push_clearance)")
      ->check(CLI::Range(0.0, limits::kMaxPushClearance))
      ->capture_default_str();
}

int runTaskBenchCommand(const TaskBenchOptions& o, std::uint64_t seed, const std::string& out,
                        bool noProgress, const PluginOptions& plugins,
                        const PushModelOptions& models, const std::string& checkerName,
                        const CheckTolerance& tolerance) {
  const PluginRegistry registry = loadPluginRegistry(plugins);
  std::shared_ptr<const PlanChecker> checker;
  if (!checkerName.empty()) {
    if (!checkerAvailableReporting(registry, checkerName)) return toInt(ExitCode::kUsageError);
    checker = registry.createChecker(checkerName);
  }
  TaskStudyOptions study;
  study.single = createGraspPrimitiveReporting(registry, o.single);
  if (!study.single) return toInt(ExitCode::kUsageError);
  for (const auto& name : o.primitives) {
    auto primitive = createPrimitiveReporting(registry, name);
    if (!primitive) return toInt(ExitCode::kUsageError);
    study.primitives.push_back(std::move(primitive));
  }
  study.cylinders = o.cylinders;
  study.scenesPerCount = o.scenes;
  study.seed = seed;
  study.maxActions = o.maxActions;
  study.timeBudgetS = o.timeBudgetS;
  study.nodeBudget = o.nodeBudget;
  study.threads = o.threads;
  study.pushClearance = o.pushClearance;
  if (checker) {
    const auto parameters = std::make_shared<ParameterSet>(checker->parameters());
    study.check = [checker, parameters, tolerance](const Scene& scene, const TaskPlan& plan) {
      return checkTaskPlan(*checker, *parameters, scene, plan, tolerance).agrees();
    };
  }
  auto stats = std::make_shared<PushModelStats>();
  study.pushModel = makePushModelFactory(models, stats);
  auto bar = std::make_shared<ProgressBar>(ProgressBar::wanted(noProgress));
  bar->label("task");
  study.progress = [bar](std::size_t done, std::size_t total) { bar->update(done, total); };
  TaskStudyResult result;
  try {
    result = runTaskStudy(study);
  } catch (const InvalidArgument& e) {
    bar->clear();
    spdlog::error("{}", e.what());
    return toInt(ExitCode::kInvalidInput);
  }
  bar->clear();
  const TaskBenchOptions defaults;
  std::string command = fmt::format("clutterplan bench --task --task-cylinders {} --task-scenes {}",
                                    fmt::join(o.cylinders, ","), o.scenes);
  if (o.primitives != defaults.primitives) {
    command += fmt::format(" --task-primitives {}", fmt::join(o.primitives, ","));
  }
  if (o.single != defaults.single) command += " --task-single " + o.single;
  if (o.maxActions != defaults.maxActions)
    command += fmt::format(" --max-actions {}", o.maxActions);
  if (o.timeBudgetS != defaults.timeBudgetS)
    command += fmt::format(" --time-budget {}", o.timeBudgetS);
  if (o.nodeBudget != defaults.nodeBudget)
    command += fmt::format(" --node-budget {}", o.nodeBudget);
  if (o.threads != defaults.threads) command += fmt::format(" --task-threads {}", o.threads);
  if (o.pushClearance != defaults.pushClearance)
    command += fmt::format(" --task-push-clearance {}", o.pushClearance);
  if (seed != 1) command += fmt::format(" --seed {}", seed);
  if (checker) command += " --check";
  const std::filesystem::path dir(out);
  std::filesystem::create_directories(dir);
  for (const auto& [name, content] :
       {std::pair<const char*, std::string>{"task.csv", taskStudyCsv(result)},
        {"task.md", taskStudyMarkdown(result, command)}}) {
    writeFileAtomically(dir / name, content);
    spdlog::info("wrote {}", (dir / name).string());
  }
  std::cout << fmt::format("task: {} shelves in {:.1f} s ({})\n", result.runs.size(),
                           result.seconds, stats->describe());
  for (const auto& r : result.rows) {
    std::cout << fmt::format(
        "  {:>3} cylinders: {} alone {:>3}/{} ({} reached), task planner {:>3}/{}, median "
        "{:.3f} s, 90th pct. {:.3f} s, first plan {:.3f} s, {:.2f} actions{}\n",
        r.cylinders, result.single, r.singleSolved, r.scenes, r.singleReached, r.taskSolved,
        r.scenes, r.medianTaskTimeS, r.p90TaskTimeS, r.medianFirstPlanS, r.meanActions,
        checker ? fmt::format(", {}/{} agree in the replay", r.agreed, r.checked) : "");
  }
  return toInt(ExitCode::kSuccess);
}

}  // namespace clutterplan::app
