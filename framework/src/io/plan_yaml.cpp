#include "io/plan_yaml.hpp"

#include <fmt/format.h>

namespace clutterplan::detail {

std::string yamlNumber(double v) { return fmt::format("{}", v); }

std::string yamlPose(const Pose2& X) {
  return fmt::format("[{}, {}, {}]", yamlNumber(X.x()), yamlNumber(X.y()),
                     yamlNumber(X.yawDegrees()));
}

std::string yamlPredicted(const std::vector<ObjectOutcome>& outcomes, const std::string& indent) {
  std::string out;
  for (const auto& o : outcomes) {
    out += fmt::format("{}- {{name: {}, pressure: {}, final_pose: {}, moved: {}}}\n", indent,
                       o.name, toString(o.pressure), yamlPose(o.final), o.moved ? "true" : "false");
  }
  return out;
}

bool readPredictedOutcomes(YamlContext& context, const YAML::Node& node, const std::string& path,
                           const Scene* scene, std::vector<ObjectOutcome>& out) {
  bool ok = true;
  ok = readSequence(context, node, path,
                    [&](const YAML::Node& item, const std::string& at) {
                      MappingReader entry(context, item, at);
                      if (!entry.isMapping()) {
                        ok = false;
                        return;
                      }
                      ObjectOutcome o;
                      if (auto n = entry.required("name", "object name")) {
                        o.name = readString(context, *n, entry.childPath("name")).value_or("");
                      }
                      if (auto p = entry.required("pressure", "pressure distribution")) {
                        auto text = readString(context, *p, entry.childPath("pressure"));
                        auto parsed = text ? pressureFromString(*text) : std::nullopt;
                        if (!parsed) {
                          context.error(*p, entry.childPath("pressure"),
                                        "expected uniform, periphery or center");
                          ok = false;
                        } else {
                          o.pressure = *parsed;
                        }
                      }
                      if (auto f = entry.required("final_pose", "[x, y, yaw_deg]")) {
                        auto value = readPose(context, *f, entry.childPath("final_pose"));
                        ok = ok && value.has_value();
                        if (value) o.final = *value;
                      }
                      if (auto m = entry.optional("moved")) {
                        o.moved = readBool(context, *m, entry.childPath("moved")).value_or(false);
                      }
                      entry.finish();
                      if (scene) {
                        if (const auto* source = scene->findObject(o.name)) {
                          o.initial = source->X_WO;
                        } else {
                          context.error(item, at,
                                        fmt::format("no object '{}' in the scene", o.name));
                          ok = false;
                        }
                      }
                      out.push_back(std::move(o));
                    }) &&
       ok;
  return ok;
}

bool readFileVersion(YamlContext& context, const YAML::Node& node, const std::string& path,
                     int expected) {
  const auto version = readInteger(context, node, path, 1, 1000000);
  if (!version) return false;
  if (*version == expected) return true;
  context.error(node, path,
                fmt::format("version {} is not one this clutterplan reads (it reads {}); plan the "
                            "scene again with this version",
                            *version, expected));
  return false;
}

}  // namespace clutterplan::detail
