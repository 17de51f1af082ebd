#include "clutterplan/geometry/enclosing_polygon.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

// Distance from p to the segment a→b.
double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (a + t * e - p).norm();
}

// Distance from p to the convex polygon `poly` (counter-clockwise); 0 inside or on it.
double distanceToConvex(const Vec2& p, const std::vector<Vec2>& poly) {
  const std::size_t n = poly.size();
  bool inside = true;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    if (cross(b - a, p - a) < 0.0) inside = false;
    best = std::min(best, segmentDistance(p, a, b));
  }
  return inside ? 0.0 : best;
}

// The given polygon's edges as candidate sides: a side on the line of edge i (v_i → v_i+1)
// touches the polygon, so the polygon whose sides are some of these lines contains it, and
// reaches out only at its corners. Indices run past n to walk around once.
class SupportLines {
 public:
  explicit SupportLines(const std::vector<Vec2>& v) : v_(v), n_(v.size()) {}
  std::size_t size() const { return n_; }
  const Vec2& at(std::size_t i) const {  // i < 3n: no division in the inner loops
    if (i >= n_) i -= n_;
    if (i >= n_) i -= n_;
    return v_[i];
  }

  // Where the lines of edges i and j (i < j < i + n) meet ahead of edge i, if they do (the
  // edges from i to j turn by less than a half turn).
  std::optional<Vec2> corner(std::size_t i, std::size_t j) const {
    if (j == i + 1) return at(j);
    const Vec2 d1 = at(i + 1) - at(i);
    const Vec2 d2 = at(j + 1) - at(j);
    const double denominator = cross(d1, d2);
    if (!(denominator > 0.0)) return std::nullopt;
    const double t = cross(at(j) - at(i), d2) / denominator;
    if (!std::isfinite(t)) return std::nullopt;
    return at(i) + t * d1;
  }
  // True if that corner lies within eps of the polygon: of the chain v_i+1 … v_j it cuts off,
  // where the nearest point is. The chain is convex and seen whole from the corner, so the
  // distance to its edges falls and then rises: a ternary search finds the nearest edge.
  bool within(std::size_t i, std::size_t j, double eps) const {
    if (j == i + 1) return true;
    const auto c = corner(i, j);
    if (!c) return false;
    auto distance = [&](std::size_t k) { return segmentDistance(*c, at(k), at(k + 1)); };
    std::size_t lo = i + 1;
    std::size_t hi = j - 1;
    while (hi - lo > 2) {
      const std::size_t m1 = lo + (hi - lo) / 3;
      const std::size_t m2 = hi - (hi - lo) / 3;
      if (distance(m1) < distance(m2)) {
        hi = m2;
      } else {
        lo = m1;
      }
    }
    for (std::size_t k = lo; k <= hi; ++k) {
      if (distance(k) <= eps) return true;
    }
    return false;
  }
  // The sides, starting with edge `start`, that a walk takes when each next side is the
  // farthest one whose corner stays within eps: their count, and the sides if asked.
  std::size_t walk(std::size_t start, double eps, std::vector<std::size_t>* sides) const {
    std::size_t count = 0;
    std::size_t current = start;
    const std::size_t end = start + n_;
    while (true) {
      ++count;
      if (sides) sides->push_back(current);
      if (within(current, end, eps) || count > n_) return count;
      // The farthest next side within eps: the corner moves out as the side does, so the
      // test is monotone; found by doubling, then bisection.
      std::size_t good = current + 1;
      std::size_t step = 1;
      std::size_t bad = end;
      while (good + step < end) {
        if (!within(current, good + step, eps)) {
          bad = good + step;
          break;
        }
        good += step;
        step *= 2;
      }
      while (bad - good > 1) {
        const std::size_t mid = good + (bad - good) / 2;
        if (within(current, mid, eps)) {
          good = mid;
        } else {
          bad = mid;
        }
      }
      current = good;
    }
  }
  // The fewest sides any start needs at eps, and a start that needs them. An optimal set of
  // sides has one among the first walk's first stretch, so those starts are enough.
  std::pair<std::size_t, std::size_t> fewest(double eps) const {
    std::vector<std::size_t> first;
    std::size_t best = walk(0, eps, &first);
    std::size_t bestStart = 0;
    const std::size_t stretch = first.size() > 1 ? first[1] : n_;
    for (std::size_t start = 1; start < stretch; ++start) {
      const std::size_t count = walk(start, eps, nullptr);
      if (count < best) {
        best = count;
        bestStart = start;
      }
    }
    return {best, bestStart};
  }

 private:
  const std::vector<Vec2>& v_;
  std::size_t n_;
};

}  // namespace

EnclosingPolygon enclosingPolygon(const std::vector<Vec2>& vertices, int maxVertices) {
  if (vertices.size() < 3 || maxVertices < 3) {
    throw InvalidArgument(fmt::format(
        "an enclosing polygon needs at least 3 vertices and a budget of at least 3, got {} and {}",
        vertices.size(), maxVertices));
  }
  EnclosingPolygon out{vertices, 0.0};
  const auto budget = static_cast<std::size_t>(maxVertices);
  if (vertices.size() <= budget) return out;
  // The smallest corner distance eps at which `budget` sides suffice, by bisection.
  const SupportLines lines(vertices);
  double scale = 0.0;
  for (const Vec2& v : vertices) scale = std::max(scale, v.norm());
  double lo = 0.0;
  double hi = 1e-7 * scale;
  int doublings = 0;
  while (lines.fewest(hi).first > budget) {
    lo = hi;
    hi *= 2.0;
    if (++doublings > 80) {
      throw InvalidArgument(fmt::format("no enclosing polygon of {} vertices found for {}",
                                        maxVertices, vertices.size()));
    }
  }
  for (int i = 0; i < 20; ++i) {  // to 2⁻²⁰ of the bracket (the error is measured after)
    const double mid = 0.5 * (lo + hi);
    if (lines.fewest(mid).first <= budget) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  std::vector<std::size_t> sides;
  lines.walk(lines.fewest(hi).second, hi, &sides);
  sides.push_back(sides.front() + vertices.size());
  out.vertices.clear();
  for (std::size_t t = 0; t + 1 < sides.size(); ++t) {
    const Vec2 c = *lines.corner(sides[t], sides[t + 1]);
    // Two sides meeting where a third did (a tiny given edge) would repeat a vertex.
    if (out.vertices.empty() || (c - out.vertices.back()).norm() > 1e-12 * scale) {
      out.vertices.push_back(c);
    }
  }
  if (out.vertices.size() > 1 &&
      (out.vertices.front() - out.vertices.back()).norm() <= 1e-12 * scale) {
    out.vertices.pop_back();
  }
  // The farthest point of a convex polygon from a convex set is one of its vertices.
  for (const Vec2& x : out.vertices) out.error = std::max(out.error, distanceToConvex(x, vertices));
  return out;
}

}  // namespace clutterplan
