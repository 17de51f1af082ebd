#pragma once
// Closest features of two convex outlines (polygons or exact discs), written for the push loop:
// it runs once per hand part per integration step, so outlines are prepared once and re-placed
// without allocation.
#include <array>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/geometry/shape.hpp"

namespace clutterplan {

/// A shape's outline placed in some parent frame: an exact disc, or a convex polygon with its
/// outward edge normals (edge i runs from vertex i to vertex i+1).
class CLUTTERPLAN_API ConvexOutline {
 public:
  /// Prepares the outline of `shape` and places it at X_PS (the shape frame S in the parent).
  explicit ConvexOutline(const Shape& shape, const Pose2& X_PS = Pose2());

  /// Moves the outline to pose X_PS (of the shape frame in the parent frame). No allocation.
  void place(const Pose2& X_PS);

  /// True for an exact disc (radius() > 0); false for a polygon.
  bool isCircle() const { return radius_ > 0.0; }
  /// The disc's radius [m]; 0 for a polygon.
  double radius() const { return radius_; }
  /// The shape frame's origin in the parent frame (a disc's centre).
  const Vec2& center() const { return center_; }
  /// The polygon's vertices in the parent frame, counter-clockwise; empty for a disc.
  const std::vector<Vec2>& vertices() const { return vertices_; }
  /// Unit outward normal of each edge in the parent frame; empty for a disc.
  const std::vector<Vec2>& normals() const { return normals_; }

 private:
  double radius_ = 0.0;
  Vec2 localCenter_ = Vec2::Zero();
  Vec2 center_ = Vec2::Zero();
  std::vector<Vec2> localVertices_, localNormals_;
  std::vector<Vec2> vertices_, normals_;
};

/// One contact point between outlines a and b, in their common parent frame.
struct OutlineContact {
  Vec2 point = Vec2::Zero();    ///< on b's boundary
  Vec2 normal = Vec2::UnitX();  ///< unit, from a into b
  double gap = 0.0;             ///< separation along the normal; negative when the outlines overlap
};

/// What collideOutlines() found: up to two contacts, and the outlines' separation.
struct OutlineContacts {
  int count = 0;                           ///< contacts in `points` (0, 1 or 2)
  std::array<OutlineContact, 2> points{};  ///< the first `count` are set
  /// A lower bound on the distance between the outlines (exact for discs, and for polygons whose
  /// closest features are an edge and a vertex); negative: an overlap of at least that depth.
  double separation = 0.0;
};

/// Contacts of a against b whose gap is ≤ maxGap. A face parallel to a face within maxGap gives
/// the two ends of the overlap as two contacts (a line contact); otherwise at most one point.
/// Polygons use the reference-face / incident-edge clipping of Box2D's manifold; discs are exact.
CLUTTERPLAN_API OutlineContacts collideOutlines(const ConvexOutline& a, const ConvexOutline& b,
                                                double maxGap);

}  // namespace clutterplan
