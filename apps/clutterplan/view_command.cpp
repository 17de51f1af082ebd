// `clutterplan view FILE --html OUT [--check]`: a scene, push, plan or task plan as a page that
// plays it (docs/viewer.md). A scene is planned first, with every candidate, for the plan and its
// rejection map.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "checker_options.hpp"
#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/task/plan_scene.hpp"
#include "clutterplan/viz/plan_view.hpp"
#include "command.hpp"
#include "plugin_options.hpp"
#include "push_model_options.hpp"
#include "scene_input.hpp"
#include "threads_option.hpp"

namespace clutterplan::app {
namespace {

struct ViewOptions {
  std::string file;
  std::string html;
  bool check = false;
};

// Every candidate of `scene` with its scene's primitive: the plan to show and the rejection map.
std::optional<PlanResult> planAll(const Scene& scene, const std::string& file,
                                  const PluginRegistry& registry, const PushModelOptions& models,
                                  int& exitCode) {
  ScenePlanRequest request;
  request.evaluateAll = true;
  request.threads = allHardwareThreads();
  request.pushModel = [&models](const Scene& s) { return makePushModel(models, s); };
  ScenePlan planned = planScene(scene, file, registry, request);
  std::cerr << planned.diagnostics.format();
  if (planned.error != ScenePlanError::kNone) {
    exitCode = toInt(ExitCode::kInvalidInput);
    return std::nullopt;
  }
  return std::move(planned.result);
}

int view(const ViewOptions& options, const CheckerOptions& checkerOptions,
         const PluginOptions& plugins, const PushModelOptions& models) {
  auto loaded = loadAnySceneFileReporting(options.file);
  if (!loaded) return toInt(ExitCode::kInvalidInput);
  const Scene* scene = &loaded->scene;
  ViewContent content;
  content.grasp = loaded->grasp;
  content.task = loaded->task;
  if (loaded->push) {
    ScenePushRequest push;
    push.X_WH0 = loaded->push->X_WH0;
    push.distance = loaded->push->distance;
    content.push = push;
  }
  const PluginRegistry registry = loadPluginRegistry(plugins);
  int exitCode = toInt(ExitCode::kSuccess);
  if (loaded->kind == "scene" || loaded->kind == "plan file") {  // planned for the rejection map
    content.candidates = planAll(*scene, options.file, registry, models, exitCode);
    if (!content.candidates) return exitCode;
    const ActionOutcome* plan = content.candidates->plan();
    if (!content.grasp && plan) content.grasp = plan->action;
  }
  std::optional<ReadyChecker> checker;
  if (options.check) {
    if (!checkerAvailableReporting(registry, checkerOptions.checker)) {
      return toInt(ExitCode::kUsageError);
    }
    checker = prepareCheckerReporting(registry, checkerOptions.checker, *scene);
    if (!checker) return toInt(ExitCode::kInvalidInput);
  }
  const auto model = makePushModel(models, *scene);
  std::optional<ViewReplay> replay;
  if (checker) replay = ViewReplay{checker->checker.get(), &checker->parameters};
  writeOutput(options.html, renderViewHtml(*scene, content, *model, replay, options.file));
  if (options.html != "-") spdlog::info("wrote {}", options.html);
  return exitCode;
}

}  // namespace

void registerViewCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand(
      "view", "Write a page that plays a scene, push, plan or task plan (one HTML file)");
  addVersionFlag(*command);
  auto options = std::make_shared<ViewOptions>();
  command->add_option("FILE", options->file, "Scene, push, plan or task-plan file (YAML)")
      ->required();
  command->add_option("--html", options->html, "The page to write ('-' for stdout)")->required();
  command->add_flag("--check", options->check,
                    "Show the cross-checker's replay (--checker) beside the prediction");
  auto checkerOptions = addCheckerOptions(*command);
  auto plugins = addPluginOptions(*command);
  auto models = addPushModelOptions(*command);
  command->callback([&action, options, checkerOptions, plugins, models] {
    action = [options, checkerOptions, plugins, models] {
      return view(*options, *checkerOptions, *plugins, *models);
    };
  });
}

}  // namespace clutterplan::app
