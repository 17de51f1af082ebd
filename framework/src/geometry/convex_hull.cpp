#include "clutterplan/geometry/convex_hull.hpp"

#include <algorithm>

namespace clutterplan {

std::vector<Vec2> convexHull(std::vector<Vec2> points) {
  std::vector<Vec2> hull;
  convexHullInto(points, hull);
  return hull;
}

void convexHullInto(std::vector<Vec2>& points, std::vector<Vec2>& hull) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) {
    hull.assign(points.begin(), points.end());
    return;
  }
  double scale = 0.0;
  for (const auto& p : points) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double straight = kPolygonDegeneracy * scale * scale;  // a turn this small is none
  hull.resize(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {  // lower chain
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= straight) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    const Vec2& p = points[i];
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= straight) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  // The last vertex may coincide with the first within the tolerance (the chains meet there).
  while (hull.size() > 1 && (hull.back() - hull.front()).norm() <= kPolygonDegeneracy * scale) {
    hull.pop_back();
  }
}

}  // namespace clutterplan
