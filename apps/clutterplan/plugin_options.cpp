#include "plugin_options.hpp"

#include <spdlog/spdlog.h>

namespace clutterplan::app {

std::shared_ptr<PluginOptions> addPluginOptions(CLI::App& command) {
  auto options = std::make_shared<PluginOptions>();
  command
      .add_option("--plugin-path", options->paths,
                  "Plugin folder or library, searched before $CLUTTERPLAN_PLUGIN_PATH and the "
                  "install prefix (repeatable)")
      ->type_name("PATH")
      ->allow_extra_args(false);
  return options;
}

std::vector<PluginSearchEntry> pluginSearchPathFor(const PluginOptions& options) {
  return pluginSearchPath({options.paths.begin(), options.paths.end()});
}

PluginRegistry loadPluginRegistry(const PluginOptions& options, bool logProblems) {
  PluginRegistry registry;
  // Built-in primitives (none yet) are registered here, before the libraries, so a library cannot
  // shadow them.
  const auto searchPath = pluginSearchPathFor(options);
  for (const auto& entry : searchPath) {
    spdlog::debug("plugin search path: {} ({})", entry.path.string(), entry.source);
  }
  registry.loadSearchPath(searchPath);
  if (logProblems) {
    for (const auto& problem : registry.problems()) spdlog::warn("{}", problem.message);
  }
  return registry;
}

std::shared_ptr<ActionPrimitive> createPrimitiveReporting(const PluginRegistry& registry,
                                                          const std::string& name) {
  try {
    return registry.createPrimitive(name);
  } catch (const PluginError& e) {
    spdlog::error("{}", e.what());
    return nullptr;
  }
}

std::shared_ptr<ActionPrimitive> createGraspPrimitiveReporting(const PluginRegistry& registry,
                                                               const std::string& name) {
  auto primitive = createPrimitiveReporting(registry, name);
  if (primitive && !primitive->capabilities().graspsTarget) {
    spdlog::error(
        "primitive '{}' does not end with the target grasped; only grasp primitives are "
        "compared here",
        name);
    return nullptr;
  }
  return primitive;
}

}  // namespace clutterplan::app
