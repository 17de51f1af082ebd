#pragma once
// Transits: the open hand's collision-free planar motion between actions (from its rest pose to
// the first action's start, and from where one action leaves it to the next one's). Planned
// with OMPL over SE(2) for the hand's footprint against the predicted scene (every obstacle,
// every pose sample of every object), after a straight line is tried first. OMPL's types stay in
// the adapter (ompl_transit.cpp); this header speaks Pose2.
#include <cstdint>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/planning/planning_context.hpp"
#include "clutterplan/planning/termination.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// One transit to plan: from where to where, how far from everything, and how hard to try.
struct TransitRequest {
  Pose2 X_WH_from;  ///< the hand's pose where the transit starts
  Pose2 X_WH_to;    ///< the hand's pose where it ends
  /// Every pose of the motion keeps the hand at least this far from everything [m].
  double clearance = 0.005;
  /// The hand's position stays in here (the workspace: transitBounds()).
  WorldRect bounds;
  std::uint64_t seed = 1;  ///< the sampler's; the same seed gives the same motion
  /// RRTConnect iterations before giving up (a node budget, so the outcome does not depend on
  /// the machine's speed); `stop` may cut it sooner.
  int maxIterations = 1500;
  TerminationCondition stop;  ///< cuts RRTConnect short, which then finds no transit
};

/// A planned transit, or why none was found.
struct CLUTTERPLAN_API Transit {
  bool found = false;  ///< a collision-free motion was found
  /// X_WH from X_WH_from to X_WH_to; motion between consecutive waypoints is linear in x, y and
  /// the shorter way round in yaw.
  std::vector<Pose2> waypoints;
  std::string failure;  ///< why not, when !found

  /// Distance the hand's origin travels [m] (rotation in place counts nothing).
  double length() const;
};

/// The region a scene's transits may use: everything in the scene (every object sample, every
/// obstacle) and `extra` poses (the rest pose), grown by the hand's reach and a margin.
CLUTTERPLAN_API WorldRect transitBounds(const PlanningContext& context,
                                        const std::vector<Pose2>& extra);

/// Whether the hand at X_WH keeps `clearance` from everything in the context's state, and
/// inside `bounds`.
CLUTTERPLAN_API bool handIsClear(const PlanningContext& context, const Pose2& X_WH,
                                 double clearance, const WorldRect& bounds);

/// Plans a transit in the context's state: the straight motion if it is clear, else RRTConnect
/// over SE(2), shortcut greedily (each waypoint joined to the farthest later one it sees).
CLUTTERPLAN_API Transit planTransit(const PlanningContext& context, const TransitRequest& request);

}  // namespace clutterplan
