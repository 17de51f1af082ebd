#pragma once
// Reading the sections of a scene document. Shared by the scene loader and by loaders of files
// that extend the scene schema (push files, plans).
#include <filesystem>
#include <functional>
#include <optional>

#include "clutterplan/scene/scene.hpp"
#include "io/yaml_reader.hpp"

namespace clutterplan::detail {

/// A footprint whose extent is at most `maxExtent` (limits::kMaxObjectExtent for objects and
/// pushers, kMaxObstacleExtent for obstacles) and at least limits::kMinExtent.
std::optional<Shape> readShape(YamlContext& context, const YAML::Node& node,
                               const std::string& path, double maxExtent);

/// Reads every scene key of the top-level mapping `root` and validates the result semantically.
/// Does not call root.finish(), so callers can read keys of their own first.
std::optional<Scene> readSceneBody(YamlContext& context, MappingReader& root,
                                   const std::string& defaultName);

/// Parses YAML text into a document root; reports syntax errors and returns nullopt on failure.
std::optional<YAML::Node> parseYaml(YamlContext& context, const std::string& text);

/// Reads a whole file into text, reporting I/O failures.
std::optional<std::string> readFileText(YamlContext& context, const std::filesystem::path& file);

/// What every scene-based document loader (scene, push and plan files) does: parse `yaml`, read
/// the scene's keys (the scene is named after the file unless it says otherwise), let
/// `readExtra(context, root, scene)` read the document's own top-level keys (`scene` is nullopt
/// when the scene part had errors), report unknown keys, and sort the diagnostics by position.
void readSceneDocument(
    const std::string& yaml, const std::string& displayName, const std::string& fallbackName,
    Diagnostics& diagnostics,
    const std::function<void(YamlContext&, MappingReader&, std::optional<Scene>&)>& readExtra);

/// Loads a document from a file through its loader from text; a file that cannot be read gives
/// a Result holding only that diagnostic.
template <class Result, class FromText>
Result loadFromFile(const std::filesystem::path& file, FromText fromText) {
  Result result;
  YamlContext context(file.string(), result.diagnostics);
  auto text = readFileText(context, file);
  if (!text) return result;
  return fromText(*text, file.string());
}

}  // namespace clutterplan::detail
