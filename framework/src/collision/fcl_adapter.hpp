#pragma once
// Conversion of planar shapes to FCL geometry: prisms extruded symmetrically about z = 0, so two
// prisms overlap in 3-D exactly when their footprints overlap in the plane.
#include <fcl/fcl.h>

#include <memory>

#include "clutterplan/geometry/shape.hpp"

namespace clutterplan::detail {

/// Extrusion height of every prism [m]; any positive value gives the same planar answers.
inline constexpr double kPrismHeight = 1.0;

std::shared_ptr<fcl::CollisionGeometryd> toFclGeometry(const Shape& shape);
fcl::Transform3d toFclTransform(const Pose2& X_WS);

}  // namespace clutterplan::detail
