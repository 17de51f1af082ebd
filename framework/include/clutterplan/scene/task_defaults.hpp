#pragma once
// Where a task plan's hand waits and where it may set objects down, when the scene's
// `planner.task` does not say (docs/task-planner.md): both outside everything the scene holds.
#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// The default rest pose: facing the scene's mean approach direction (0° where its approach
/// directions cover the circle), 0.25 m beyond everything in the scene on the side the hand
/// comes from, centred on the scene.
CLUTTERPLAN_API Pose2 defaultRestPose(const Scene& scene);

/// The default place region: a 0.30 × 0.30 m square beside the scene, on the left of the hand at
/// its default rest pose (its +y), 0.10 m beyond everything in the scene, centred along the
/// approach on the scene (a side table). Axis-aligned: its extent along the world axes.
CLUTTERPLAN_API WorldRect defaultPlaceRegion(const Scene& scene);

/// planner.task.place_region, else defaultPlaceRegion.
CLUTTERPLAN_API WorldRect placeRegionOf(const Scene& scene);

}  // namespace clutterplan
