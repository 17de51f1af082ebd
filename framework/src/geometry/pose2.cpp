#include "clutterplan/geometry/pose2.hpp"

namespace clutterplan {

double wrapAngle(double angle) {
  if (angle > -kPi && angle <= kPi) return angle;
  // One turn off (most angles wrapped are sums or differences of two wrapped ones): std::remainder
  // takes one 2π here, since |angle| / 2π lies in (1/2, 3/2), and the difference is exact
  // (Sterbenz: angle is within a factor of two of 2π), so this is its answer without the call.
  if (angle > kPi && angle <= 9.0) return angle - 2.0 * kPi;
  if (angle < -kPi && angle >= -9.0) return angle + 2.0 * kPi;
  double wrapped = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace clutterplan
