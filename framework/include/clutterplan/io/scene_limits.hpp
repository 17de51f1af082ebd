#pragma once
// The largest and smallest numbers a scene may hold, chosen for tabletop manipulation and checked
// when a scene loads (located errors), so that nothing downstream (FCL, the push engine, the
// push-table builder) sees a value it cannot handle. docs/scene-format.md, "Limits", lists them.
#include <cstddef>

namespace clutterplan::limits {

/// Smallest extent of a footprint: a box's sides, a circle's diameter, a polygon's width and
/// height [m].
inline constexpr double kMinExtent = 1e-3;
/// Largest extent of an object's footprint (and of a pusher's) [m]: larger values are probably
/// millimetres.
inline constexpr double kMaxObjectExtent = 1.0;
/// Largest extent of an obstacle's footprint (walls, shelves, table edges) [m].
inline constexpr double kMaxObstacleExtent = 5.0;
/// Largest |x| and |y| of a pose, a support extent or a polygon vertex [m].
inline constexpr double kMaxCoordinate = 10.0;
/// Largest |yaw| of a pose [deg] (ten turns: any yaw is one within a turn).
inline constexpr double kMaxYawDeg = 3600.0;
/// Largest dimension of a gripper (opening, finger length and width, palm depth, height) [m].
inline constexpr double kMaxGripperDimension = 0.5;
/// Largest friction coefficient (hand–object, object–support).
inline constexpr double kMaxFriction = 5.0;
/// Largest standard deviation of an object's position estimate (σx, σy) [m].
inline constexpr double kMaxSigmaPosition = 0.05;
/// Largest standard deviation of an object's yaw estimate [deg].
inline constexpr double kMaxSigmaYawDeg = 30.0;
/// Most objects in a scene.
inline constexpr std::size_t kMaxObjects = 200;
/// Most obstacles in a scene.
inline constexpr std::size_t kMaxObstacles = 500;
/// Most pose samples per uncertain object (planner.uncertainty_samples).
inline constexpr int kMaxUncertaintySamples = 100;
/// Most candidates of the planner's grid (approach directions × lateral offsets).
inline constexpr std::size_t kMaxCandidates = 100000;
/// Largest |value| of the planner's approach_deg range [deg].
inline constexpr double kMaxApproachDeg = 3600.0;
/// Largest |value| of the planner's lateral_offset range [m].
inline constexpr double kMaxLateralOffset = 1.0;
/// Most actions of a task plan (planner.task.max_actions), the final grasp included.
inline constexpr int kMaxTaskActions = 8;
/// Longest time budget of a task plan (planner.task.time_budget_s) [s].
inline constexpr double kMaxTaskTimeBudgetS = 3600.0;
/// Largest clearance transits keep (planner.task.transit_clearance) [m].
inline constexpr double kMaxTransitClearance = 0.05;
/// Largest clearance pushed objects keep (planner.task.push_clearance) [m].
inline constexpr double kMaxPushClearance = 0.01;

}  // namespace clutterplan::limits
