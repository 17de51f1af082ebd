#include "pushdb/contact_region.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "clutterplan/core/error.hpp"

namespace clutterplan::pushdb_detail {
namespace {

constexpr std::size_t kMaxObjectVertices = 256;

struct Bounds {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double x) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
};

// A disc of radius r about v, cut by the line at height y.
inline void addDisc(const Vec2& v, double r, double y, Bounds& b) {
  const double dy = v.y() - y;
  if (std::abs(dy) > r) return;
  const double h = std::sqrt(std::max(0.0, r * r - dy * dy));
  b.add(v.x() - h);
  b.add(v.x() + h);
}

// The segment p→q, cut by the line at height y.
inline void addSegment(const Vec2& p, const Vec2& q, double y, Bounds& b) {
  const double dp = p.y() - y;
  const double dq = q.y() - y;
  if (dp * dq > 0.0) return;
  if (dp == dq) {  // both on the line
    b.add(p.x());
    b.add(q.x());
    return;
  }
  const double t = dp / (dp - dq);
  b.add(p.x() + t * (q.x() - p.x()));
}

}  // namespace

RoundedPolygon roundedPolygonOf(const Shape& shape, const Pose2& X_PS) {
  RoundedPolygon out;
  if (const Circle* circle = shape.asCircle()) {
    out.vertices = {X_PS.translation()};
    out.radius = circle->radius();
    return out;
  }
  for (const Vec2& v : shape.vertices()) out.vertices.push_back(X_PS * v);
  const std::size_t n = out.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = out.vertices[(i + 1) % n] - out.vertices[i];
    out.normals.push_back(Vec2(e.y(), -e.x()).normalized());
  }
  return out;
}

std::optional<XInterval> overlapInterval(const PolygonView& part, const PolygonView& minusObject,
                                         double y) {
  // The boundary of A ⊕ C ⊕ disc(r) lies in the union of: edges of A translated by vertices of C,
  // edges of C translated by vertices of A (each pushed out by r along its normal), and discs of
  // radius r about the sums of vertices. Every such piece lies inside the sum, so the extreme x of
  // all pieces on the line is the extreme x of the sum.
  const double r = part.radius + minusObject.radius;
  const Vec2* A = part.vertices;
  const Vec2* C = minusObject.vertices;
  const std::size_t na = part.vertexCount;
  const std::size_t nc = minusObject.vertexCount;
  Bounds b;
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nc; ++j) {
      const Vec2 v = A[i] + C[j];
      if (r > 0.0) {
        addDisc(v, r, y, b);
      } else if (v.y() == y) {
        b.add(v.x());
      }
    }
  }
  for (std::size_t i = 0; i < part.normalCount; ++i) {
    const Vec2 p = A[i] + r * part.normals[i];
    const Vec2 q = A[(i + 1) % na] + r * part.normals[i];
    for (std::size_t j = 0; j < nc; ++j) addSegment(p + C[j], q + C[j], y, b);
  }
  for (std::size_t j = 0; j < minusObject.normalCount; ++j) {
    const Vec2 p = C[j] + r * minusObject.normals[j];
    const Vec2 q = C[(j + 1) % nc] + r * minusObject.normals[j];
    for (std::size_t i = 0; i < na; ++i) addSegment(A[i] + p, A[i] + q, y, b);
  }
  if (!(b.lo <= b.hi)) return std::nullopt;
  return XInterval{b.lo, b.hi};
}

ContactRegion::ContactRegion(const std::vector<HandPart>& parts, const Shape& object)
    : object_(roundedPolygonOf(object, Pose2())) {
  CLUTTERPLAN_INVARIANT(!parts.empty(), "a hand has at least one part");
  if (object_.vertices.size() > kMaxObjectVertices) {
    throw InvalidArgument("pushdb: object polygons are limited to 256 vertices");
  }
  handMinY_ = std::numeric_limits<double>::infinity();
  handMaxY_ = -std::numeric_limits<double>::infinity();
  objectRadius_ = object.boundingRadius();
  for (const HandPart& part : parts) {
    parts_.push_back(roundedPolygonOf(part.placed.shape, part.placed.X_PS));
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    for (const Vec2& v : parts_.back().vertices) {
      lo = std::min(lo, v.y() - parts_.back().radius);
      hi = std::max(hi, v.y() + parts_.back().radius);
    }
    partY_.emplace_back(lo, hi);
    handMinY_ = std::min(handMinY_, lo);
    handMaxY_ = std::max(handMaxY_, hi);
  }
}

std::optional<XInterval> ContactRegion::at(double y, double yaw) const {
  // −R(yaw)·b for every object vertex and normal, on the stack.
  std::array<Vec2, kMaxObjectVertices> vertices;
  std::array<Vec2, kMaxObjectVertices> normals;
  const std::size_t n = object_.vertices.size();
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& v = object_.vertices[i];
    vertices[i] = Vec2(-(c * v.x() - s * v.y()), -(s * v.x() + c * v.y()));
  }
  for (std::size_t i = 0; i < object_.normals.size(); ++i) {
    const Vec2& m = object_.normals[i];
    normals[i] = Vec2(-(c * m.x() - s * m.y()), -(s * m.x() + c * m.y()));
  }
  const PolygonView minus{vertices.data(), normals.data(), n, object_.normals.size(),
                          object_.radius};
  std::optional<XInterval> out;
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    // A part entirely above or below the object's reach is skipped (a small margin keeps grazes).
    constexpr double kMargin = 1e-9;
    if (y - objectRadius_ > partY_[p].second + kMargin ||
        y + objectRadius_ < partY_[p].first - kMargin) {
      continue;
    }
    if (auto iv = overlapInterval(viewOf(parts_[p]), minus, y)) {
      if (!out) {
        out = iv;
        out->hiPart = static_cast<int>(p);
      } else {
        out->lo = std::min(out->lo, iv->lo);
        if (iv->hi > out->hi) {
          out->hi = iv->hi;
          out->hiPart = static_cast<int>(p);
        }
      }
    }
  }
  return out;
}

}  // namespace clutterplan::pushdb_detail
