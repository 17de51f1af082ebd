#include "clutterplan/io/plugins_json.hpp"

#include <nlohmann/json.hpp>

#include <variant>

namespace clutterplan {
namespace {

using Json = nlohmann::ordered_json;

Json toJson(const ParameterValue& value) {
  return std::visit([](const auto& v) { return Json(v); }, value);
}

}  // namespace

std::string pluginsToJson(const PluginRegistry& registry,
                          const std::vector<PluginSearchEntry>& searchPath, int indent) {
  Json plugins = Json::array();
  for (const auto& plugin : registry.plugins()) {
    Json parameters = Json::array();
    for (const auto& p : plugin.parameters) {
      parameters.push_back({{"name", p.name},
                            {"type", toString(p.type)},
                            {"default", toJson(p.defaultValue)},
                            {"min", p.min ? Json(*p.min) : Json()},
                            {"max", p.max ? Json(*p.max) : Json()},
                            {"description", p.description}});
    }
    plugins.push_back({{"kind", plugin.kind},
                       {"name", plugin.name},
                       {"description", plugin.description},
                       {"file", plugin.builtIn() ? Json() : Json(plugin.file.string())},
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
  Json problems = Json::array();
  for (const auto& problem : registry.problems()) {
    problems.push_back({{"file", problem.file.string()},
                        {"plugin", problem.pluginName},
                        {"message", problem.message}});
  }
  Json path = Json::array();
  for (const auto& entry : searchPath) {
    path.push_back({{"path", entry.path.string()}, {"source", entry.source}});
  }
  Json out;
  out["schema_version"] = kPluginsJsonSchemaVersion;
  out["plugins"] = std::move(plugins);
  out["problems"] = std::move(problems);
  out["search_path"] = std::move(path);
  return out.dump(indent) + "\n";
}

}  // namespace clutterplan
