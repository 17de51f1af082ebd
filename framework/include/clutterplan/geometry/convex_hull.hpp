#pragma once
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"

namespace clutterplan {

/// Relative tolerance for collinear and coincident vertices, scaled by the largest coordinate:
/// what ConvexPolygon refuses, and what convexHull leaves out.
inline constexpr double kPolygonDegeneracy = 1e-9;

/// Convex hull of a point set, counter-clockwise, without collinear points (Andrew's monotone
/// chain): a point whose turn is within kPolygonDegeneracy of straight is left out, so that a
/// hull of three or more points is always a valid ConvexPolygon (a box swept along its own side
/// gives a rectangle, whatever the rounding of its corners). Fewer than 3 distinct points give
/// the distinct points.
CLUTTERPLAN_API std::vector<Vec2> convexHull(std::vector<Vec2> points);
/// convexHull(points) written into `hull`, whose room is reused (for callers that make many
/// hulls); `points` is sorted and left without duplicates.
CLUTTERPLAN_API void convexHullInto(std::vector<Vec2>& points, std::vector<Vec2>& hull);

}  // namespace clutterplan
