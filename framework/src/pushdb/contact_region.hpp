#pragma once
// Where a straight push along the hand's +x first touches an object: for an object at
// (x, y, yaw) in the hand frame, the x-interval of poses that overlap each hand part. Exact for
// convex polygons and discs (the Minkowski sum of a part and the reflected object, rounded by the
// discs' radii, cut by the line at height y). Private to the pushdb layer.
#include <optional>
#include <vector>

#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/geometry/shape.hpp"
#include "clutterplan/scene/hand.hpp"

namespace clutterplan::pushdb_detail {

/// A convex shape as a polygon (counter-clockwise, or a single point for a disc) rounded by a
/// radius (0 for a polygon).
struct RoundedPolygon {
  std::vector<Vec2> vertices;
  std::vector<Vec2> normals;  // outward unit normal of edge i (vertex i to i+1); empty for a point
  double radius = 0.0;
};

/// The shape placed at X_PS in a parent frame.
RoundedPolygon roundedPolygonOf(const Shape& shape, const Pose2& X_PS);

/// Object poses x along the line at height y that touch or overlap part A (closed interval).
struct XInterval {
  double lo;
  double hi;
  int hiPart = -1;  // ContactRegion::at: the hand part that sets `hi` (the first one touched)
};

/// A non-owning view of a RoundedPolygon.
struct PolygonView {
  const Vec2* vertices;
  const Vec2* normals;
  std::size_t vertexCount;
  std::size_t normalCount;
  double radius;
};

inline PolygonView viewOf(const RoundedPolygon& p) {
  return {p.vertices.data(), p.normals.data(), p.vertices.size(), p.normals.size(), p.radius};
}

/// For an object whose reflected, rotated outline is `minusObject` (vertices −R(yaw)·b, radius r),
/// the closed x-interval at height y for which it touches or overlaps `part`; nullopt if the line
/// misses the Minkowski sum.
std::optional<XInterval> overlapInterval(const PolygonView& part, const PolygonView& minusObject,
                                         double y);

/// The hand's parts and the object outline, prepared once; queries allocate nothing.
class ContactRegion {
 public:
  ContactRegion(const std::vector<HandPart>& parts, const Shape& object);

  /// For the object at height y with yaw: hi = the largest x at which it touches the hand (the
  /// contact pose of a push along +x), lo = the smallest. nullopt: the push never touches it.
  std::optional<XInterval> at(double y, double yaw) const;

  /// Extent of the hand's parts along y (for the grid's y range).
  double handMinY() const { return handMinY_; }
  double handMaxY() const { return handMaxY_; }

 private:
  std::vector<RoundedPolygon> parts_;
  std::vector<std::pair<double, double>> partY_;  // y extent of each part, radius included
  RoundedPolygon object_;                         // at the origin, yaw 0
  double objectRadius_ = 0.0;                     // bounding radius about the COM
  double handMinY_ = 0.0;
  double handMaxY_ = 0.0;
};

}  // namespace clutterplan::pushdb_detail
