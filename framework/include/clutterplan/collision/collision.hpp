#pragma once
// Planar collision queries between shapes placed in a common frame. Shapes are extruded into
// prisms and handed to FCL behind this adapter; no FCL type appears in the API.
#include <optional>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/shape.hpp"

namespace clutterplan {

/// Penetration up to this depth counts as touching, not overlapping [m].
inline constexpr double kContactTolerance = 1e-6;

/// Signed distance between two placed shapes: the gap if apart, minus the penetration depth if
/// they overlap (0 when they touch).
CLUTTERPLAN_API double signedDistance(const Shape& a, const Pose2& X_WA, const Shape& b,
                                      const Pose2& X_WB);

/// True if the shapes overlap by more than `tolerance` (touching is not overlapping).
CLUTTERPLAN_API bool overlaps(const Shape& a, const Pose2& X_WA, const Shape& b, const Pose2& X_WB,
                              double tolerance = kContactTolerance);

/// Shape a translates (without turning) from X_WA by `displacement` (world frame). Returns the
/// fraction in [0, 1] of the motion at which it first touches b, or nullopt if it never does.
/// Returns 0 if they already overlap.
CLUTTERPLAN_API std::optional<double> firstContactAlongTranslation(const Shape& a, const Pose2& X_WA,
                                                                   const Vec2& displacement,
                                                                   const Shape& b,
                                                                   const Pose2& X_WB,
                                                                   double tolerance = kContactTolerance);

/// True if the region swept by shape a translating from X_WA by `displacement` overlaps b.
CLUTTERPLAN_API bool sweptOverlaps(const Shape& a, const Pose2& X_WA, const Vec2& displacement,
                                   const Shape& b, const Pose2& X_WB,
                                   double tolerance = kContactTolerance);

}  // namespace clutterplan
