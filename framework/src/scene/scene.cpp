#include "clutterplan/scene/scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/collision/spatial_grid.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/geometry/enclosing_polygon.hpp"

namespace clutterplan {

const char* toString(PressureDistribution pressure) {
  switch (pressure) {
    case PressureDistribution::kUniform:
      return "uniform";
    case PressureDistribution::kPeriphery:
      return "periphery";
    case PressureDistribution::kCenter:
      return "center";
  }
  return "unknown";
}

std::optional<PressureDistribution> pressureFromString(const std::string& text) {
  if (text == "uniform") return PressureDistribution::kUniform;
  if (text == "periphery") return PressureDistribution::kPeriphery;
  if (text == "center") return PressureDistribution::kCenter;
  return std::nullopt;
}

std::vector<double> SampleRange::values() const {
  if (!(step > 0) || !std::isfinite(from) || !std::isfinite(to) || to < from) {
    throw InvalidArgument(
        fmt::format("range needs finite from <= to and step > 0, got from {} to {} step {}", from,
                    to, step));
  }
  std::vector<double> out;
  const auto count = static_cast<long>(std::floor((to - from) / step * (1.0 + 1e-12) + 1e-9));
  out.reserve(static_cast<std::size_t>(count + 1));
  // Snapped to 1e-12 so a value reads as the decimal the range spells (0.01, not the
  // 0.010000000000000009 that -0.07 + 8 * 0.01 computes to).
  for (long i = 0; i <= count; ++i) {
    out.push_back(std::round((from + static_cast<double>(i) * step) * 1e12) / 1e12);
  }
  return out;
}

const SceneObject& Scene::target() const { return objects[targetIndex()]; }

std::size_t Scene::targetIndex() const {
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].target) return i;
  }
  throw InvalidArgument(fmt::format("scene '{}' has no target object", name));
}

double Scene::frictionFor(const SceneObject& object) const {
  return object.friction.value_or(physics.handObjectFriction);
}

const SceneObject* Scene::findObject(const std::string& objectName) const {
  for (const auto& object : objects) {
    if (object.name == objectName) return &object;
  }
  return nullptr;
}

const Obstacle* Scene::findObstacle(const std::string& obstacleName) const {
  for (const auto& obstacle : obstacles) {
    if (obstacle.name == obstacleName) return &obstacle;
  }
  return nullptr;
}

std::vector<SceneProblem> validateScene(const Scene& scene, ValidationStats* stats) {
  std::vector<SceneProblem> problems;
  int targets = 0;
  for (const auto& object : scene.objects) targets += object.target ? 1 : 0;
  if (targets == 0) {
    problems.push_back({"objects", "no object is the target: mark exactly one with 'target: true'"});
  } else if (targets > 1) {
    std::string names;
    for (const auto& object : scene.objects) {
      if (object.target) names += (names.empty() ? "'" : ", '") + object.name + "'";
    }
    problems.push_back({"objects", fmt::format("{} objects are targets ({}); exactly one may be",
                                               targets, names)});
  }

  std::set<std::string> seen;
  auto checkName = [&](const std::string& name, const std::string& path) {
    if (!seen.insert(name).second) {
      problems.push_back({path + ".name", fmt::format("duplicate name '{}'", name)});
    }
  };
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    checkName(scene.objects[i].name, fmt::format("objects[{}]", i));
  }
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    checkName(scene.obstacles[i].name, fmt::format("obstacles[{}]", i));
  }

  auto reportOverlap = [&](const std::string& path, const std::string& other, double distance) {
    problems.push_back({path, fmt::format("footprint overlaps '{}' (penetration {:.1f} mm)", other,
                                          -distance * 1e3)});
  };
  // Broad phase: each footprint's box is its bounding disc's, grown by the tolerance; one grid
  // for objects and one for obstacles, each with cells as large as its largest member, so that
  // a footprint covers at most four cells of its own grid.
  auto boxOf = [](const Shape& shape, const Pose2& X_WO) {
    const double r = shape.boundingRadius() + kContactTolerance;
    return Aabb{X_WO.translation() - Vec2::Constant(r), X_WO.translation() + Vec2::Constant(r)};
  };
  auto gridOf = [&](const auto& items) {
    double largest = 1e-3;
    for (const auto& item : items) largest = std::max(largest, 2.0 * item.shape.boundingRadius());
    SpatialGrid grid(largest);
    for (std::size_t i = 0; i < items.size(); ++i) {
      grid.insert(static_cast<int>(i), boxOf(items[i].shape, items[i].X_WO));
    }
    return grid;
  };
  const SpatialGrid objectGrid = gridOf(scene.objects);
  const SpatialGrid obstacleGrid = gridOf(scene.obstacles);
  std::vector<int> near;
  auto distance = [&](const Shape& a, const Pose2& X_WA, const Shape& b, const Pose2& X_WB) {
    if (stats) ++stats->pairTests;
    return signedDistance(a, X_WA, b, X_WB);
  };
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& a = scene.objects[i];
    const Aabb box = boxOf(a.shape, a.X_WO);
    objectGrid.query(box, near);  // ascending: the problems come in the order they always did
    for (int j : near) {
      if (static_cast<std::size_t>(j) >= i) break;
      const auto& b = scene.objects[static_cast<std::size_t>(j)];
      const double d = distance(a.shape, a.X_WO, b.shape, b.X_WO);
      if (d < -kContactTolerance) reportOverlap(fmt::format("objects[{}]", i), b.name, d);
    }
    obstacleGrid.query(box, near);
    for (int k : near) {
      const auto& obstacle = scene.obstacles[static_cast<std::size_t>(k)];
      const double d = distance(a.shape, a.X_WO, obstacle.shape, obstacle.X_WO);
      if (d < -kContactTolerance) reportOverlap(fmt::format("objects[{}]", i), obstacle.name, d);
    }
  }
  return problems;
}

std::optional<PlannedFootprint> plannedFootprint(const Shape& given) {
  const ConvexPolygon* polygon = given.asPolygon();
  constexpr auto kPlannerVertices = static_cast<std::size_t>(RoundedConvex::kMaxOutlineVertices);
  if (polygon == nullptr || polygon->size() <= kPlannerVertices) return std::nullopt;
  EnclosingPolygon simplified =
      enclosingPolygon(polygon->vertices(), RoundedConvex::kMaxOutlineVertices);
  return PlannedFootprint{Shape(ConvexPolygon(std::move(simplified.vertices))), simplified.error};
}

std::vector<FootprintSimplification> simplifyFootprints(Scene& scene) {
  std::vector<FootprintSimplification> done;
  auto simplify = [&](auto& item, std::string path) {
    if (item.givenShape) return;
    auto planned = plannedFootprint(item.shape);
    if (!planned) return;
    done.push_back({std::move(path), item.shape.vertices().size(), planned->shape.vertices().size(),
                    planned->error});
    item.givenShape = std::move(item.shape);
    item.shape = std::move(planned->shape);
  };
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    simplify(scene.objects[i], fmt::format("objects[{}]", i));
  }
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    simplify(scene.obstacles[i], fmt::format("obstacles[{}]", i));
  }
  return done;
}

}  // namespace clutterplan
