#include "clutterplan/mechanics/single_contact.hpp"

#include <fmt/format.h>

#include <cmath>

#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

void requirePositiveC(double c, const char* what) {
  if (!(std::isfinite(c) && c > 0.0)) {
    throw InvalidArgument(fmt::format("{} needs c > 0 (the cone divides by c²), got {}", what, c));
  }
}

}  // namespace

Twist stickingTwist(double c, const Vec2& r, const Vec2& vp) {
  const double x = r.x();
  const double y = r.y();
  const double c2 = c * c;
  const double d = c2 + x * x + y * y;
  if (!(d > 0.0)) throw InvalidArgument("sticking twist undefined with c = 0 and r = 0");
  return {((c2 + x * x) * vp.x() + x * y * vp.y()) / d,
          (x * y * vp.x() + (c2 + y * y) * vp.y()) / d, (x * vp.y() - y * vp.x()) / d};
}

MotionCone motionCone(double c, const Vec2& r, const Vec2& n, double mu) {
  requirePositiveC(c, "motionCone");
  const Vec2 t = perp(n);
  const Vec2 fLeft = n + mu * t;
  const Vec2 fRight = n - mu * t;
  const double c2 = c * c;
  MotionCone cone;
  cone.twistLeft = {fLeft.x(), fLeft.y(), cross(r, fLeft) / c2};
  cone.twistRight = {fRight.x(), fRight.y(), cross(r, fRight) / c2};
  cone.velocityLeft = pointVelocity(cone.twistLeft, r);
  cone.velocityRight = pointVelocity(cone.twistRight, r);
  return cone;
}

std::pair<double, double> motionConeCoordinates(const MotionCone& cone, const Vec2& vp) {
  const Vec2& l = cone.velocityLeft;
  const Vec2& rr = cone.velocityRight;
  const double det = cross(l, rr);
  if (std::abs(det) <= 1e-15 * l.norm() * rr.norm()) {
    // A degenerate cone (μ = 0): one ray. Inside only along it.
    const double along = vp.dot(l) / l.squaredNorm();
    const bool onRay = std::abs(cross(l, vp)) <= 1e-12 * l.norm() * vp.norm();
    return onRay ? std::pair{0.5 * along, 0.5 * along} : std::pair{-1.0, -1.0};
  }
  return {cross(vp, rr) / det, cross(l, vp) / det};
}

Twist slidingTwist(double c, const Vec2& r, const Vec2& n, const Vec2& vp, const Vec2& edgeForce) {
  // κ·V_b multiplied through by c², so c = 0 is allowed.
  const double c2 = c * c;
  const double m = cross(r, edgeForce);
  const double denominator = c2 * edgeForce.dot(n) + m * cross(r, n);
  if (!(std::abs(denominator) > 0.0)) {
    throw InvalidArgument("sliding twist undefined: the edge force cannot push along n");
  }
  const double k = vp.dot(n) / denominator;
  return {k * c2 * edgeForce.x(), k * c2 * edgeForce.y(), k * m};
}

Twist frictionlessTwist(double c, const Vec2& r, const Vec2& n, const Vec2& vp) {
  return slidingTwist(c, r, n, vp, n);
}

std::pair<double, double> faceMotionConeSlopes(double c, double px, double py, double mu) {
  requirePositiveC(c, "faceMotionConeSlopes");
  const double c2 = c * c;
  return {(mu * c2 - px * py + mu * px * px) / (c2 + py * py - mu * px * py),
          (-mu * c2 - px * py - mu * px * px) / (c2 + py * py + mu * px * py)};
}

SingleContactMotion singleContactMotion(double c, const Vec2& r, const Vec2& n, const Vec2& vp,
                                        double mu) {
  SingleContactMotion out;
  if (vp.dot(n) <= 0.0) return out;
  const Vec2 t = perp(n);
  if (c > 0.0) {
    const MotionCone cone = motionCone(c, r, n, mu);
    const auto [alpha, beta] = motionConeCoordinates(cone, vp);
    if (alpha >= 0.0 && beta >= 0.0) {
      out.mode = ContactMode::kStick;
      out.twist = stickingTwist(c, r, vp);
      return out;
    }
    // Beyond the left edge (β < 0) or the right one (α < 0). When an edge force's moment is large
    // enough its contact point recedes (v_b·n < 0, both coordinates negative); that edge would need
    // a pulling force, so the other edge is the one that slides.
    bool left = beta < 0.0;
    if (alpha < 0.0 && beta < 0.0) left = cone.velocityLeft.dot(n) > 0.0;
    out.mode = left ? ContactMode::kSlidePositive : ContactMode::kSlideNegative;
    out.twist = slidingTwist(c, r, n, vp, left ? Vec2(n + mu * t) : Vec2(n - mu * t));
    return out;
  }
  // c = 0: the sticking force is the COM velocity (V = A·W); test it against the friction cone.
  const Twist stick = stickingTwist(0.0, r, vp);
  const Vec2 f(stick.x(), stick.y());
  const double fn = f.dot(n);
  const double ft = f.dot(t);
  if (fn >= 0.0 && std::abs(ft) <= mu * fn) {
    out.mode = ContactMode::kStick;
    out.twist = stick;
  } else if (ft > 0.0) {
    out.mode = ContactMode::kSlidePositive;
    out.twist = slidingTwist(0.0, r, n, vp, n + mu * t);
  } else {
    out.mode = ContactMode::kSlideNegative;
    out.twist = slidingTwist(0.0, r, n, vp, n - mu * t);
  }
  return out;
}

}  // namespace clutterplan
