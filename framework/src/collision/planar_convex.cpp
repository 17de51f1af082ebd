#include "clutterplan/collision/planar_convex.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "clutterplan/core/error.hpp"
#include "clutterplan/geometry/convex_hull.hpp"

namespace clutterplan {
namespace {

double pointSegmentDistanceSquared(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  double t = length2 > 0 ? (p - a).dot(ab) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).squaredNorm();
}

bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a);
  const double d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c);
  const double d4 = cross(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

constexpr double kNoStop = std::numeric_limits<double>::infinity();

// The largest gap of q's vertices beyond an edge line of polygon p (over p's outward edge
// normals). Where positive, q's core lies at least that far from p's: a lower bound on their
// distance. `from` is a gap already known (the largest is at least it), and once the largest
// reaches `stop` it is returned as soon as found: a caller asking whether it reaches `stop`
// needs no more. With kNormal, `*normal` receives the edge normal of each larger gap found
// (untouched if none exceeds `from`).
template <bool kNormal>
double edgeNormalGapOf(const RoundedConvex& p, const RoundedConvex& q, double from, double stop,
                       Vec2* normalOut) {
  double best = from;
  for (int i = 0; i < p.size() && best < stop; ++i) {
    const Vec2& v0 = p.vertex(i);
    const Vec2& v1 = p.vertex((i + 1) % p.size());
    const Vec2 edge = v1 - v0;
    const double length = edge.norm();
    if (length == 0) continue;
    const Vec2 normal(edge.y() / length, -edge.x() / length);  // outward for CCW
    double minProjection = std::numeric_limits<double>::infinity();
    for (int j = 0; j < q.size(); ++j) {
      minProjection = std::min(minProjection, normal.dot(q.vertex(j) - v0));
    }
    if constexpr (kNormal) {
      if (minProjection > best) *normalOut = normal;
    }
    best = std::max(best, minProjection);
  }
  return best;
}
double edgeNormalGap(const RoundedConvex& p, const RoundedConvex& q,
                     double from = -std::numeric_limits<double>::infinity(),
                     double stop = kNoStop) {
  return edgeNormalGapOf<false>(p, q, from, stop, nullptr);
}

// The largest edge-normal gap between the cores, over a's normals (if a is a polygon) and then
// b's, stopping at `stop` as edgeNormalGap does: for two polygons, satDepth(a, b, stop). With
// kNormal, `*normal` receives the normal that gives it, turned to point from a to b (untouched
// where neither core is a polygon).
template <bool kNormal>
double edgeNormalGaps(const RoundedConvex& a, const RoundedConvex& b, double stop, Vec2* normal) {
  double gap = -std::numeric_limits<double>::infinity();
  if (a.size() >= 3) gap = edgeNormalGapOf<kNormal>(a, b, gap, stop, normal);
  if (b.size() >= 3) {
    Vec2 fromB = Vec2::Zero();
    const double gapB = edgeNormalGapOf<kNormal>(b, a, gap, stop, &fromB);
    if constexpr (kNormal) {
      if (gapB > gap) *normal = -fromB;
    }
    gap = gapB;
  }
  return gap;
}

// Separating-axis depth of polygon cores: the largest gap over both polygons' edge normals;
// negative means the cores overlap by at least −depth along every edge axis (the penetration).
// Cores with fewer than 3 vertices have no area and use edge-based distance instead. With
// `stop`, a depth of at least `stop` may be returned as soon as one is found (edgeNormalGap).
double satDepth(const RoundedConvex& a, const RoundedConvex& b, double stop = kNoStop) {
  return edgeNormalGap(b, a, edgeNormalGap(a, b, -std::numeric_limits<double>::infinity(), stop),
                       stop);
}

// The distance between two cores past the separating-axis test: 0 if one holds a vertex of the
// other or their edges cross, else the closest vertex–edge distance.
double featureDistance(const RoundedConvex& a, const RoundedConvex& b) {
  double best = std::numeric_limits<double>::infinity();
  const int na = a.size();
  const int nb = b.size();
  // With one core a polygon, a point of the other inside it means intersection.
  auto inside = [](const RoundedConvex& poly, const Vec2& p) {
    if (poly.size() < 3) return false;
    for (int i = 0; i < poly.size(); ++i) {
      if (cross(poly.vertex((i + 1) % poly.size()) - poly.vertex(i), p - poly.vertex(i)) < 0)
        return false;
    }
    return true;
  };
  if (inside(a, b.vertex(0)) || inside(b, a.vertex(0))) return 0.0;
  for (int i = 0; i < na; ++i) {
    const Vec2& a0 = a.vertex(i);
    const Vec2& a1 = a.vertex(na > 1 ? (i + 1) % na : i);
    for (int j = 0; j < nb; ++j) {
      const Vec2& b0 = b.vertex(j);
      const Vec2& b1 = b.vertex(nb > 1 ? (j + 1) % nb : j);
      if (segmentsCross(a0, a1, b0, b1)) return 0.0;
      best = std::min(
          {best, pointSegmentDistanceSquared(a0, b0, b1), pointSegmentDistanceSquared(b0, a0, a1)});
    }
  }
  return std::sqrt(best);
}

// Distance between the cores as point sets (0 if they intersect).
double coreDistance(const RoundedConvex& a, const RoundedConvex& b) {
  if (a.size() >= 3 && b.size() >= 3 && satDepth(a, b) <= 0) return 0.0;
  return featureDistance(a, b);
}

// The planner's kernel holds outlines of up to kMaxOutlineVertices; scenes simplify larger ones.
void checkOutlineSize(std::size_t vertices) {
  if (vertices > static_cast<std::size_t>(RoundedConvex::kMaxOutlineVertices)) {
    throw InvalidArgument(fmt::format(
        "the planner takes polygons of at most {} vertices, got {}: plan the scene through "
        "simplifyFootprints() (scene/scene.hpp), as the scene loader does",
        RoundedConvex::kMaxOutlineVertices, vertices));
  }
}

}  // namespace

void RoundedConvex::finish() {
  bounds_ = Aabb{};
  for (int i = 0; i < count_; ++i) {
    bounds_.min = bounds_.min.cwiseMin(core_[static_cast<std::size_t>(i)]);
    bounds_.max = bounds_.max.cwiseMax(core_[static_cast<std::size_t>(i)]);
  }
  bounds_.min -= Vec2::Constant(radius_);
  bounds_.max += Vec2::Constant(radius_);
}

RoundedConvex RoundedConvex::fromShape(const Shape& shape, const Pose2& X_WS) {
  RoundedConvex out;
  if (const auto* circle = shape.asCircle()) {
    out.core_[0] = X_WS.translation();
    out.count_ = 1;
    out.radius_ = circle->radius();
  } else {
    const auto vertices = shape.vertices();
    checkOutlineSize(vertices.size());
    for (const auto& v : vertices) out.core_[static_cast<std::size_t>(out.count_++)] = X_WS * v;
  }
  out.finish();
  return out;
}

ShapeOutline::ShapeOutline(const Shape& shape) {
  if (const auto* circle = shape.asCircle()) {
    radius_ = circle->radius();
    return;
  }
  const auto vertices = shape.vertices();
  checkOutlineSize(vertices.size());
  for (const auto& v : vertices) vertices_[static_cast<std::size_t>(count_++)] = v;
}

void ShapeOutline::placeInto(const Pose2& rotation, const Vec2& p_WS, RoundedConvex& out) const {
  if (count_ == 0) {
    out.core_[0] = p_WS;
    out.count_ = 1;
    out.radius_ = radius_;
  } else {
    for (int i = 0; i < count_; ++i) {  // as Pose2::operator*(Vec2): rotate, then translate
      out.core_[static_cast<std::size_t>(i)] =
          rotation.rotate(vertices_[static_cast<std::size_t>(i)]) + p_WS;
    }
    out.count_ = count_;
    out.radius_ = 0.0;
  }
  out.finish();
}

double ShapeOutline::coreRadius() const {
  double r = 0.0;
  for (int i = 0; i < count_; ++i) r = std::max(r, vertices_[static_cast<std::size_t>(i)].norm());
  return r;
}

double ShapeOutline::widthAlongYOverTurn(double yawFrom, double yawTo) const {
  if (!(yawTo >= yawFrom)) {
    throw InvalidArgument(fmt::format("a turn from {} to {} rad runs backwards", yawFrom, yawTo));
  }
  if (count_ == 0) return 2.0 * radius_;
  // A vertex at angle φ and distance r from the origin, turned by θ, is at y = r·sin(θ + φ): over
  // the turn it reaches r where θ + φ = π/2 lies in it (−r where −π/2 does), else an end.
  const double turn = yawTo - yawFrom;
  auto reaches = [&](double phase) {  // is θ + φ = phase (mod 2π) for some θ in the turn?
    const double since = std::fmod(std::fmod(phase - yawFrom, 2.0 * kPi) + 2.0 * kPi, 2.0 * kPi);
    return turn >= 2.0 * kPi || since <= turn;
  };
  double high = -std::numeric_limits<double>::infinity();
  double low = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count_; ++i) {
    const Vec2& v = vertices_[static_cast<std::size_t>(i)];
    const double r = v.norm();
    const double phi = std::atan2(v.y(), v.x());
    const double atFrom = r * std::sin(yawFrom + phi);
    const double atTo = r * std::sin(yawTo + phi);
    high = std::max(high, reaches(0.5 * kPi - phi) ? r : std::max(atFrom, atTo));
    low = std::min(low, reaches(-0.5 * kPi - phi) ? -r : std::min(atFrom, atTo));
  }
  return high - low;
}

RoundedConvex RoundedConvex::hullOf(const RoundedConvex* regions, int count, double margin) {
  if (count < 1) throw InvalidArgument("a hull of regions needs at least one region");
  std::vector<Vec2> points;
  double radius = 0.0;
  for (int r = 0; r < count; ++r) {
    const RoundedConvex& region = regions[r];
    for (int i = 0; i < region.count_; ++i)
      points.push_back(region.core_[static_cast<std::size_t>(i)]);
    radius = std::max(radius, region.radius_);
  }
  return hullOfPoints(std::move(points), radius + margin);
}

RoundedConvex RoundedConvex::hullOfPoints(std::vector<Vec2> points, double radius) {
  return hullOfPoints(std::span<const Vec2>(points), radius);
}

RoundedConvex RoundedConvex::hullOfPoints(std::span<const Vec2> points, double radius) {
  if (points.empty()) throw InvalidArgument("a hull of points needs at least one point");
  thread_local std::vector<Vec2> copied;
  thread_local std::vector<Vec2> hull;
  copied.assign(points.begin(), points.end());
  convexHullInto(copied, hull);
  if (static_cast<int>(hull.size()) > kMaxVertices) {
    Aabb box;
    for (const Vec2& v : hull) box.extend(Aabb{v, v});
    hull = {box.min, Vec2(box.max.x(), box.min.y()), box.max, Vec2(box.min.x(), box.max.y())};
  }
  RoundedConvex out;
  out.radius_ = radius;
  for (const Vec2& v : hull) out.core_[static_cast<std::size_t>(out.count_++)] = v;
  out.finish();
  return out;
}

RoundedConvex RoundedConvex::swept(const RoundedConvex& a, const Vec2& d) {
  RoundedConvex out;
  out.radius_ = a.radius_;
  if (a.count_ == 1) {
    out.core_[0] = a.core_[0];
    out.core_[1] = a.core_[0] + d;
    out.count_ = d.squaredNorm() > 0 ? 2 : 1;
    out.finish();
    return out;
  }
  // For a convex polygon translated by d, the hull keeps the vertices whose outgoing or
  // incoming edge faces away from d (at the start) and those facing along d (at the end): walk
  // the boundary once and insert the two bridge edges where the edges turn from facing against
  // d to facing along it.
  const int n = a.count_;
  auto facesAlong = [&](int i) {  // edge i → i+1 has outward normal with positive d component
    const Vec2 edge =
        a.core_[static_cast<std::size_t>((i + 1) % n)] - a.core_[static_cast<std::size_t>(i)];
    return cross(edge, d) < 0;  // outward normal (edge.y, −edge.x) · d > 0
  };
  if (d.squaredNorm() == 0) return a;
  for (int i = 0; i < n; ++i) {
    const bool before = facesAlong((i + n - 1) % n);
    const bool after = facesAlong(i);
    const Vec2& v = a.core_[static_cast<std::size_t>(i)];
    if (!before && !after) {
      out.core_[static_cast<std::size_t>(out.count_++)] = v;
    } else if (before && after) {
      out.core_[static_cast<std::size_t>(out.count_++)] = v + d;
    } else if (!before && after) {  // leaving the back side: the vertex, then its copy
      out.core_[static_cast<std::size_t>(out.count_++)] = v;
      out.core_[static_cast<std::size_t>(out.count_++)] = v + d;
    } else {  // entering the back side: the copy, then the vertex
      out.core_[static_cast<std::size_t>(out.count_++)] = v + d;
      out.core_[static_cast<std::size_t>(out.count_++)] = v;
    }
  }
  out.finish();
  return out;
}

double separation(const RoundedConvex& a, const RoundedConvex& b) {
  return std::max(0.0, coreDistance(a, b) - a.radius() - b.radius());
}

double overlapDepth(const RoundedConvex& a, const RoundedConvex& b) {
  const double rounding = a.radius() + b.radius();
  // Polygon cores that cross overlap by their separating-axis depth, the least over the edge
  // normals (for convex polygons, their penetration depth); the rounding adds to every axis.
  if (a.size() >= 3 && b.size() >= 3) {
    const double sat = satDepth(a, b);
    if (sat <= 0.0) return rounding - sat;
  }
  // Cores apart overlap by the rounding less their distance; a point or segment core inside the
  // other by at least the rounding (coreDistance is 0 there).
  return rounding - coreDistance(a, b);
}

namespace {

// overlapsDeeperThan; with kNormal, where the answer is false because an edge normal shows the
// cores apart by a positive gap of at least what settles it, that normal goes to `*apartAlong`.
template <bool kNormal>
bool overlapsDeeperThanOf(const RoundedConvex& a, const RoundedConvex& b, double tolerance,
                          Vec2* apartAlong) {
  if (!a.bounds().overlaps(b.bounds(), -tolerance)) return false;
  const double rounding = a.radius() + b.radius();
  const bool polygons = a.size() >= 3 && b.size() >= 3;
  Vec2 normal = Vec2::Zero();
  // False, settled by `gap` along `normal`: reported where the gap is positive.
  auto apart = [&](double gap) {
    if constexpr (kNormal) {
      if (gap > 0.0) *apartAlong = normal;
    }
    return false;
  };
  if (polygons) {
    // Both tests below answer false for a depth of at least this, however much larger.
    const bool unrounded = rounding == 0.0 && tolerance >= 0.0;
    const double sat =
        edgeNormalGaps<kNormal>(a, b, unrounded ? -tolerance : rounding - tolerance, &normal);
    // Without rounding, a positive gap is the distance's lower bound only: a negative tolerance
    // (closer than −tolerance) needs the closest features below.
    if (unrounded) return sat < -tolerance || apart(sat);
    // The cores' gap along an edge normal is a lower bound on their distance, so a gap of at
    // least the rounding less the tolerance settles it without the closest features.
    if (sat >= rounding - tolerance) return apart(sat);
    if (sat <= 0.0) return rounding > tolerance || rounding - sat > tolerance;
    return featureDistance(a, b) < rounding - tolerance;
  }
  // Polygons whose cores touch or cross, with the rounding alone within the tolerance (a hull
  // grown by a hair), were answered above by the cores' own penetration plus the rounding.
  // A point or segment core against a polygon: the polygon's edge normals may already show the
  // cores apart by the rounding less the tolerance.
  const double settles = std::max(rounding - tolerance, std::numeric_limits<double>::denorm_min());
  const double gap = edgeNormalGaps<kNormal>(a, b, settles, &normal);
  if (gap >= settles) return apart(gap);
  const double distance = coreDistance(a, b);
  if (distance > 0.0 || rounding > tolerance) return distance < rounding - tolerance;
  return true;  // a point or segment core across another core, with a negligible rounding
}

}  // namespace

bool overlapsDeeperThan(const RoundedConvex& a, const RoundedConvex& b, double tolerance) {
  return overlapsDeeperThanOf<false>(a, b, tolerance, nullptr);
}

bool overlapsDeeperThan(const RoundedConvex& a, const RoundedConvex& b, double tolerance,
                        Vec2& apartAlong) {
  return overlapsDeeperThanOf<true>(a, b, tolerance, &apartAlong);
}

}  // namespace clutterplan
