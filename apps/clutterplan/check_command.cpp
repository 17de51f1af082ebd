#include <spdlog/spdlog.h>

#include <iostream>

#include "checker_options.hpp"
#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/io/check_json.hpp"
#include "clutterplan/io/plan_output.hpp"
#include "command.hpp"
#include "plugin_options.hpp"
#include "scene_input.hpp"

namespace clutterplan::app {
namespace {

struct CheckCommandOptions {
  std::string plan;
  bool json = false;
};

}  // namespace

void registerCheckCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand(
      "check", "Replay a planned grasp (a plan file from `plan --out`) with a cross-checker");
  addVersionFlag(*command);
  auto options = std::make_shared<CheckCommandOptions>();
  command->add_option("PLAN", options->plan, "Plan file written by `clutterplan plan --out`")->required();
  command->add_flag("--json", options->json, "Print the report as one JSON object");
  auto checkerOptions = addCheckerOptions(*command);
  auto plugins = addPluginOptions(*command);
  command->callback([&action, options, checkerOptions, plugins] {
    action = [options, checkerOptions, plugins] {
      const auto loaded = loadPlanFileReporting(options->plan);
      if (!loaded) return toInt(ExitCode::kInvalidInput);
      const PlanFile& plan = *loaded;
      const PluginRegistry registry = loadPluginRegistry(*plugins);
      if (!checkerAvailableReporting(registry, checkerOptions->checker)) return toInt(ExitCode::kUsageError);
      auto ready = prepareCheckerReporting(registry, checkerOptions->checker, plan.scene);
      if (!ready) return toInt(ExitCode::kInvalidInput);
      if (!plan.scene.hand.isGripper()) {
        spdlog::error("{}: the scene's hand is not a gripper, so there is no grasp to check", options->plan);
        return toInt(ExitCode::kInvalidInput);
      }
      const GraspToCheck grasp{plan.grasp.X_WH_start, plan.grasp.pushDistance, plan.grasp.predicted};
      const GraspCheck check =
          checkGrasp(*ready->checker, ready->parameters, plan.scene, grasp, checkerOptions->tolerance);
      if (options->json) {
        std::cout << graspCheckToJson(check);
      } else {
        printCheckSummary(check);
      }
      return toInt(check.agrees() ? ExitCode::kSuccess : ExitCode::kCheckDisagrees);
    };
  });
}

}  // namespace clutterplan::app
