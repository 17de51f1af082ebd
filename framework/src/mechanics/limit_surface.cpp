#include "clutterplan/mechanics/limit_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "clutterplan/core/error.hpp"

namespace clutterplan {

double inradiusAboutOrigin(const Shape& footprint) {
  if (const auto* circle = footprint.asCircle()) return circle->radius();
  // A convex polygon: the nearest boundary point lies on the nearest edge line.
  const std::vector<Vec2> v = footprint.vertices();
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 edge = v[(i + 1) % v.size()] - v[i];
    // Counter-clockwise vertices: the interior is on the left, so cross(edge, −v_i) > 0 inside.
    nearest = std::min(nearest, cross(edge, -v[i]) / edge.norm());
  }
  return nearest;
}

double limitSurfaceRadius(const Shape& footprint, PressureDistribution pressure) {
  const Vec2 origin = Vec2::Zero();
  switch (pressure) {
    case PressureDistribution::kUniform:
      return footprint.areaMomentAbout(origin) / footprint.area();
    case PressureDistribution::kPeriphery:
      return footprint.boundaryMomentAbout(origin) / footprint.perimeter();
    case PressureDistribution::kCenter: {
      const double equivalentRadius = std::sqrt(footprint.area() / kPi);
      const double inradius =
          std::max(inradiusAboutOrigin(footprint), kCenterInradiusFloor * equivalentRadius);
      return (2.0 / 3.0) * kCenterDiscFraction * inradius;
    }
  }
  throw InvalidArgument(
      fmt::format("unknown pressure distribution {}", static_cast<int>(pressure)));
}

LimitSurface::LimitSurface(double c) : c_(c) {
  if (!(std::isfinite(c) && c >= 0.0)) {
    throw InvalidArgument(fmt::format("limit-surface radius c must be finite and >= 0, got {}", c));
  }
}

Twist LimitSurface::twistFromWrench(const Wrench& W) const {
  if (c_ == 0.0) {
    if (W.z() != 0.0) {
      throw InvalidArgument(fmt::format(
          "with c = 0 a non-zero moment ({}) would turn the object infinitely fast", W.z()));
    }
    return {W.x(), W.y(), 0.0};
  }
  return {W.x(), W.y(), W.z() / (c_ * c_)};
}

Wrench LimitSurface::wrenchFromTwist(const Twist& V) const {
  const double s = std::sqrt(V.x() * V.x() + V.y() * V.y() + c_ * c_ * V.z() * V.z());
  if (s == 0.0) return Wrench::Zero();
  return {V.x() / s, V.y() / s, c_ * c_ * V.z() / s};
}

}  // namespace clutterplan
