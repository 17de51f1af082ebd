#pragma once
// The ellipsoidal limit surface of an object sliding on its support (Howe & Cutkosky 1996), reduced
// to the one number that matters quasi-statically: c = m_max / f_max, the mean distance of the
// support pressure from the COM. The support friction μ_s and the weight cancel out.
#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/shape.hpp"
#include "clutterplan/mechanics/twist.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// For PressureDistribution::kCenter: the pressure is spread uniformly over a disc centred on the
/// COM whose radius is this fraction of the COM's distance to the footprint boundary (the inradius
/// about the COM). A uniform disc of radius ρ has c = 2ρ/3, so c = 0.1 · inradius.
inline constexpr double kCenterDiscFraction = 0.15;
/// If the COM lies on or outside the footprint boundary the inradius is floored at this fraction
/// of the footprint's equivalent radius sqrt(area/π), so c never reaches zero.
inline constexpr double kCenterInradiusFloor = 0.05;

/// c = m_max / f_max about the footprint frame's origin (the COM) [m]:
///  - kUniform:   ∫|x| dA / A  (pressure uniform over the footprint);
///  - kPeriphery: ∫|x| ds / L  (pressure uniform along the footprint boundary);
///  - kCenter:    pressure uniform over a small disc about the COM, see kCenterDiscFraction.
/// Always positive and finite for a valid shape.
CLUTTERPLAN_API double limitSurfaceRadius(const Shape& footprint, PressureDistribution pressure);

/// Distance from the footprint frame's origin to the nearest boundary point; ≤ 0 if the origin is
/// not strictly inside.
CLUTTERPLAN_API double inradiusAboutOrigin(const Shape& footprint);

/// The ellipsoid (fx² + fy²)/f_max² + m²/m_max² = 1 with f_max = 1 and m_max = c.
class CLUTTERPLAN_API LimitSurface {
 public:
  /// Throws InvalidArgument unless c is finite and ≥ 0. c = 0 is the mass-at-centre limit.
  explicit LimitSurface(double c);
  /// The surface of `footprint` under `pressure`, with c from limitSurfaceRadius().
  static LimitSurface of(const Shape& footprint, PressureDistribution pressure) {
    return LimitSurface(limitSurfaceRadius(footprint, pressure));
  }

  /// The radius c = m_max / f_max [m].
  double c() const { return c_; }

  /// The twist the surface's normal gives for wrench W, scaled so its translational part equals
  /// the force: V = (fx, fy, m/c²). Throws InvalidArgument if c = 0 and m ≠ 0 (infinite rotation).
  Twist twistFromWrench(const Wrench& W) const;

  /// The wrench on the surface whose normal is V: with s = sqrt(|v|² + c²ω²), f = v/s,
  /// m = c²ω/s. The zero twist maps to the zero wrench (any wrench inside the surface holds).
  Wrench wrenchFromTwist(const Twist& V) const;

 private:
  double c_;
};

}  // namespace clutterplan
