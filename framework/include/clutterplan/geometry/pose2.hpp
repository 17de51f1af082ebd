#pragma once
// SE(2) value types. Frames live in names: X_AB is the pose of frame B in frame A, p_AQ a point Q
// expressed in A. Angles are radians inside the library; YAML and printed output use degrees.
#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// A point or vector in the plane; its frame is in its name (p_AQ: point Q expressed in A).
using Vec2 = Eigen::Vector2d;

/// 2-D cross product a×b = a.x·b.y − a.y·b.x.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Rotates v by +90° (counter-clockwise).
inline Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }

/// π.
inline constexpr double kPi = std::numbers::pi;
/// Converts an angle from degrees [deg] to radians [rad].
inline double degToRad(double deg) { return deg * (kPi / 180.0); }
/// Converts an angle from radians [rad] to degrees [deg].
inline double radToDeg(double rad) { return rad * (180.0 / kPi); }

/// Wraps an angle to (−π, π].
CLUTTERPLAN_API double wrapAngle(double angle);

/// A rigid transform of the plane: rotation by yaw, then translation.
class CLUTTERPLAN_API Pose2 {
 public:
  Pose2() = default;
  /// Translation (x, y) [m], rotation `yaw` [rad] (kept as given, not wrapped).
  Pose2(double x, double y, double yaw) : p_(x, y), yaw_(yaw) { updateTrig(); }
  /// As above, with the translation as a vector [m].
  Pose2(const Vec2& translation, double yaw) : p_(translation), yaw_(yaw) { updateTrig(); }

  /// From a YAML-style [x, y, yaw_deg] triple.
  static Pose2 fromDegrees(double x, double y, double yaw_deg) {
    return Pose2(x, y, degToRad(yaw_deg));
  }

  /// x of this frame's origin in the parent frame [m].
  double x() const { return p_.x(); }
  /// y of this frame's origin in the parent frame [m].
  double y() const { return p_.y(); }
  /// Rotation relative to the parent frame [rad], as constructed (not wrapped).
  double yaw() const { return yaw_; }
  /// yaw() in degrees [deg].
  double yawDegrees() const { return radToDeg(yaw_); }
  /// This frame's origin in the parent frame [m].
  const Vec2& translation() const { return p_; }

  /// Unit vector of this frame's +x axis, expressed in the parent frame.
  Vec2 xAxis() const { return {cos_, sin_}; }
  /// Unit vector of this frame's +y axis, expressed in the parent frame.
  Vec2 yAxis() const { return {-sin_, cos_}; }

  /// Rotates a vector expressed in this frame into the parent frame.
  Vec2 rotate(const Vec2& v) const {
    return {cos_ * v.x() - sin_ * v.y(), sin_ * v.x() + cos_ * v.y()};
  }
  /// Rotates a vector expressed in the parent frame into this frame.
  Vec2 rotateInverse(const Vec2& v) const {
    return {cos_ * v.x() + sin_ * v.y(), -sin_ * v.x() + cos_ * v.y()};
  }
  /// Maps a point expressed in this frame into the parent frame (X_AB * p_BQ = p_AQ).
  Vec2 operator*(const Vec2& p) const { return rotate(p) + p_; }
  /// Composition: X_AB * X_BC = X_AC. The yaw of the result is wrapped to (−π, π].
  Pose2 operator*(const Pose2& other) const {
    return Pose2(*this * other.p_, wrapAngle(yaw_ + other.yaw_));
  }
  /// X_BA from X_AB. No trigonometry: cos(−yaw) and sin(−yaw) are the cosine and the negated
  /// sine already held (std::cos and std::sin are exactly even and odd).
  Pose2 inverse() const {
    Pose2 out;
    out.p_ = rotateInverse(-p_);
    out.yaw_ = -yaw_;
    out.cos_ = cos_;
    out.sin_ = -sin_;
    return out;
  }
  /// This pose moved by `offset` (in the parent frame), with the same rotation; the same numbers
  /// as Pose2(translation() + offset, yaw()) without recomputing its trigonometry.
  Pose2 translated(const Vec2& offset) const {
    Pose2 out = *this;
    out.p_ += offset;
    return out;
  }

  /// True if x, y and yaw are all finite (no NaN, no infinity).
  bool isFinite() const {
    return std::isfinite(p_.x()) && std::isfinite(p_.y()) && std::isfinite(yaw_);
  }

 private:
  void updateTrig() {
    cos_ = std::cos(yaw_);
    sin_ = std::sin(yaw_);
  }

  Vec2 p_{0.0, 0.0};
  double yaw_ = 0.0;
  double cos_ = 1.0;
  double sin_ = 0.0;
};

}  // namespace clutterplan
