#pragma once
// Push files: a scene file plus a `push:` section saying where the hand starts and how far it
// moves along its own +x (docs/scene-format.md, "Push files").
#include <filesystem>
#include <optional>

#include "clutterplan/core/export.hpp"
#include "clutterplan/io/diagnostics.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// A push file's `push:` section: one straight push of the hand.
struct PushSpec {
  Pose2 X_WH0;             ///< hand start pose in the world
  double distance = 0.0;   ///< hand travel along the hand's +x [m]
  bool stopWhenGraspable = false;  ///< end the push once the target is graspable (grippers)
};

/// A push file as read: the scene and the push to simulate in it.
struct PushFile {
  Scene scene;    ///< the file's scene part
  PushSpec push;  ///< the file's `push:` section
};

/// What loadPushFile and loadPushFileString return.
struct PushFileLoadResult {
  std::optional<PushFile> file;  ///< set only when there is no error
  Diagnostics diagnostics;       ///< errors and warnings, in file order
};

/// Loads a push file. Never throws for bad content; I/O failures are diagnostics too.
CLUTTERPLAN_API PushFileLoadResult loadPushFile(const std::filesystem::path& file);
/// Loads a push file from YAML text; `displayName` names it in diagnostics.
CLUTTERPLAN_API PushFileLoadResult loadPushFileString(const std::string& yaml,
                                                      const std::string& displayName);

}  // namespace clutterplan
