#pragma once
// Fewer vertices for a footprint without ever making it smaller: a convex polygon with more
// vertices than the planner takes is replaced by one that contains it, as close as the vertex
// budget allows. A smaller footprint would miss collisions; a larger one only makes the planner
// more cautious by the enclosure's error.
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"

namespace clutterplan {

/// The error an enclosing simplification of a scene footprint aims for [m] (docs/scene-format.md,
/// "Polygons with many vertices").
inline constexpr double kFootprintEnclosureTolerance = 1e-4;

/// What enclosingPolygon returns: the enclosing polygon and how far it reaches outside the input.
struct EnclosingPolygon {
  std::vector<Vec2> vertices;  ///< counter-clockwise, convex, containing the input
  /// Hausdorff distance from the input: the farthest any point of `vertices` lies outside it [m].
  double error = 0.0;
};

/// A convex polygon of at most `maxVertices` (≥ 3) vertices that contains the convex,
/// counter-clockwise polygon `vertices`: its sides lie on lines of the given edges, chosen so that
/// the farthest corner is as close as such sides allow (bisection on that distance; for each
/// distance, a walk round the polygon taking the farthest next side whose corner stays within
/// it). Returns the input unchanged (error 0) when it is small enough already. Throws
/// InvalidArgument on fewer than 3 vertices or maxVertices < 3.
CLUTTERPLAN_API EnclosingPolygon enclosingPolygon(const std::vector<Vec2>& vertices,
                                                  int maxVertices);

}  // namespace clutterplan
