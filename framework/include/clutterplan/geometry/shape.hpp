#pragma once
// Planar shapes of object footprints, obstacles and hand parts. Each shape is expressed in its own
// frame; for an object that frame has its origin at the centre of mass (COM). Shapes validate in
// their constructors: a box with a negative size or a clockwise polygon cannot exist.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"

namespace clutterplan {

/// Axis-aligned rectangle centred on its frame's origin; size = full extent along x and y.
class CLUTTERPLAN_API Box {
 public:
  /// Throws InvalidArgument unless both sides of `size` [m] are positive and finite.
  explicit Box(const Vec2& size);
  /// Full extent along x and y [m].
  const Vec2& size() const { return size_; }
  /// Half the size [m]: the corner in the +x, +y quadrant.
  Vec2 halfExtents() const { return 0.5 * size_; }

 private:
  Vec2 size_;
};

/// Disc centred on its frame's origin.
class CLUTTERPLAN_API Circle {
 public:
  /// Throws InvalidArgument unless `radius` [m] is positive and finite.
  explicit Circle(double radius);
  /// The disc's radius [m].
  double radius() const { return radius_; }

 private:
  double radius_;
};

/// Convex polygon with counter-clockwise vertices, in its own frame.
class CLUTTERPLAN_API ConvexPolygon {
 public:
  /// Throws InvalidArgument with the reason validate() gives.
  explicit ConvexPolygon(std::vector<Vec2> vertices);

  /// Why these vertices do not form a valid polygon (≥ 3 finite vertices, counter-clockwise,
  /// strictly convex, no repeated or collinear vertices, non-zero area), or nullopt if they do.
  /// A concave outline is told to use its convex hull.
  static std::optional<std::string> validate(const std::vector<Vec2>& vertices);

  /// The vertices, counter-clockwise, in the polygon's frame [m].
  const std::vector<Vec2>& vertices() const { return vertices_; }
  /// Number of vertices.
  std::size_t size() const { return vertices_.size(); }

 private:
  std::vector<Vec2> vertices_;
};

/// Which of its alternatives a Shape holds, in the order of Shape::Variant.
enum class ShapeType { kBox, kCircle, kPolygon };

/// "box", "circle" or "polygon", as scene files spell the shape's `type`.
CLUTTERPLAN_API const char* toString(ShapeType type);

/// A footprint: one of Box, Circle, ConvexPolygon. A value type.
class CLUTTERPLAN_API Shape {
 public:
  /// The alternatives, in ShapeType order.
  using Variant = std::variant<Box, Circle, ConvexPolygon>;

  /// A box footprint (implicit, so a Box can be passed where a Shape is expected).
  Shape(Box box) : v_(std::move(box)) {}                      // NOLINT(runtime/explicit)
  /// As above, for a circle.
  Shape(Circle circle) : v_(std::move(circle)) {}             // NOLINT(runtime/explicit)
  /// As above, for a convex polygon.
  Shape(ConvexPolygon polygon) : v_(std::move(polygon)) {}    // NOLINT(runtime/explicit)

  /// Which alternative this shape holds.
  ShapeType type() const { return static_cast<ShapeType>(v_.index()); }
  /// The held alternative, for std::visit.
  const Variant& variant() const { return v_; }
  /// The box, or nullptr if this shape is not one.
  const Box* asBox() const { return std::get_if<Box>(&v_); }
  /// The circle, or nullptr if this shape is not one.
  const Circle* asCircle() const { return std::get_if<Circle>(&v_); }
  /// The polygon, or nullptr if this shape is not one.
  const ConvexPolygon* asPolygon() const { return std::get_if<ConvexPolygon>(&v_); }

  /// Area of the footprint [m²].
  double area() const;
  /// Length of the footprint's boundary [m].
  double perimeter() const;
  /// Area centroid in the shape's frame.
  Vec2 centroid() const;
  /// Largest distance from the shape frame's origin to any point of the shape.
  double boundingRadius() const;

  /// Vertices (counter-clockwise) of a box or polygon; empty for a circle.
  std::vector<Vec2> vertices() const;
  /// An inscribed polygon approximating the shape: the exact vertices of a box or polygon; for a
  /// circle `circleSegments` vertices on its boundary.
  std::vector<Vec2> polygonApproximation(int circleSegments = 32) const;

  /// ∫ |x − p| dA over the shape's area: exact closed form for a box or polygon, and for a
  /// circle about its centre; otherwise a 512-point quadrature for a circle.
  double areaMomentAbout(const Vec2& p) const;
  /// ∫ |x − p| ds along the shape's boundary, exact and approximated as areaMomentAbout is.
  double boundaryMomentAbout(const Vec2& p) const;

  /// True if the point (in the shape frame) is inside or on the boundary.
  bool contains(const Vec2& p, double tolerance = 0.0) const;

  /// The smallest turn about the shape frame's origin that maps the footprint onto itself: 0 for
  /// a disc centred there (every turn does), π/2 for a square, π for a rectangle, 2π/n for a
  /// polygon with n-fold symmetry (vertices within 1e-9 m), else 2π. Two poses whose yaws differ
  /// by a multiple of it have the same footprint.
  double rotationalSymmetry() const;

 private:
  Variant v_;
};

/// A shape placed in a parent frame.
struct PlacedShape {
  Shape shape;  ///< in its own frame S
  Pose2 X_PS;  ///< pose of the shape's frame in the parent frame
};

}  // namespace clutterplan
