#pragma once
// The JSON report of a simulated push (docs/cli.md, "simulate").
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/mechanics/scene_push.hpp"

namespace clutterplan {

/// {"engine", "source" (where predictions came from: "pushdb" or "quasistatic"), "hand_travel", "objects": [{name, pressure, initial_pose, final_pose, moved,
/// graspable_at, trajectory: [[s, x, y, yaw_deg], ...]}], "graspable_at", "collisions": [{a, b,
/// pressure, at}]}. Poses [x, y, yaw_deg] in the world frame. indent < 0: one line.
CLUTTERPLAN_API std::string pushPredictionToJson(const Scene& scene,
                                                 const ScenePushPrediction& prediction,
                                                 const std::string& engine,
                                                 const std::string& source, int indent = -1);

}  // namespace clutterplan
