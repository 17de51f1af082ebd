#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <iostream>

#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/io/push_file.hpp"
#include "clutterplan/io/push_json.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/viz/push_svg.hpp"
#include "checker_options.hpp"
#include "clutterplan/planning/grasp_check.hpp"
#include "command.hpp"
#include "plugin_options.hpp"
#include "push_model_options.hpp"
#include "scene_input.hpp"

namespace clutterplan::app {
namespace {

struct SimulateOptions {
  std::string file;
  bool json = false;
  std::string svg;
  std::string engine = "quasistatic";
  double step = 1e-3;
};

// Degrees to one decimal, without a "-0.0".
double tidyDegrees(double degrees) {
  const double rounded = std::round(degrees * 10.0) / 10.0;
  return rounded == 0.0 ? 0.0 : rounded;
}

void printSummary(const Scene& scene, const ScenePushPrediction& prediction, bool isolated) {
  std::cout << fmt::format("push of {:.3f} m in '{}'\n", prediction.distance, scene.name);
  // Every number in a column of its own, right-aligned under its header.
  constexpr const char* kRow = "{:<16} {:<10} {:>8} {:>8} {:>8}  {:>8} {:>8} {:>8}  {:>5} {:>12}\n";
  std::string groups = fmt::format(kRow, "", "", "", "initial", "", "", "final", "", "", "");
  groups.erase(groups.find_last_not_of(" \n") + 1);
  std::cout << groups << "\n";
  std::cout << fmt::format(kRow, "object", "pressure", "x", "y", "yaw_deg", "x", "y", "yaw_deg",
                           "moved", "graspable_at");
  for (const auto& object : prediction.objects) {
    const auto& source = scene.objects[object.objectIndex];
    const Pose2& a = source.X_WO;
    const Pose2& b = object.trajectory_W.back().X_H0O;
    std::cout << fmt::format(
        kRow, source.name, toString(object.pressure), fmt::format("{:.4f}", a.x()),
        fmt::format("{:.4f}", a.y()), fmt::format("{:.1f}", tidyDegrees(a.yawDegrees())),
        fmt::format("{:.4f}", b.x()), fmt::format("{:.4f}", b.y()),
        fmt::format("{:.1f}", tidyDegrees(b.yawDegrees())), object.result.moved ? "yes" : "no",
        object.result.graspableTravel ? fmt::format("{:.3f}", *object.result.graspableTravel)
                                      : "-");
  }
  if (prediction.targetGraspableAt) {
    std::cout << fmt::format("target graspable at {:.3f} m under every pressure distribution\n",
                             *prediction.targetGraspableAt);
  } else {
    std::cout << "target not graspable within the push\n";
  }
  for (const auto& c : prediction.collisions) {
    std::cout << fmt::format("{}: '{}' {} '{}' at {:.3f} m ({})\n", isolated ? "collision" : "contact",
                             c.a, isolated ? "hits" : "touches", c.b, c.travel,
                             toString(c.pressure));
  }
  if (prediction.collisions.empty()) {
    std::cout << (isolated ? "no predicted collisions\n" : "no contacts between objects or with obstacles\n");
  }
}

}  // namespace

void registerSimulateCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("simulate", "Predict a linear push of the hand through a scene");
  addVersionFlag(*command);
  auto options = std::make_shared<SimulateOptions>();
  command->add_option("PUSH", options->file, "Push file: a scene file plus a 'push:' section")->required();
  command->add_flag("--json", options->json, "Print the prediction as one JSON object");
  command->add_option("--svg", options->svg, "Draw the push into this SVG file ('-' for stdout)");
  command->add_option("--engine", options->engine,
                      "quasistatic (each object in isolation) or a cross-checker plugin such as "
                      "box2d (full contact)")
      ->capture_default_str();
  command->add_option("--step", options->step, "Integration step and trajectory resolution [m]")
      ->check(CLI::Range(1e-5, 0.05))
      ->capture_default_str();
  auto models = addPushModelOptions(*command);
  auto plugins = addPluginOptions(*command);
  command->callback([&action, options, models, plugins] {
    action = [options, models, plugins] {
      const auto loaded = loadPushFileReporting(options->file);
      if (!loaded) return toInt(ExitCode::kInvalidInput);
      const Scene& scene = loaded->scene;
      ScenePushRequest request;
      request.X_WH0 = loaded->push.X_WH0;
      request.distance = loaded->push.distance;
      request.stopWhenGraspable = loaded->push.stopWhenGraspable;
      request.step = options->step;
      ScenePushPrediction prediction;
      std::string source;
      if (options->engine == "quasistatic") {
        const auto model = makePushModel(*models, scene);
        prediction = predictScenePush(scene, request, *model);
        source = model->name();
      } else {
        const PluginRegistry registry = loadPluginRegistry(*plugins);
        if (!registry.find(kCheckerKind, options->engine)) {
          std::string engines = "quasistatic";
          for (const auto& name : registry.names(kCheckerKind)) engines += ", " + name;
          spdlog::error("--engine {}: no such engine (available: {})", options->engine, engines);
          for (const auto& problem : registry.problemsFor(options->engine)) spdlog::error("  {}", problem.message);
          return toInt(ExitCode::kUsageError);
        }
        auto checker = prepareCheckerReporting(registry, options->engine, scene);
        if (!checker) return toInt(ExitCode::kInvalidInput);
        prediction = replayScenePush(*checker->checker, checker->parameters, scene, request);
        source = options->engine;
      }
      if (options->json) {
        std::cout << pushPredictionToJson(scene, prediction, options->engine, source);
      } else {
        printSummary(scene, prediction, options->engine == "quasistatic");
      }
      if (!options->svg.empty()) {
        writeOutput(options->svg, renderPushSvg(scene, request, prediction, options->engine));
        if (options->svg != "-") spdlog::info("wrote {}", options->svg);
      }
      return toInt(ExitCode::kSuccess);
    };
  });
}

}  // namespace clutterplan::app
