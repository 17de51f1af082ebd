#include "clutterplan/scene/scene.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/collision/planar_convex.hpp"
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
  for (long i = 0; i <= count; ++i) out.push_back(from + static_cast<double>(i) * step);
  return out;
}

const SceneObject& Scene::target() const {
  for (const auto& object : objects) {
    if (object.target) return object;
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

std::vector<SceneProblem> validateScene(const Scene& scene) {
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
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& a = scene.objects[i];
    for (std::size_t j = 0; j < i; ++j) {
      const auto& b = scene.objects[j];
      const double d = signedDistance(a.shape, a.X_WO, b.shape, b.X_WO);
      if (d < -kContactTolerance) reportOverlap(fmt::format("objects[{}]", i), b.name, d);
    }
    for (const auto& obstacle : scene.obstacles) {
      const double d = signedDistance(a.shape, a.X_WO, obstacle.shape, obstacle.X_WO);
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
