#pragma once
// Push files: a scene file plus a `push:` section saying where the hand starts and how far it
// moves along its own +x (docs/scene-format.md, "Push files").
#include <filesystem>
#include <optional>

#include "clutterplan/core/export.hpp"
#include "clutterplan/io/diagnostics.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

struct PushSpec {
  Pose2 X_WH0;             ///< hand start pose in the world
  double distance = 0.0;   ///< hand travel along the hand's +x [m]
  bool stopWhenGraspable = false;  ///< end the push once the target is graspable (grippers)
};

struct PushFile {
  Scene scene;
  PushSpec push;
};

struct PushFileLoadResult {
  std::optional<PushFile> file;  ///< set only when there is no error
  Diagnostics diagnostics;
};

CLUTTERPLAN_API PushFileLoadResult loadPushFile(const std::filesystem::path& file);
CLUTTERPLAN_API PushFileLoadResult loadPushFileString(const std::string& yaml,
                                                      const std::string& displayName);

}  // namespace clutterplan
