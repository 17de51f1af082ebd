#include "clutterplan/collision/collision.hpp"

#include <optional>
#include <stdexcept>

#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/geometry/convex_hull.hpp"
#include "collision/fcl_adapter.hpp"

namespace clutterplan {
namespace {

// Signed distance by FCL; nullopt where GJK/EPA throws std::logic_error, as it may at exactly
// touching contact (FCL issues #390, #495).
std::optional<double> fclSignedDistanceOrNone(const fcl::CollisionObjectd& a,
                                              const fcl::CollisionObjectd& b) {
  fcl::DistanceRequestd request;
  request.enable_signed_distance = true;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  try {
    fcl::distance(&a, &b, request, result);
  } catch (const std::logic_error&) {
    return std::nullopt;
  }
  return result.min_distance;
}

// The same, a throw taken as touching: for the swept tests, which only ask "within the
// tolerance?".
double fclSignedDistance(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  return fclSignedDistanceOrNone(a, b).value_or(0.0);
}

// FCL's answers for shapes that touch or overlap come from EPA, which is not to be trusted: for
// two cylinders 1.5 mm deep it answers +1e-17 in one order of the pair and 0.5 µm off in the
// other. Below this distance the planner's own kernel answers instead.
constexpr double kEpaDistance = 1e-6;

// The planner's own kernel (exact for discs and polygons): apart, the distance; overlapping, the
// depth, the largest tolerance they still overlap deeper than (overlapsDeeperThan is monotone in
// it), bisected. nullopt for a shape it cannot hold (a polygon of more than
// RoundedConvex::kMaxOutlineVertices vertices).
std::optional<double> kernelSignedDistance(const Shape& a, const Pose2& X_WA, const Shape& b,
                                           const Pose2& X_WB) {
  if (a.vertices().size() > static_cast<std::size_t>(RoundedConvex::kMaxOutlineVertices) ||
      b.vertices().size() > static_cast<std::size_t>(RoundedConvex::kMaxOutlineVertices)) {
    return std::nullopt;
  }
  const RoundedConvex ra = RoundedConvex::fromShape(a, X_WA);
  const RoundedConvex rb = RoundedConvex::fromShape(b, X_WB);
  if (!overlapsDeeperThan(ra, rb, 0.0)) return separation(ra, rb);
  double lo = 0.0;
  double hi = 2.0 * (a.boundingRadius() + b.boundingRadius());
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (overlapsDeeperThan(ra, rb, mid) ? lo : hi) = mid;
  }
  return -lo;
}

// The region swept by shape a translating by `displacement` from X_WA, as an FCL object: the
// convex hull of the start and end footprints for a polygon, a capsule lying in the plane for a
// circle (its cross-section at z = 0 is the exact stadium, and it lies inside the prism of b).
fcl::CollisionObjectd sweptObject(const Shape& a, const Pose2& X_WA, const Vec2& displacement) {
  if (const auto* circle = a.asCircle()) {
    const double length = displacement.norm();
    if (length == 0.0) {
      return fcl::CollisionObjectd(detail::toFclGeometry(a), detail::toFclTransform(X_WA));
    }
    auto capsule = std::make_shared<fcl::Capsuled>(circle->radius(), length);
    fcl::Transform3d transform = fcl::Transform3d::Identity();
    const Vec2 mid = X_WA.translation() + 0.5 * displacement;
    transform.translation() = fcl::Vector3d(mid.x(), mid.y(), 0.0);
    transform.linear() =
        Eigen::Quaterniond::FromTwoVectors(fcl::Vector3d::UnitZ(),
                                           fcl::Vector3d(displacement.x(), displacement.y(), 0.0))
            .toRotationMatrix();
    return fcl::CollisionObjectd(capsule, transform);
  }
  std::vector<Vec2> points;
  for (const auto& p : a.vertices()) {
    points.push_back(X_WA * p);
    points.push_back(X_WA * p + displacement);
  }
  return fcl::CollisionObjectd(detail::toFclGeometry(ConvexPolygon(convexHull(points))),
                               fcl::Transform3d::Identity());
}

double sweptSignedDistance(const Shape& a, const Pose2& X_WA, const Vec2& displacement,
                           const fcl::CollisionObjectd& b) {
  return fclSignedDistance(sweptObject(a, X_WA, displacement), b);
}

// Bisection steps on the motion fraction: 2⁻⁴⁰ of the displacement is far below any tolerance.
constexpr int kBisectionSteps = 40;

}  // namespace

double signedDistance(const Shape& a, const Pose2& X_WA, const Shape& b, const Pose2& X_WB) {
  const fcl::CollisionObjectd objectA(detail::toFclGeometry(a), detail::toFclTransform(X_WA));
  const fcl::CollisionObjectd objectB(detail::toFclGeometry(b), detail::toFclTransform(X_WB));
  const auto d = fclSignedDistanceOrNone(objectA, objectB);
  if (d && *d > kEpaDistance) return *d;
  return kernelSignedDistance(a, X_WA, b, X_WB).value_or(d.value_or(0.0));
}

bool overlaps(const Shape& a, const Pose2& X_WA, const Shape& b, const Pose2& X_WB,
              double tolerance) {
  return signedDistance(a, X_WA, b, X_WB) < -tolerance;
}

bool sweptOverlaps(const Shape& a, const Pose2& X_WA, const Vec2& displacement, const Shape& b,
                   const Pose2& X_WB, double tolerance) {
  const fcl::CollisionObjectd objectB(detail::toFclGeometry(b), detail::toFclTransform(X_WB));
  return sweptSignedDistance(a, X_WA, displacement, objectB) < -tolerance;
}

std::optional<double> firstContactAlongTranslation(const Shape& a, const Pose2& X_WA,
                                                   const Vec2& displacement, const Shape& b,
                                                   const Pose2& X_WB, double tolerance) {
  const fcl::CollisionObjectd objectB(detail::toFclGeometry(b), detail::toFclTransform(X_WB));
  const fcl::CollisionObjectd objectA(detail::toFclGeometry(a), detail::toFclTransform(X_WA));
  if (fclSignedDistance(objectA, objectB) <= tolerance) return 0.0;
  if (sweptSignedDistance(a, X_WA, displacement, objectB) > tolerance) return std::nullopt;
  // The swept region grows with the fraction, so "touches b" is monotone in it: bisect.
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (sweptSignedDistance(a, X_WA, mid * displacement, objectB) <= tolerance) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

}  // namespace clutterplan
