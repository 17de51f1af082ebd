#pragma once
#include <filesystem>
#include <optional>

#include "clutterplan/scene/scene.hpp"

namespace clutterplan::app {

/// Loads a scene, printing every diagnostic (errors and warnings) to stderr. nullopt on error.
std::optional<Scene> loadSceneReporting(const std::filesystem::path& file);

/// Writes text to `path` atomically, or to stdout when path is "-".
void writeOutput(const std::string& path, const std::string& content);

}  // namespace clutterplan::app
