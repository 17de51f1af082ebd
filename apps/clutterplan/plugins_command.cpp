// `clutterplan plugins`: what the search path provides, with each plugin's declared parameters,
// so users can see why a plugin is (not) available and what its `planner.params` may set.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "clutterplan/core/exit_codes.hpp"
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

nlohmann::json toJson(const ParameterValue& value) {
  return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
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

nlohmann::json toJson(const PluginRegistry& registry,
                      const std::vector<PluginSearchEntry>& searchPath) {
  nlohmann::json plugins = nlohmann::json::array();
  for (const auto& plugin : registry.plugins()) {
    nlohmann::json parameters = nlohmann::json::array();
    for (const auto& p : plugin.parameters) {
      parameters.push_back({{"name", p.name},
                            {"type", toString(p.type)},
                            {"default", toJson(p.defaultValue)},
                            {"min", p.min ? nlohmann::json(*p.min) : nlohmann::json()},
                            {"max", p.max ? nlohmann::json(*p.max) : nlohmann::json()},
                            {"description", p.description}});
    }
    plugins.push_back(
        {{"kind", plugin.kind},
         {"name", plugin.name},
         {"description", plugin.description},
         {"file", plugin.builtIn() ? nlohmann::json() : nlohmann::json(plugin.file.string())},
         {"built_in", plugin.builtIn()},
         {"framework_version", plugin.frameworkVersion},
         {"parameters", parameters}});
    if (plugin.kind == kPrimitiveKind) {
      const auto& c = plugin.capabilities;
      plugins.back()["capabilities"] = {{"acts_on", toString(c.actsOn)},
                                        {"moves_target", c.movesTarget},
                                        {"moves_others", c.movesOthers},
                                        {"grasps_target", c.graspsTarget},
                                        {"places_object", c.placesObject}};
    }
  }
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& problem : registry.problems()) {
    problems.push_back({{"file", problem.file.string()},
                        {"plugin", problem.pluginName},
                        {"message", problem.message}});
  }
  nlohmann::json path = nlohmann::json::array();
  for (const auto& entry : searchPath) {
    path.push_back({{"path", entry.path.string()}, {"source", entry.source}});
  }
  return {{"plugins", plugins}, {"problems", problems}, {"search_path", path}};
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
        std::cout << toJson(registry, searchPath).dump() << "\n";
      } else {
        std::cout << toText(registry, searchPath);
      }
      return toInt(ExitCode::kSuccess);
    };
  });
}

}  // namespace clutterplan::app
