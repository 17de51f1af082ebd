#pragma once
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"

namespace clutterplan {

/// Convex hull of a point set, counter-clockwise, without collinear points (Andrew's monotone
/// chain). Fewer than 3 distinct points give the distinct points.
CLUTTERPLAN_API std::vector<Vec2> convexHull(std::vector<Vec2> points);

}  // namespace clutterplan
