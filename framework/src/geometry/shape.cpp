#include "clutterplan/geometry/shape.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "clutterplan/core/error.hpp"
#include "clutterplan/geometry/convex_hull.hpp"

namespace clutterplan {
namespace {

// Relative tolerance for collinearity and repeated vertices, scaled by the polygon's size: the
// one convexHull uses, so its hulls are valid polygons.
constexpr double kRelativeDegeneracy = kPolygonDegeneracy;

// ∫ sqrt(d² + t²) dt, an antiderivative (d ≥ 0).
double segmentDistancePrimitive(double d, double t) {
  if (d < 1e-300) return 0.5 * t * std::abs(t);
  return 0.5 * (t * std::hypot(d, t) + d * d * std::asinh(t / d));
}

// Signed ∫ |x| dA over the triangle (origin, a, b): positive when counter-clockwise. Exact: in polar
// coordinates about the origin the integrand is r·r dr dθ, and the far edge lies at distance d.
double triangleAreaMomentAboutOrigin(const Vec2& a, const Vec2& b) {
  const Vec2 edge = b - a;
  const double length = edge.norm();
  if (length == 0.0) return 0.0;
  const Vec2 e = edge / length;
  const double signedDistance = cross(a, b) / length;
  const double d = std::abs(signedDistance);
  if (d == 0.0) return 0.0;
  const double ta = a.dot(e);
  const double tb = b.dot(e);
  const double unsignedMoment =
      (d / 3.0) * (segmentDistancePrimitive(d, tb) - segmentDistancePrimitive(d, ta));
  return signedDistance > 0 ? unsignedMoment : -unsignedMoment;
}

// ∫ |x| ds along the segment a→b (exact).
double segmentBoundaryMomentAboutOrigin(const Vec2& a, const Vec2& b) {
  const Vec2 edge = b - a;
  const double length = edge.norm();
  if (length == 0.0) return 0.0;
  const Vec2 e = edge / length;
  const double d = std::abs(cross(a, b)) / length;
  return segmentDistancePrimitive(d, b.dot(e)) - segmentDistancePrimitive(d, a.dot(e));
}

std::vector<Vec2> boxVertices(const Box& box) {
  const Vec2 h = box.halfExtents();
  return {{-h.x(), -h.y()}, {h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}};
}

double polygonArea(const std::vector<Vec2>& v) {
  double twiceArea = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) twiceArea += cross(v[i], v[(i + 1) % v.size()]);
  return 0.5 * twiceArea;
}

// What to do about a concave outline: footprints are convex, and the hull contains the outline,
// so planning with it never misses a collision (it is only more cautious about dents).
std::string concaveHint(const std::vector<Vec2>& v) {
  const std::size_t hull = convexHull(v).size();
  return fmt::format(
      "footprints must be convex: give the outline's convex hull instead ({} of "
      "these {} vertices, counter-clockwise)",
      hull, v.size());
}

// Number of trapezoid samples for periodic integrals over a circle; the integrands are smooth
// and periodic, so the rule converges exponentially.
constexpr int kCircleQuadrature = 512;

}  // namespace

Box::Box(const Vec2& size) : size_(size) {
  if (!(std::isfinite(size.x()) && std::isfinite(size.y()) && size.x() > 0 && size.y() > 0)) {
    throw InvalidArgument(fmt::format("box size must be two positive finite numbers, got [{}, {}]",
                                      size.x(), size.y()));
  }
}

Circle::Circle(double radius) : radius_(radius) {
  if (!(std::isfinite(radius) && radius > 0)) {
    throw InvalidArgument(fmt::format("circle radius must be positive and finite, got {}", radius));
  }
}

std::optional<std::string> ConvexPolygon::validate(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  if (n < 3) return fmt::format("a polygon needs at least 3 vertices, got {}", n);
  double scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i].x()) || !std::isfinite(v[i].y())) {
      return fmt::format("vertex {} is not finite", i);
    }
    scale = std::max(scale, v[i].cwiseAbs().maxCoeff());
  }
  for (std::size_t i = 0; i < n; ++i) {
    if ((v[(i + 1) % n] - v[i]).norm() <= kRelativeDegeneracy * scale) {
      return fmt::format("vertices {} and {} coincide", i, (i + 1) % n);
    }
  }
  const double area = polygonArea(v);
  if (std::abs(area) <= kRelativeDegeneracy * scale * scale) return std::string("zero area");
  if (area < 0) return std::string("vertices are clockwise; list them counter-clockwise");
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[(i + n - 1) % n];
    const Vec2& b = v[i];
    const Vec2& c = v[(i + 1) % n];
    const double turn = cross(b - a, c - b);
    if (std::abs(turn) <= kRelativeDegeneracy * scale * scale) {
      return fmt::format("vertex {} is collinear with its neighbours; leave it out", i);
    }
    if (turn < 0) {
      return fmt::format("not convex: the boundary turns clockwise at vertex {}; {}", i,
                         concaveHint(v));
    }
  }
  // A star polygon can turn left at every vertex yet wind twice: total turning must be 2π.
  double winding = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e0 = v[i] - v[(i + n - 1) % n];
    const Vec2 e1 = v[(i + 1) % n] - v[i];
    winding += std::atan2(cross(e0, e1), e0.dot(e1));
  }
  if (std::abs(winding - 2.0 * kPi) > 1e-6) {
    return "not convex: the boundary crosses itself; " + concaveHint(v);
  }
  return std::nullopt;
}

ConvexPolygon::ConvexPolygon(std::vector<Vec2> vertices) : vertices_(std::move(vertices)) {
  if (auto reason = validate(vertices_)) throw InvalidArgument("invalid polygon: " + *reason);
}

const char* toString(ShapeType type) {
  switch (type) {
    case ShapeType::kBox:
      return "box";
    case ShapeType::kCircle:
      return "circle";
    case ShapeType::kPolygon:
      return "polygon";
  }
  return "unknown";
}

std::vector<Vec2> Shape::vertices() const {
  if (const auto* box = asBox()) return boxVertices(*box);
  if (const auto* polygon = asPolygon()) return polygon->vertices();
  return {};
}

std::vector<Vec2> Shape::polygonApproximation(int circleSegments) const {
  if (const auto* circle = asCircle()) {
    std::vector<Vec2> out;
    out.reserve(static_cast<std::size_t>(circleSegments));
    for (int i = 0; i < circleSegments; ++i) {
      const double angle = 2.0 * kPi * i / circleSegments;
      out.emplace_back(circle->radius() * std::cos(angle), circle->radius() * std::sin(angle));
    }
    return out;
  }
  return vertices();
}

double Shape::area() const {
  if (const auto* circle = asCircle()) return kPi * circle->radius() * circle->radius();
  return polygonArea(vertices());
}

double Shape::perimeter() const {
  if (const auto* circle = asCircle()) return 2.0 * kPi * circle->radius();
  const auto v = vertices();
  double length = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) length += (v[(i + 1) % v.size()] - v[i]).norm();
  return length;
}

Vec2 Shape::centroid() const {
  if (asCircle()) return Vec2::Zero();
  const auto v = vertices();
  Vec2 sum = Vec2::Zero();
  double twiceArea = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    const double w = cross(a, b);
    sum += w * (a + b);
    twiceArea += w;
  }
  return sum / (3.0 * twiceArea);
}

double Shape::boundingRadius() const {
  if (const auto* circle = asCircle()) return circle->radius();
  double r = 0.0;
  for (const auto& p : vertices()) r = std::max(r, p.norm());
  return r;
}

double Shape::rotationalSymmetry() const {
  if (asCircle() != nullptr) return 0.0;
  if (const auto* box = asBox()) {
    return std::abs(box->size().x() - box->size().y()) <= 1e-12 ? 0.5 * kPi : kPi;
  }
  const std::vector<Vec2> v = vertices();
  const std::size_t n = v.size();
  // An n-gon can only be symmetric under turns of 2π/m with m dividing n; try the finest first.
  for (std::size_t m = n; m >= 2; --m) {
    if (n % m != 0) continue;
    const double turn = 2.0 * kPi / static_cast<double>(m);
    const double c = std::cos(turn);
    const double s = std::sin(turn);
    const std::size_t shift = n / m;  // vertex i must land on vertex i + shift
    bool symmetric = true;
    for (std::size_t i = 0; i < n && symmetric; ++i) {
      const Vec2 r(c * v[i].x() - s * v[i].y(), s * v[i].x() + c * v[i].y());
      symmetric = (r - v[(i + shift) % n]).norm() <= 1e-9;
    }
    if (symmetric) return turn;
  }
  return 2.0 * kPi;
}

double Shape::areaMomentAbout(const Vec2& p) const {
  if (const auto* circle = asCircle()) {
    const double radius = circle->radius();
    const Vec2 q = -p;  // circle centre relative to p
    if (q.norm() == 0.0) return 2.0 * kPi * radius * radius * radius / 3.0;
    // Polar coordinates about p: along direction u the disc spans r ∈ [r1, r2] with
    // r = q·u ± sqrt(R² − |q|² + (q·u)²); the integrand r·r dr integrates to (r2³ − r1³)/3.
    double sum = 0.0;
    for (int i = 0; i < kCircleQuadrature; ++i) {
      const double angle = 2.0 * kPi * (i + 0.5) / kCircleQuadrature;
      const Vec2 u(std::cos(angle), std::sin(angle));
      const double b = q.dot(u);
      const double disc = radius * radius - q.squaredNorm() + b * b;
      if (disc <= 0) continue;
      const double root = std::sqrt(disc);
      const double r2 = b + root;
      const double r1 = std::max(0.0, b - root);
      if (r2 <= 0) continue;
      sum += (r2 * r2 * r2 - r1 * r1 * r1) / 3.0;
    }
    return sum * 2.0 * kPi / kCircleQuadrature;
  }
  const auto v = vertices();
  double moment = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    moment += triangleAreaMomentAboutOrigin(v[i] - p, v[(i + 1) % v.size()] - p);
  }
  return moment;
}

double Shape::boundaryMomentAbout(const Vec2& p) const {
  if (const auto* circle = asCircle()) {
    const double radius = circle->radius();
    if (p.norm() == 0.0) return 2.0 * kPi * radius * radius;
    double sum = 0.0;
    for (int i = 0; i < kCircleQuadrature; ++i) {
      const double angle = 2.0 * kPi * i / kCircleQuadrature;
      sum += (radius * Vec2(std::cos(angle), std::sin(angle)) - p).norm();
    }
    return sum * radius * 2.0 * kPi / kCircleQuadrature;
  }
  const auto v = vertices();
  double moment = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    moment += segmentBoundaryMomentAboutOrigin(v[i] - p, v[(i + 1) % v.size()] - p);
  }
  return moment;
}

bool Shape::contains(const Vec2& p, double tolerance) const {
  if (const auto* circle = asCircle()) return p.norm() <= circle->radius() + tolerance;
  const auto v = vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 edge = v[(i + 1) % v.size()] - v[i];
    if (cross(edge, p - v[i]) / edge.norm() < -tolerance) return false;
  }
  return true;
}

}  // namespace clutterplan
