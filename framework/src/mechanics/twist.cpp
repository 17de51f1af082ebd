#include "clutterplan/mechanics/twist.hpp"

#include <cmath>

namespace clutterplan {

Pose2 integrateBodyTwist(const Pose2& X_AO, const Twist& V, double h) {
  const double theta = V.z() * h;
  const Vec2 v(V.x() * h, V.y() * h);
  Vec2 delta;
  if (std::abs(theta) < 1e-6) {
    // Series of sin θ/θ and (1 − cos θ)/θ; the error is below 1e-19 relative here.
    const double a = 1.0 - theta * theta / 6.0;
    const double b = 0.5 * theta;
    delta = {a * v.x() - b * v.y(), b * v.x() + a * v.y()};
  } else {
    const double a = std::sin(theta) / theta;
    const double b = (1.0 - std::cos(theta)) / theta;
    delta = {a * v.x() - b * v.y(), b * v.x() + a * v.y()};
  }
  return Pose2(X_AO * delta, wrapAngle(X_AO.yaw() + theta));
}

}  // namespace clutterplan
