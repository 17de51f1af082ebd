#pragma once
// The JSON report of a simulated push (docs/cli.md, "simulate").
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/mechanics/scene_push.hpp"

namespace clutterplan {

/// `schema_version` of the push report; 1 added it and renamed the collisions' keys.
inline constexpr int kPushJsonSchemaVersion = 1;

/// {"schema_version", "engine", "source" (where predictions came from: "pushdb" or "quasistatic"),
/// "hand_travel", "objects": [{name, pressure, initial_pose, final_pose, moved, graspable_at,
/// trajectory: [[s, x, y, yaw_deg], ...]}], "graspable_at", "collisions": [{object, other,
/// pressure, hand_travel}]}. Poses [x, y, yaw_deg] in the world frame. indent < 0: one line.
CLUTTERPLAN_API std::string pushPredictionToJson(const Scene& scene,
                                                 const ScenePushPrediction& prediction,
                                                 const std::string& engine,
                                                 const std::string& source, int indent = -1);

}  // namespace clutterplan
