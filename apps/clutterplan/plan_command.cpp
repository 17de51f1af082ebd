#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "checker_options.hpp"
#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/io/plan_output.hpp"
#include "clutterplan/task/plan_scene.hpp"
#include "clutterplan/task/task_json.hpp"
#include "clutterplan/task/task_plan_file.hpp"
#include "clutterplan/viz/plan_svg.hpp"
#include "clutterplan/viz/task_plan_svg.hpp"
#include "command.hpp"
#include "plugin_options.hpp"
#include "push_model_options.hpp"
#include "scene_input.hpp"
#include "threads_option.hpp"

namespace clutterplan::app {
namespace {

struct PlanOptions {
  std::string scene;
  std::string primitive;
  bool all = false;
  bool json = false;
  std::string svg;
  std::string out;
  std::optional<std::uint64_t> seed;
  int threads = allHardwareThreads();
  bool check = false;
  bool task = false;
  std::optional<int> maxActions;
  std::optional<double> timeBudget;
  long nodeBudget = 200;
};

void printSummary(const Scene& scene, const PlanResult& result) {
  const ActionOutcome* outcome = result.plan();
  const PlannedAction* plan = outcome ? &outcome->action : nullptr;
  std::cout << fmt::format(
      "{} in '{}': {} of {} candidates evaluated, {} feasible{}, {:.1f} us "
      "per evaluation\n",
      result.primitive, scene.name, result.evaluations.size(), result.candidates,
      result.feasibleCount,
      plan ? fmt::format(", {:.3f} ms to the first", result.timeToFirstS * 1e3) : std::string(),
      result.timePerEvaluationS * 1e6);
  if (plan) {
    const Pose2& X = plan->X_WH_start;
    std::cout << fmt::format("grasp: approach {:g} deg, lateral offset {:.3f} m, start [{:.4f}, "
                             "{:.4f}, {:.1f}], push {:.3f} m\n",
                             plan->candidate.approachDeg, plan->candidate.lateralOffset, X.x(), X.y(),
                             X.yawDegrees(), plan->pushDistance);
    for (const auto& o : plan->predicted) {
      if (!o.moved) continue;
      std::cout << fmt::format("  moves '{}' ({}): [{:.4f}, {:.4f}, {:.1f}] -> [{:.4f}, {:.4f}, {:.1f}]\n",
                               o.name, toString(o.pressure), o.initial.x(), o.initial.y(),
                               o.initial.yawDegrees(), o.final.x(), o.final.y(), o.final.yawDegrees());
    }
  } else {
    std::cout << "no feasible grasp\n";
  }
  for (const auto& [code, count] : result.rejections) {
    std::cout << fmt::format("  rejected {:>4}: {}\n", count, code);
  }
}

std::string poseText(const Pose2& X) {
  return fmt::format("[{:.4f}, {:.4f}, {:.1f}]", X.x(), X.y(), X.yawDegrees());
}

void printStep(const Scene& scene, std::size_t i, const TaskStep& step) {
  const PlannedAction& a = step.action;
  std::cout << fmt::format(
      "{}. {} '{}': transit of {} waypoint{}, start {}, approach {:g} deg, push {:.3f} m{}\n",
      i + 1, a.primitive, scene.objects[a.candidate.object].name, step.transit.size(),
      step.transit.size() == 1 ? "" : "s", poseText(a.X_WH_start), a.candidate.approachDeg,
      a.pushDistance, step.backOut > 0 ? fmt::format(", back out {:.3f} m", step.backOut) : "");
  if (a.X_WH_place) {
    std::cout << fmt::format(
        "   lifted, carried above the scene and set down with the hand at {}\n",
        poseText(*a.X_WH_place));
  }
}

void printTaskSummary(const Scene& scene, const TaskResult& result) {
  std::cout << fmt::format(
      "task plan in '{}': {} after {} state{} expanded, {} evaluations, "
      "{:.3f} s{}\n",
      scene.name,
      result.plan ? fmt::format("{} action{}", result.plan->steps.size(),
                                result.plan->steps.size() == 1 ? "" : "s")
                  : "none",
      result.nodesExpanded, result.nodesExpanded == 1 ? "" : "s", result.evaluations,
      result.planningTimeS, result.terminated ? " (budget ran out)" : "");
  if (result.plan) {
    for (std::size_t i = 0; i < result.plan->steps.size(); ++i) {
      printStep(scene, i, result.plan->steps[i]);
    }
    std::cout << fmt::format("hand travel {:.3f} m\n", result.plan->handTravel);
    for (const auto& f : finalPoses(scene, result.plan->predicted)) {
      if (!f.moved) continue;
      std::cout << fmt::format("  ends '{}' ({}): {}\n", f.name, toString(f.pressure),
                               poseText(f.X_WO));
    }
    return;
  }
  const TaskExplanation& e = result.explanation;
  std::cout << e.summary << "\n";
  for (const auto& [code, count] : e.graspRejections) {
    std::cout << fmt::format("  grasps rejected {:>4}: {}\n", count, code);
  }
  for (const auto& b : e.blockers) {
    std::cout << fmt::format("  '{}' blocks {} grasp{}\n", scene.objects[b.object].name,
                             b.graspsBlocked, b.graspsBlocked == 1 ? "" : "s");
    for (const auto& [primitive, t] : b.tried) {
      std::cout << fmt::format("    {}: {} tried, {} feasible, {} without a transit{}\n", primitive,
                               t.evaluated, t.feasible, t.noTransit,
                               t.example.empty() ? "" : "; e.g. " + t.example);
    }
  }
  if (!e.bestPartial.empty()) {
    std::cout << fmt::format("closest: {} action{}, after which {} grasps are still blocked\n",
                             e.bestPartial.size(), e.bestPartial.size() == 1 ? "" : "s",
                             e.bestPartialBlocked);
    for (std::size_t i = 0; i < e.bestPartial.size(); ++i) printStep(scene, i, e.bestPartial[i]);
  }
}

// What --task does not do yet, refused before any work.
std::optional<std::string> unsupportedWithTask(const PlanOptions& o) {
  if (o.all) return "--all";
  if (!o.primitive.empty()) return "--primitive (list them in planner.task.primitives)";
  return std::nullopt;
}

}  // namespace

void registerPlanCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("plan", "Plan a grasp through clutter with an action primitive");
  addVersionFlag(*command);
  auto options = std::make_shared<PlanOptions>();
  command->add_option("SCENE", options->scene, "Scene file (YAML)")->required();
  command->add_option("--primitive", options->primitive,
                      "Action primitive (default: the scene's planner.primitive, else clutter_grasp)");
  command->add_flag("--all", options->all, "Evaluate every candidate, not only up to the first feasible");
  command->add_flag("--json", options->json, "Print the result as one JSON object");
  command->add_option("--svg", options->svg, "Draw the plan (and with --all every rejection) into this SVG file");
  command->add_option("--out", options->out, "Write the plan (scene + chosen grasp) as YAML for `check`");
  command->add_option("--seed", options->seed, "Seed of the evaluation order (default: the scene's planner.seed)");
  addThreadsOption(
      *command, options->threads,
      "Worker threads (default: every hardware thread; the plan does not depend on it)");
  command->add_flag("--task", options->task,
                    "Plan a sequence of actions that ends with the target grasped "
                    "(planner.task; docs/task-planner.md)");
  command
      ->add_option("--max-actions", options->maxActions,
                   "With --task: most actions, the final grasp included (default: "
                   "planner.task.max_actions)")
      ->check(CLI::Range(1, 8));
  command
      ->add_option("--time-budget", options->timeBudget,
                   "With --task: wall-clock budget in seconds (default: "
                   "planner.task.time_budget_s)")
      ->check(CLI::Range(0.001, 3600.0));
  command
      ->add_option("--node-budget", options->nodeBudget,
                   "With --task: most scene states expanded (the budget that keeps plans "
                   "reproducible)")
      ->check(CLI::Range(1L, 100000L))
      ->capture_default_str();
  command->add_flag("--check", options->check,
                    "Replay the plan with the cross-checker (--checker) and report; exit 5 if it disagrees");
  auto checkerOptions = addCheckerOptions(*command);
  auto plugins = addPluginOptions(*command);
  auto models = addPushModelOptions(*command);
  command->callback([&action, options, checkerOptions, plugins, models] {
    action = [options, checkerOptions, plugins, models] {
      if (options->task) {
        if (auto flag = unsupportedWithTask(*options)) {
          std::cerr << fmt::format("error: {} does not work with --task yet\n", *flag);
          return toInt(ExitCode::kUsageError);
        }
      } else if (options->maxActions || options->timeBudget) {
        std::cerr << "error: --max-actions and --time-budget need --task\n";
        return toInt(ExitCode::kUsageError);
      }
      auto scene = loadSceneReporting(options->scene);
      if (!scene) return toInt(ExitCode::kInvalidInput);
      const PluginRegistry registry = loadPluginRegistry(*plugins);
      ScenePlanRequest request;
      request.primitive = options->primitive;
      request.evaluateAll = options->all;
      request.threads = options->threads;
      request.seed = options->seed;
      request.pushModel = [models](const Scene& s) { return makePushModel(*models, s); };
      if (options->check) request.checker = checkerOptions->checker;
      request.tolerance = checkerOptions->tolerance;
      if (options->task) {
        request.task = TaskOverrides{options->maxActions, options->timeBudget, options->nodeBudget};
      }
      const ScenePlan planned = planScene(*scene, options->scene, registry, request);
      std::cerr << planned.diagnostics.format();
      if (planned.error == ScenePlanError::kUnknownChecker ||
          planned.error == ScenePlanError::kUnknownPrimitive) {
        return toInt(ExitCode::kUsageError);
      }
      if (planned.error != ScenePlanError::kNone) return toInt(ExitCode::kInvalidInput);
      if (planned.task) {
        const TaskPlanCheck* taskCheck = planned.taskCheck ? &*planned.taskCheck : nullptr;
        if (options->json) {
          std::cout << taskResultToJson(*scene, *planned.task, taskCheck);
        } else {
          printTaskSummary(*scene, *planned.task);
          if (taskCheck) printTaskCheck(*taskCheck);
        }
        if (!options->svg.empty()) {
          writeOutput(options->svg, renderTaskPlanSvg(*scene, *planned.task));
          if (options->svg != "-") spdlog::info("wrote {}", options->svg);
        }
        if (!options->out.empty()) {
          if (planned.task->plan) {
            writeOutput(options->out, taskPlanFileToYaml(*scene, *planned.task->plan));
            if (options->out != "-") spdlog::info("wrote {}", options->out);
          } else {
            spdlog::warn("no plan to write to {}", options->out);
          }
        }
        if (!planned.task->plan) return toInt(ExitCode::kNoFeasiblePlan);
        return toInt(taskCheck && !taskCheck->agrees() ? ExitCode::kCheckDisagrees
                                                       : ExitCode::kSuccess);
      }
      const PlanResult& result = *planned.result;
      const auto& check = planned.check;

      if (options->json) {
        std::cout << planResultToJson(*scene, result, {options->all, -1, check ? &*check : nullptr});
      } else {
        printSummary(*scene, result);
        if (check) printCheckSummary(*check);
      }
      if (!options->svg.empty()) {
        writeOutput(options->svg, renderPlanSvg(*scene, result));
        if (options->svg != "-") spdlog::info("wrote {}", options->svg);
      }
      if (!options->out.empty()) {
        if (result.plan()) {
          writeOutput(options->out, planFileToYaml(*scene, result.plan()->action));
          if (options->out != "-") spdlog::info("wrote {}", options->out);
        } else {
          spdlog::warn("no plan to write to {}", options->out);
        }
      }
      if (!result.plan()) return toInt(ExitCode::kNoFeasiblePlan);
      return toInt(check && !check->agrees() ? ExitCode::kCheckDisagrees : ExitCode::kSuccess);
    };
  });
}

}  // namespace clutterplan::app
