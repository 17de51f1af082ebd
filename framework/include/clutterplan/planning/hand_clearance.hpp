#pragma once
// How far the open hand is from everything in a planning context's state: for motions between
// actions (transits), which must keep clear of every obstacle and every pose sample of every
// object.
#include <optional>
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/planning/planning_context.hpp"

namespace clutterplan {

/// How far the open hand (or a footprint) is from the nearest obstacle or object sample.
struct HandClearance {
  /// Smallest distance from a hand part to an obstacle or object sample, capped at the query's
  /// `upTo`; 0 when something touches or overlaps the hand.
  double distance = 0.0;
  /// What is that near (an obstacle's or object's name), empty when nothing is within `upTo`.
  std::string nearest;
  std::optional<std::size_t> nearestObject;  ///< its scene index, when it is an object
};

/// The hand at X_WH against the context's obstacles and object samples within `upTo` [m],
/// leaving out the samples of `ignored` (an object the hand holds) if given.
CLUTTERPLAN_API HandClearance handClearance(const PlanningContext& context, const Pose2& X_WH,
                                            double upTo,
                                            std::optional<std::size_t> ignored = std::nullopt);

/// Whether the hand at X_WH keeps at least `clearance` [m] from every obstacle and object
/// sample: handClearance(context, X_WH, clearance).distance >= clearance, answered at the first
/// footprint that comes closer (a transit's validity check asks this for every state).
CLUTTERPLAN_API bool handKeepsClearance(const PlanningContext& context, const Pose2& X_WH,
                                        double clearance);

/// The same for any footprint in the world frame (an object about to be set down).
CLUTTERPLAN_API HandClearance footprintClearance(const PlanningContext& context,
                                                 const RoundedConvex& region, double upTo,
                                                 std::optional<std::size_t> ignored = std::nullopt);

/// Whether a hand part at X_WH overlaps an obstacle or an object sample by more than
/// `tolerance` [m] (touching is not overlapping).
CLUTTERPLAN_API bool handOverlaps(const PlanningContext& context, const Pose2& X_WH,
                                  double tolerance);

}  // namespace clutterplan
