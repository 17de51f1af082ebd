#pragma once
// A fast, allocation-free planar collision kernel for the planner's hot path: convex polygons
// rounded by a radius (a disc is a point with a radius, a swept disc a segment with one), with
// exact separation distance. The FCL-backed functions in collision.hpp answer the same
// questions for the API and for validation; tests check the two agree.
#include <algorithm>
#include <array>
#include <limits>
#include <span>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/shape.hpp"

namespace clutterplan {

/// An axis-aligned bounding box in the plane. The default box is empty (min +∞, max −∞), so
/// extending it by a box gives that box.
struct Aabb {
  Vec2 min = Vec2::Constant(std::numeric_limits<double>::infinity());   ///< lower corner [m]
  Vec2 max = Vec2::Constant(-std::numeric_limits<double>::infinity());  ///< upper corner [m]

  /// True if the boxes overlap or, along both x and y, lie at most `margin` [m] apart.
  bool overlaps(const Aabb& o, double margin = 0.0) const {
    return min.x() <= o.max.x() + margin && o.min.x() <= max.x() + margin &&
           min.y() <= o.max.y() + margin && o.min.y() <= max.y() + margin;
  }
  /// Grows this box to the smallest box that contains both it and `o`.
  void extend(const Aabb& o) {
    min = min.cwiseMin(o.min);
    max = max.cwiseMax(o.max);
  }
};

/// The Minkowski sum of a convex polygon (its "core", 1 to kMaxVertices points, counter-
/// clockwise) and a disc of `radius`.
class CLUTTERPLAN_API RoundedConvex {
 public:
  /// The most core vertices a region holds (inline, no allocation).
  static constexpr int kMaxVertices = 128;
  /// The most vertices a placed shape may have, so that a swept one always fits. Scenes'
  /// larger polygons are planned with an enclosing simplification (simplifyFootprints).
  static constexpr int kMaxOutlineVertices = kMaxVertices / 2;

  RoundedConvex() = default;
  /// A copy of `other`, which copies the vertices in use only (a region has room for
  /// kMaxVertices, 2 kB).
  RoundedConvex(const RoundedConvex& other) noexcept { *this = other; }
  /// Becomes a copy of `other`, copying the vertices in use only.
  RoundedConvex& operator=(const RoundedConvex& other) noexcept {
    std::copy_n(other.core_.begin(), other.count_, core_.begin());
    count_ = other.count_;
    radius_ = other.radius_;
    bounds_ = other.bounds_;
    return *this;
  }
  /// A shape placed in the world. Polygons with more than kMaxOutlineVertices vertices are
  /// rejected (InvalidArgument), so a swept polygon always fits.
  static RoundedConvex fromShape(const Shape& shape, const Pose2& X_WS);
  /// The region swept by `a` translating by `displacement`: hull(core, core + d), same radius.
  static RoundedConvex swept(const RoundedConvex& a, const Vec2& displacement);
  /// A region containing each of `regions` grown by `margin`: the hull of their cores with the
  /// largest radius plus `margin`. Where that hull would have more than kMaxVertices vertices,
  /// its bounding box stands in (larger still). At least one region.
  static RoundedConvex hullOf(const RoundedConvex* regions, int count, double margin);
  /// The hull of `points` (at least one) rounded by `radius`, with the same bounding-box
  /// stand-in as hullOf.
  static RoundedConvex hullOfPoints(std::vector<Vec2> points, double radius);
  /// The same, of points it copies (into room kept per thread, so that none is allocated).
  static RoundedConvex hullOfPoints(std::span<const Vec2> points, double radius);

  /// Number of core vertices (1 for a disc; 0 for a default-constructed region).
  int size() const { return count_; }
  /// Core vertex `i` for i in [0, size()) [m]; unchecked.
  const Vec2& vertex(int i) const { return core_[static_cast<std::size_t>(i)]; }
  /// The core vertices in use.
  std::span<const Vec2> vertices() const {
    return {core_.data(), static_cast<std::size_t>(count_)};
  }
  /// Radius of the disc the core is rounded by [m] (0 for a polygon).
  double radius() const { return radius_; }
  /// Bounding box of the whole region, rounding included.
  const Aabb& bounds() const { return bounds_; }

 private:
  void finish();

  friend class ShapeOutline;

  // Vertices [0, count_) are the core; the rest are left unset (not zeroed: regions are made
  // and copied in hot loops).
  std::array<Vec2, kMaxVertices> core_;
  int count_ = 0;
  double radius_ = 0.0;
  Aabb bounds_;
};

/// A shape's outline in its own frame, extracted once, so that placing it in the world (as
/// RoundedConvex::fromShape does, with the same numbers) allocates nothing: for the hot loops
/// that place the same footprints at many poses.
class CLUTTERPLAN_API ShapeOutline {
 public:
  ShapeOutline() = default;
  /// Extracts the outline of `shape`. Throws InvalidArgument for a polygon of more than
  /// RoundedConvex::kMaxOutlineVertices vertices, as RoundedConvex::fromShape does.
  explicit ShapeOutline(const Shape& shape);
  /// Equal to RoundedConvex::fromShape(shape, X_WS).
  RoundedConvex placed(const Pose2& X_WS) const {
    RoundedConvex out;
    placeInto(X_WS, out);
    return out;
  }
  /// As placed(), written into `out` (which is overwritten) rather than returned.
  void placeInto(const Pose2& X_WS, RoundedConvex& out) const {
    placeInto(X_WS, X_WS.translation(), out);
  }
  /// Placed with the rotation of `rotation` and the translation `p_WS`: the same numbers as the
  /// pose (p_WS, rotation.yaw()), without computing its sine and cosine again.
  void placeInto(const Pose2& rotation, const Vec2& p_WS, RoundedConvex& out) const;
  /// Largest distance of a core vertex from the shape's origin (0 for a disc, whose outline a
  /// turn about its centre leaves unchanged).
  double coreRadius() const;
  /// The rounding of its placed regions (the disc's radius, 0 for a polygon).
  double rounding() const { return radius_; }
  /// Largest extent along y of the outline turned by any yaw in [yawFrom, yawTo] (yawTo ≥
  /// yawFrom): an upper bound, the sum of the highest and the lowest any vertex reaches over the
  /// turn; exact where the two are reached at the same yaw, as for a shape symmetric about its
  /// origin, and at yawFrom == yawTo.
  double widthAlongYOverTurn(double yawFrom, double yawTo) const;

 private:
  std::array<Vec2, RoundedConvex::kMaxOutlineVertices> vertices_{};
  int count_ = 0;        ///< 0 for a disc
  double radius_ = 0.0;  ///< the disc's, 0 for a polygon
};

/// Distance between the two regions, ≥ 0; 0 when they touch or overlap.
CLUTTERPLAN_API double separation(const RoundedConvex& a, const RoundedConvex& b);

/// True if the regions overlap by more than `tolerance`: their cores come closer than
/// ra + rb − tolerance, or (polygon cores) intersect with penetration deeper than `tolerance`.
/// A negative tolerance asks whether they come closer than −tolerance.
CLUTTERPLAN_API bool overlapsDeeperThan(const RoundedConvex& a, const RoundedConvex& b,
                                        double tolerance);
/// The same answer; where it is false because an edge normal of one core shows the cores apart
/// by at least ra + rb − tolerance (and by more than nothing), that normal is written to
/// `apartAlong`, turned to point from a to b (unit). Otherwise `apartAlong` is left as it was.
/// Callers that test many similar pairs try the last such direction first (apartAlong()).
CLUTTERPLAN_API bool overlapsDeeperThan(const RoundedConvex& a, const RoundedConvex& b,
                                        double tolerance, Vec2& apartAlong);

/// The least and the largest projection of a set of points on a direction [m].
struct AxisSpan {
  double lo = std::numeric_limits<double>::infinity();   ///< the least (∞: no points) [m]
  double hi = -std::numeric_limits<double>::infinity();  ///< the largest (−∞: no points) [m]
};
/// The span of `points` on the unit direction `u`.
inline AxisSpan spanAlong(std::span<const Vec2> points, const Vec2& u) {
  AxisSpan out;
  for (const Vec2& p : points) {
    const double d = u.dot(p);
    out.lo = std::min(out.lo, d);
    out.hi = std::max(out.hi, d);
  }
  return out;
}
/// Whether two regions whose cores span `a` and `b` along a unit direction (b beyond a) are
/// shown apart by it: b's least projection exceeds a's largest by at least `rounding` (the sum
/// of their radii) less `tolerance`, and by more than nothing. Where true, overlapsDeeperThan is
/// false for them: a projection on any direction bounds the cores' distance from below.
inline bool apartAlong(const AxisSpan& a, const AxisSpan& b, double rounding, double tolerance) {
  const double gap = b.lo - a.hi;
  return gap > 0.0 && gap >= rounding - tolerance;
}

/// How deep the regions overlap: a lower bound on the shortest translation of one that leaves
/// them no longer overlapping (their penetration depth), exact where both cores are polygons;
/// where they are apart, minus their separation. Moved by less than overlapDepth − tolerance in
/// any direction, two regions still overlap deeper than `tolerance` (overlapsDeeperThan).
CLUTTERPLAN_API double overlapDepth(const RoundedConvex& a, const RoundedConvex& b);

}  // namespace clutterplan
