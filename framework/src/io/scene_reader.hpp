#pragma once
// Reading the sections of a scene document. Shared by the scene loader and by loaders of files
// that extend the scene schema (push files, plans).
#include <optional>

#include "clutterplan/scene/scene.hpp"
#include "io/yaml_reader.hpp"

namespace clutterplan::detail {

std::optional<Shape> readShape(YamlContext& context, const YAML::Node& node, const std::string& path);

/// Reads every scene key of the top-level mapping `root` and validates the result semantically.
/// Does not call root.finish(), so callers can read keys of their own first.
std::optional<Scene> readSceneBody(YamlContext& context, MappingReader& root,
                                   const std::string& defaultName);

/// Parses YAML text into a document root; reports syntax errors and returns nullopt on failure.
std::optional<YAML::Node> parseYaml(YamlContext& context, const std::string& text);

/// Reads a whole file into text, reporting I/O failures.
std::optional<std::string> readFileText(YamlContext& context, const std::filesystem::path& file);

}  // namespace clutterplan::detail
