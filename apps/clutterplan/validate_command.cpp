#include <fmt/format.h>

#include <iostream>

#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/core/text.hpp"
#include "command.hpp"
#include "scene_input.hpp"

namespace clutterplan::app {
namespace {

std::string pressureList(const Scene& scene) {
  std::string out;
  for (auto p : scene.physics.pressure) out += (out.empty() ? "" : ", ") + std::string(toString(p));
  return out;
}

}  // namespace

void registerValidateCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand(
      "validate", "Load a scene file (or a push, plan or task-plan file) and report every problem");
  addVersionFlag(*command);
  auto file = std::make_shared<std::string>();
  command->add_option("SCENE", *file, "Scene file (YAML)")->required();
  command->callback([&action, file] {
    action = [file] {
      // A push, plan or task-plan file is validated whole, with its own loader.
      const auto loaded = loadAnySceneFileReporting(*file);
      if (!loaded) return toInt(ExitCode::kInvalidInput);
      const Scene* scene = &loaded->scene;
      const std::string kind = loaded->kind == "scene" ? "scene" : loaded->kind + ", scene";
      const auto approaches = scene->planner.approachDeg.values().size();
      const auto offsets = scene->planner.lateralOffset.values().size();
      std::cout << fmt::format(
          "{}: valid {} '{}': {} (target '{}'), {}, hand {}, pressure {}, {} x {} = {}\n", *file,
          kind, scene->name, counted(static_cast<long long>(scene->objects.size()), "object"),
          scene->target().name,
          counted(static_cast<long long>(scene->obstacles.size()), "obstacle"),
          scene->hand.presetName(), pressureList(*scene),
          counted(static_cast<long long>(approaches), "approach direction"),
          counted(static_cast<long long>(offsets), "lateral offset"),
          counted(static_cast<long long>(approaches * offsets), "candidate grasp"));
      return toInt(ExitCode::kSuccess);
    };
  });
}

}  // namespace clutterplan::app
