#pragma once
// Planar twists and wrenches of a rigid object, expressed in the object frame (origin at the COM).
//   Twist  V = (vx, vy, ω): COM velocity and rate of turn.
//   Wrench W = (fx, fy, m): force and moment about the COM, m = r×f.
// In the push simulator "velocity" means per unit of hand travel, so lengths cancel and ω is in
// rad/m.
#include <Eigen/Core>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"

namespace clutterplan {

/// Planar twist (vx, vy, ω) in the object frame: COM velocity and rate of turn.
using Twist = Eigen::Vector3d;
/// Planar wrench (fx, fy, m) in the object frame: force and moment about the COM.
using Wrench = Eigen::Vector3d;

/// Velocity of the body point r (object frame) under twist V: v + ω × r.
inline Vec2 pointVelocity(const Twist& V, const Vec2& r) {
  return {V.x() - V.z() * r.y(), V.y() + V.z() * r.x()};
}

/// The wrench of a force f applied at r: (f, r×f).
inline Wrench wrenchOf(const Vec2& r, const Vec2& f) { return {f.x(), f.y(), cross(r, f)}; }

/// X_AO after the object moves with the constant body twist V (object frame) for a time h: the
/// exact SE(2) exponential, X_AO · exp(h·V).
CLUTTERPLAN_API Pose2 integrateBodyTwist(const Pose2& X_AO, const Twist& V, double h);

}  // namespace clutterplan
