#include <fmt/format.h>

#include <iostream>

#include "clutterplan/core/exit_codes.hpp"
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
  auto* command = app.add_subcommand("validate", "Load a scene file and report every problem");
  addVersionFlag(*command);
  auto file = std::make_shared<std::string>();
  command->add_option("SCENE", *file, "Scene file (YAML)")->required();
  command->callback([&action, file] {
    action = [file] {
      auto scene = loadSceneReporting(*file);
      if (!scene) return toInt(ExitCode::kInvalidInput);
      const auto approaches = scene->planner.approachDeg.values().size();
      const auto offsets = scene->planner.lateralOffset.values().size();
      std::cout << fmt::format(
          "{}: valid scene '{}': {} objects (target '{}'), {} obstacles, hand {}, pressure {}, "
          "{} approach directions x {} lateral offsets = {} candidate grasps\n",
          *file, scene->name, scene->objects.size(), scene->target().name,
          scene->obstacles.size(), scene->hand.presetName(), pressureList(*scene), approaches,
          offsets, approaches * offsets);
      return toInt(ExitCode::kSuccess);
    };
  });
}

}  // namespace clutterplan::app
