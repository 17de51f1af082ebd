#include "clutterplan/scene/task_defaults.hpp"

#include <cmath>
#include <limits>

namespace clutterplan {
namespace {

constexpr double kRestBeyond = 0.25;   // the rest pose, past everything in the scene [m]
constexpr double kPlaceBeyond = 0.10;  // the default place region, past everything [m]
constexpr double kPlaceSide = 0.30;    // the default place region's side [m]

// The scene's box (everything's bounding circles) and the direction the hand comes from.
struct SceneFrame {
  Vec2 centre;
  Vec2 half;
  Vec2 u;  // unit: the mean approach direction
  // How far the box reaches from its centre along the unit direction v.
  double reach(const Vec2& v) const {
    return std::abs(v.x()) * half.x() + std::abs(v.y()) * half.y();
  }
};

SceneFrame frameOf(const Scene& scene) {
  // The mean approach direction, if the approaches do not cover the circle.
  Vec2 mean = Vec2::Zero();
  const auto approaches = scene.planner.approachDeg.values();
  for (double deg : approaches) {
    mean += Vec2(std::cos(deg * M_PI / 180.0), std::sin(deg * M_PI / 180.0));
  }
  const bool directed = !approaches.empty() && mean.norm() > 0.1 * approaches.size();
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  auto extend = [&](const Shape& shape, const Pose2& X_WO) {
    const Vec2 r = Vec2::Constant(shape.boundingRadius());
    lo = lo.cwiseMin(X_WO.translation() - r);
    hi = hi.cwiseMax(X_WO.translation() + r);
  };
  for (const auto& o : scene.objects) extend(o.shape, o.X_WO);
  for (const auto& o : scene.obstacles) extend(o.shape, o.X_WO);
  return {0.5 * (lo + hi), 0.5 * (hi - lo), directed ? Vec2(mean.normalized()) : Vec2(1.0, 0.0)};
}

}  // namespace

Pose2 defaultRestPose(const Scene& scene) {
  const SceneFrame f = frameOf(scene);
  // Back from the centre against the approach, past the scene's box and 0.25 m more.
  return Pose2(f.centre - (f.reach(f.u) + kRestBeyond) * f.u, std::atan2(f.u.y(), f.u.x()));
}

WorldRect defaultPlaceRegion(const Scene& scene) {
  const SceneFrame f = frameOf(scene);
  const Vec2 left(-f.u.y(), f.u.x());
  const Vec2 centre = f.centre + (f.reach(left) + kPlaceBeyond + 0.5 * kPlaceSide) * left;
  const Vec2 half = Vec2::Constant(0.5 * kPlaceSide);
  return WorldRect{centre - half, centre + half};
}

WorldRect placeRegionOf(const Scene& scene) {
  return scene.planner.task.placeRegion.value_or(defaultPlaceRegion(scene));
}

}  // namespace clutterplan
