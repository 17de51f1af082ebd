#include "clutterplan/mechanics/convex_outline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace clutterplan {

ConvexOutline::ConvexOutline(const Shape& shape, const Pose2& X_PS) {
  if (const auto* circle = shape.asCircle()) {
    radius_ = circle->radius();
  } else {
    localVertices_ = shape.vertices();
    const std::size_t n = localVertices_.size();
    localNormals_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 edge = localVertices_[(i + 1) % n] - localVertices_[i];
      localNormals_[i] = Vec2(edge.y(), -edge.x()).normalized();  // outward for CCW
    }
    vertices_ = localVertices_;
    normals_ = localNormals_;
  }
  place(X_PS);
}

void ConvexOutline::place(const Pose2& X_PS) {
  center_ = X_PS * localCenter_;
  for (std::size_t i = 0; i < localVertices_.size(); ++i) {
    vertices_[i] = X_PS * localVertices_[i];
    normals_[i] = X_PS.rotate(localNormals_[i]);
  }
}

namespace {

// Largest separation of polygon b from an edge line of polygon a: max over a's edges of the
// smallest signed distance of b's vertices beyond it.
double maxEdgeSeparation(const ConvexOutline& a, const ConvexOutline& b, int& edge) {
  const auto& va = a.vertices();
  const auto& na = a.normals();
  const auto& vb = b.vertices();
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < va.size(); ++i) {
    double smallest = std::numeric_limits<double>::infinity();
    for (const Vec2& v : vb) smallest = std::min(smallest, na[i].dot(v - va[i]));
    if (smallest > best) {
      best = smallest;
      edge = static_cast<int>(i);
    }
  }
  return best;
}

// Exact closest points of two polygons by vertex-to-edge distances both ways; used only when
// the face clipping finds nothing (corner against corner).
void closestVertexContact(const ConvexOutline& a, const ConvexOutline& b, double maxGap,
                          OutlineContacts& out) {
  double best = std::numeric_limits<double>::infinity();
  Vec2 onA = Vec2::Zero();
  Vec2 onB = Vec2::Zero();
  for (int pass = 0; pass < 2; ++pass) {
    const auto& points = pass == 0 ? b.vertices() : a.vertices();
    const auto& poly = pass == 0 ? a.vertices() : b.vertices();
    for (const Vec2& p : points) {
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2& s0 = poly[i];
        const Vec2 e = poly[(i + 1) % poly.size()] - s0;
        const double t = std::clamp((p - s0).dot(e) / e.squaredNorm(), 0.0, 1.0);
        const Vec2 q = s0 + t * e;
        const double d = (p - q).norm();
        if (d < best) {
          best = d;
          onA = pass == 0 ? q : p;
          onB = pass == 0 ? p : q;
        }
      }
    }
  }
  if (!(best > 0.0) || best > maxGap) return;  // touching corners give no usable normal
  out.points[0] = {onB, (onB - onA) / best, best};
  out.count = 1;
}

OutlineContacts collidePolygons(const ConvexOutline& a, const ConvexOutline& b, double maxGap) {
  OutlineContacts out;
  int edgeA = 0;
  const double separationA = maxEdgeSeparation(a, b, edgeA);
  out.separation = separationA;
  if (separationA > maxGap) return out;
  int edgeB = 0;
  const double separationB = maxEdgeSeparation(b, a, edgeB);
  out.separation = std::max(separationA, separationB);
  if (separationB > maxGap) return out;

  // Prefer a's face unless b's is clearly better, so results do not flicker between equals.
  const double preferTolerance = 1e-9 + 1e-6 * std::abs(separationA);
  const bool flip = separationB > separationA + preferTolerance;
  const ConvexOutline& ref = flip ? b : a;
  const ConvexOutline& inc = flip ? a : b;
  const int refEdge = flip ? edgeB : edgeA;
  const auto& rv = ref.vertices();
  const auto& iv = inc.vertices();
  const auto& in = inc.normals();
  const std::size_t nr = rv.size();
  const std::size_t ni = iv.size();
  const Vec2 normal = ref.normals()[static_cast<std::size_t>(refEdge)];
  const Vec2 v1 = rv[static_cast<std::size_t>(refEdge)];
  const Vec2 v2 = rv[(static_cast<std::size_t>(refEdge) + 1) % nr];

  // Incident edge: the one of the other polygon most anti-parallel to the reference normal.
  std::size_t incEdge = 0;
  double mostAnti = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ni; ++i) {
    const double d = in[i].dot(normal);
    if (d < mostAnti) {
      mostAnti = d;
      incEdge = i;
    }
  }
  Vec2 w1 = iv[incEdge];
  Vec2 w2 = iv[(incEdge + 1) % ni];

  // Clip the incident edge to the slab between the reference face's side planes.
  const Vec2 tangent = (v2 - v1).normalized();
  const double lo = tangent.dot(v1);
  const double hi = tangent.dot(v2);
  auto clip = [&](double bound, double sign) {
    const double d1 = sign * (tangent.dot(w1) - bound);
    const double d2 = sign * (tangent.dot(w2) - bound);
    if (d1 < 0 && d2 < 0) return false;
    if (d1 < 0) w1 = w1 + (d1 / (d1 - d2)) * (w2 - w1);
    if (d2 < 0) w2 = w2 + (d2 / (d2 - d1)) * (w1 - w2);
    return true;
  };
  if (!clip(lo, 1.0) || !clip(hi, -1.0)) {
    // The incident edge misses the reference face: corners approach each other off to the side.
    closestVertexContact(a, b, maxGap, out);
    return out;
  }

  const bool sameSpot = (w1 - w2).squaredNorm() < 1e-20;
  for (const Vec2& w : {w1, w2}) {
    if (sameSpot && out.count == 1) break;
    const double gap = normal.dot(w - v1);
    if (gap > maxGap) continue;
    OutlineContact& c = out.points[static_cast<std::size_t>(out.count++)];
    c.gap = gap;
    if (flip) {
      // Reference face on b: the point on b is the projection of a's vertex onto that face.
      c.normal = -normal;
      c.point = w - gap * normal;
    } else {
      c.normal = normal;
      c.point = w;
    }
  }
  return out;
}

// Polygon `poly` against disc (center, radius); the normal points from the polygon to the disc.
struct PolygonDisc {
  double gap;
  Vec2 normal;
  Vec2 polygonPoint;
};

PolygonDisc polygonAgainstDisc(const ConvexOutline& poly, const Vec2& center, double radius) {
  const auto& v = poly.vertices();
  const auto& n = poly.normals();
  const std::size_t count = v.size();
  std::size_t edge = 0;
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < count; ++i) {
    const double s = n[i].dot(center - v[i]);
    if (s > best) {
      best = s;
      edge = i;
    }
  }
  const Vec2 v1 = v[edge];
  const Vec2 v2 = v[(edge + 1) % count];
  if (best > 0.0) {
    // Outside: the closest feature is this edge or one of its end vertices.
    const Vec2 e = v2 - v1;
    const double along = e.dot(center - v1);
    const Vec2* vertex = along <= 0.0 ? &v1 : (along >= e.squaredNorm() ? &v2 : nullptr);
    if (vertex != nullptr) {
      const Vec2 d = center - *vertex;
      const double distance = d.norm();
      const Vec2 dir = distance > 0.0 ? Vec2(d / distance) : n[edge];
      return {distance - radius, dir, *vertex};
    }
  }
  return {best - radius, n[edge], center - best * n[edge]};
}

}  // namespace

OutlineContacts collideOutlines(const ConvexOutline& a, const ConvexOutline& b, double maxGap) {
  OutlineContacts out;
  if (a.isCircle() && b.isCircle()) {
    const Vec2 d = b.center() - a.center();
    const double distance = d.norm();
    const Vec2 normal = distance > 0.0 ? Vec2(d / distance) : Vec2(1.0, 0.0);
    out.separation = distance - a.radius() - b.radius();
    if (out.separation <= maxGap) {
      out.points[0] = {b.center() - b.radius() * normal, normal, out.separation};
      out.count = 1;
    }
    return out;
  }
  if (!a.isCircle() && !b.isCircle()) return collidePolygons(a, b, maxGap);
  if (b.isCircle()) {
    const PolygonDisc pd = polygonAgainstDisc(a, b.center(), b.radius());
    out.separation = pd.gap;
    if (pd.gap <= maxGap) {
      out.points[0] = {b.center() - b.radius() * pd.normal, pd.normal, pd.gap};
      out.count = 1;
    }
    return out;
  }
  // a is the disc, b the polygon: the normal from a into b is minus the polygon's outward one.
  const PolygonDisc pd = polygonAgainstDisc(b, a.center(), a.radius());
  out.separation = pd.gap;
  if (pd.gap <= maxGap) {
    out.points[0] = {pd.polygonPoint, -pd.normal, pd.gap};
    out.count = 1;
  }
  return out;
}

}  // namespace clutterplan
