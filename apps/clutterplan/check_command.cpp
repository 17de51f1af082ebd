#include <spdlog/spdlog.h>

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <optional>

#include "checker_options.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/io/check_json.hpp"
#include "clutterplan/io/plan_output.hpp"
#include "clutterplan/planning/perturbation_check.hpp"
#include "clutterplan/task/task_json.hpp"
#include "clutterplan/task/task_plan_file.hpp"
#include "clutterplan/viz/check_svg.hpp"
#include "command.hpp"
#include "plugin_options.hpp"
#include "scene_input.hpp"

namespace clutterplan::app {
namespace {

struct CheckCommandOptions {
  std::string plan;
  bool json = false;
  std::string svg;
  int perturb = 0;
  std::uint64_t perturbSeed = 1;
};

void printPerturbationSummary(const PerturbationCheck& perturbed) {
  std::cout << fmt::format(
      "perturbed replays: {} of {} succeed (true poses drawn from the "
      "scene's uncertainty, seed {})\n",
      perturbed.succeeded(), perturbed.replays.size(), perturbed.options.seed);
  for (std::size_t k = 0; k < perturbed.replays.size(); ++k) {
    const auto& r = perturbed.replays[k];
    if (!r.success) std::cout << fmt::format("  draw {}: {}\n", k + 1, r.failure);
  }
}

// A task-plan file (`plan --task --out`): every step replayed in order (checkTaskPlan).
int checkTaskPlanFile(const CheckCommandOptions& options, const CheckerOptions& checkerOptions,
                      const PluginOptions& plugins) {
  if (options.perturb > 0) {
    std::cerr << "error: --perturb replays single grasps only, not task plans\n";
    return toInt(ExitCode::kUsageError);
  }
  if (!options.svg.empty()) {
    std::cerr << "error: --svg draws single grasps only, not task plans (plan --task --svg draws "
                 "the plan)\n";
    return toInt(ExitCode::kUsageError);
  }
  const auto loaded = loadTaskPlanFileReporting(options.plan);
  if (!loaded) return toInt(ExitCode::kInvalidInput);
  const TaskPlanFile& file = *loaded;
  const PluginRegistry registry = loadPluginRegistry(plugins);
  if (!checkerAvailableReporting(registry, checkerOptions.checker)) {
    return toInt(ExitCode::kUsageError);
  }
  auto ready = prepareCheckerReporting(registry, checkerOptions.checker, file.scene);
  if (!ready) return toInt(ExitCode::kInvalidInput);
  const TaskPlanCheck check = checkTaskPlan(*ready->checker, ready->parameters, file.scene,
                                            file.plan, checkerOptions.tolerance);
  if (options.json) {
    std::cout << taskPlanCheckToJson(check);
  } else {
    printTaskCheck(check);
  }
  return toInt(check.agrees() ? ExitCode::kSuccess : ExitCode::kCheckDisagrees);
}

}  // namespace

void registerCheckCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand(
      "check", "Replay a planned grasp (a plan file from `plan --out`) with a cross-checker");
  addVersionFlag(*command);
  auto options = std::make_shared<CheckCommandOptions>();
  command->add_option("PLAN", options->plan, "Plan file written by `clutterplan plan --out`")->required();
  command->add_flag("--json", options->json, "Print the report as one JSON object");
  command->add_option("--svg", options->svg,
                      "Draw the replay: predicted (dashed) and simulated (solid) final poses "
                      "(single grasps; '-' for stdout)");
  command
      ->add_option("--perturb", options->perturb,
                   "Also replay the plan on K draws of the true poses from the scene's stated "
                   "uncertainty (docs/validation.md, \"Perturbed replays\")")
      ->check(CLI::Range(1, 10000));
  command
      ->add_option("--perturb-seed", options->perturbSeed,
                   "Seed of the perturbed draws, independent of the planner's seed")
      ->capture_default_str();
  auto checkerOptions = addCheckerOptions(*command);
  auto plugins = addPluginOptions(*command);
  command->callback([&action, options, checkerOptions, plugins] {
    action = [options, checkerOptions, plugins] {
      if (isTaskPlanFile(options->plan))
        return checkTaskPlanFile(*options, *checkerOptions, *plugins);
      const auto loaded = loadPlanFileReporting(options->plan);
      if (!loaded) return toInt(ExitCode::kInvalidInput);
      const PlanFile& plan = *loaded;
      const PluginRegistry registry = loadPluginRegistry(*plugins);
      if (!checkerAvailableReporting(registry, checkerOptions->checker))
        return toInt(ExitCode::kUsageError);
      auto ready = prepareCheckerReporting(registry, checkerOptions->checker, plan.scene);
      if (!ready) return toInt(ExitCode::kInvalidInput);
      if (!plan.scene.hand.isGripper()) {
        spdlog::error("{}: the scene's hand is not a gripper, so there is no grasp to check", options->plan);
        return toInt(ExitCode::kInvalidInput);
      }
      const PlannedAction& grasp = plan.grasp;
      const GraspCheck check =
          checkGrasp(*ready->checker, ready->parameters, plan.scene, grasp, checkerOptions->tolerance);
      std::optional<PerturbationCheck> perturbed;
      if (options->perturb > 0) {
        if (std::none_of(plan.scene.objects.begin(), plan.scene.objects.end(),
                         [](const SceneObject& o) { return o.uncertainty.has_value(); })) {
          spdlog::error(
              "{}: --perturb draws the true poses from the objects' `uncertainty`, and "
              "no object of the scene states one",
              options->plan);
          return toInt(ExitCode::kInvalidInput);
        }
        PerturbationOptions perturbation;
        perturbation.draws = options->perturb;
        perturbation.seed = options->perturbSeed;
        try {
          perturbed = checkUnderPerturbation(*ready->checker, ready->parameters, plan.scene, grasp,
                                             perturbation);
        } catch (const InvalidArgument& e) {  // the stated uncertainty leaves no room
          spdlog::error("{}: {}", options->plan, e.what());
          return toInt(ExitCode::kInvalidInput);
        }
      }
      if (options->json) {
        std::cout << (perturbed ? graspCheckToJson(check, *perturbed) : graspCheckToJson(check));
      } else {
        printCheckSummary(check);
        if (perturbed) printPerturbationSummary(*perturbed);
      }
      if (!options->svg.empty()) {
        writeOutput(options->svg, renderCheckSvg(plan.scene, grasp, check));
        if (options->svg != "-") spdlog::info("wrote {}", options->svg);
      }
      return toInt(check.agrees() ? ExitCode::kSuccess : ExitCode::kCheckDisagrees);
    };
  });
}

}  // namespace clutterplan::app
