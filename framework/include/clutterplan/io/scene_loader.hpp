#pragma once
// Loads scene files (YAML) into clutterplan::Scene, strictly: every error in the file is
// reported in one pass, each with its location and key path. The format is documented in
// docs/scene-format.md.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/io/diagnostics.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// The most vertices a scene's polygon may have (outlines from meshes included). The planner
/// takes up to RoundedConvex::kMaxOutlineVertices (64); larger polygons are planned with an
/// enclosing simplification and replayed as given (docs/scene-format.md).
inline constexpr std::size_t kMaxScenePolygonVertices = 1024;

/// What loadSceneFile and loadSceneString return.
struct SceneLoadResult {
  std::optional<Scene> scene;  ///< set only when there is no error
  Diagnostics diagnostics;     ///< errors and warnings, in file order
  /// A push, plan or task-plan file is a scene plus one section ("push", "plan", "task_plan"):
  /// the scene loaders read the scene and name the section here, unread (its own loader reads
  /// it: push_file.hpp, plan_output.hpp, task/task_plan_file.hpp). Empty for a plain scene.
  std::string section;
};

/// Loads a scene from a file (or the scene part of a push, plan or task-plan file). Never throws
/// for bad content; I/O failures are diagnostics too.
CLUTTERPLAN_API SceneLoadResult loadSceneFile(const std::filesystem::path& file);
/// Loads a scene from YAML text; `displayName` names it in diagnostics.
CLUTTERPLAN_API SceneLoadResult loadSceneString(const std::string& yaml,
                                                const std::string& displayName);
/// As loadSceneFile, but throws InputError when there is any error.
CLUTTERPLAN_API Scene loadSceneFileOrThrow(const std::filesystem::path& file);

/// The PR2 preset and any other built-in hand names accepted by `hand: NAME`.
CLUTTERPLAN_API std::optional<Hand> handPreset(const std::string& name);

}  // namespace clutterplan
