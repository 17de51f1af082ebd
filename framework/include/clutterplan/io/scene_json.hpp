#pragma once
// A scene as JSON, for programs (the Python module's Scene, viewers): what it holds, not how the
// file wrote it. Poses [x, y, yaw_deg] in the world frame, lengths in metres.
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// `schema_version` of the scene document.
inline constexpr int kSceneJsonSchemaVersion = 1;

/// {"schema_version", "name", "target", "hand", "objects": [{"name", "shape", "pose", "target",
/// "uncertainty", "friction"}], "obstacles": [{"name", "shape", "pose"}], "planner":
/// {"primitive", "uncertainty_samples", "seed", "task_primitives"}}; a shape is {"type": "box",
/// "size": [x, y]}, {"type": "circle", "radius"} or {"type": "polygon", "vertices": [[x, y],
/// ...]}, as the scene gave it; an uncertainty {"sigma_x", "sigma_y", "sigma_yaw_deg"} or null.
/// `indent` < 0: one line.
CLUTTERPLAN_API std::string sceneToJson(const Scene& scene, int indent = -1);

}  // namespace clutterplan
