// `clutterplan plugins`: what the search path provides, with each plugin's declared parameters,
// so users can see why a plugin is (not) available and what its `planner.params` may set.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iostream>

#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/io/plugins_json.hpp"
#include "command.hpp"
#include "plugin_options.hpp"

namespace clutterplan::app {
namespace {

std::string formatNumber(double value) { return fmt::format("{}", value); }

std::string rangeText(const ParameterDecl& p) {
  if (p.min && p.max) return fmt::format("[{}, {}]", formatNumber(*p.min), formatNumber(*p.max));
  if (p.min) return ">= " + formatNumber(*p.min);
  if (p.max) return "<= " + formatNumber(*p.max);
  return "any";
}

// "acts on the target; may move the target and other objects; ends with the target grasped".
std::string capabilitiesText(const PrimitiveCapabilities& c) {
  const char* moves = c.movesTarget
                          ? (c.movesOthers ? "the target and other objects" : "the target")
                          : (c.movesOthers ? "other objects" : "nothing");
  return fmt::format("acts on {}; may move {}{}{}",
                     c.actsOn == ActsOn::kTarget ? "the target" : "another object", moves,
                     c.placesObject ? "; lifts it and sets it down elsewhere" : "",
                     c.graspsTarget ? "; ends with the target grasped" : "");
}

std::string toText(const PluginRegistry& registry,
                   const std::vector<PluginSearchEntry>& searchPath) {
  std::string out;
  const auto plugins = registry.plugins();
  if (plugins.empty()) out += "no plugins found\n";
  for (const auto& plugin : plugins) {
    out += fmt::format("{} {}: {}\n", plugin.kind, plugin.name, plugin.description);
    out += fmt::format("  file: {}", plugin.origin());
    if (!plugin.builtIn())
      out += fmt::format(" (built against clutterplan {})", plugin.frameworkVersion);
    out += "\n";
    if (plugin.kind == kPrimitiveKind) {
      out += "  capabilities: " + capabilitiesText(plugin.capabilities) + "\n";
    }
    if (plugin.parameters.empty()) {
      out += "  parameters: none\n";
      continue;
    }
    out += "  parameters:\n";
    for (const auto& p : plugin.parameters) {
      const bool numeric = p.type == ParameterType::kDouble || p.type == ParameterType::kInt;
      out += fmt::format("    {}: {}, default {}{}: {}\n", p.name, toString(p.type),
                         formatParameterValue(p.defaultValue),
                         numeric ? ", range " + rangeText(p) : "", p.description);
    }
  }
  std::vector<std::string> searched;
  for (const auto& entry : searchPath) {
    searched.push_back(fmt::format("{} ({})", entry.path.string(), entry.source));
  }
  if (searched.empty()) searched.emplace_back("nothing");
  out += fmt::format("searched: {}\n", fmt::join(searched, "; "));
  return out;
}

}  // namespace

void registerPluginsCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand(
      "plugins", "List the plugins found on the search path, with their parameters");
  addVersionFlag(*command);
  auto pluginOptions = addPluginOptions(*command);
  auto json = std::make_shared<bool>(false);
  command->add_flag("--json", *json, "Print the list as one JSON object");
  command->callback([&action, pluginOptions, json] {
    action = [pluginOptions, json] {
      const auto searchPath = pluginSearchPathFor(*pluginOptions);
      // Load problems are warnings here: listing is how users find out what is broken.
      const auto registry = loadPluginRegistry(*pluginOptions);
      if (*json) {
        std::cout << pluginsToJson(registry, searchPath);
      } else {
        std::cout << toText(registry, searchPath);
      }
      return toInt(ExitCode::kSuccess);
    };
  });
}

}  // namespace clutterplan::app
