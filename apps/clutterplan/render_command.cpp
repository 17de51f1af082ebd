#include <spdlog/spdlog.h>

#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/viz/scene_svg.hpp"
#include "command.hpp"
#include "scene_input.hpp"

namespace clutterplan::app {

void registerRenderCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("render", "Draw a scene from above as SVG");
  addVersionFlag(*command);
  struct Options {
    std::string scene;
    std::string svg;
  };
  auto options = std::make_shared<Options>();
  command->add_option("SCENE", options->scene, "Scene file (YAML)")->required();
  command->add_option("--svg", options->svg, "Output SVG file ('-' for stdout)")->required();
  command->callback([&action, options] {
    action = [options] {
      auto scene = loadSceneReporting(options->scene);
      if (!scene) return toInt(ExitCode::kInvalidInput);
      writeOutput(options->svg, renderSceneSvg(*scene));
      if (options->svg != "-") spdlog::info("wrote {}", options->svg);
      return toInt(ExitCode::kSuccess);
    };
  });
}

}  // namespace clutterplan::app
