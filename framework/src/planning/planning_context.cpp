#include "clutterplan/planning/planning_context.hpp"

#include <random>

#include "clutterplan/core/error.hpp"
#include "clutterplan/core/seed.hpp"

namespace clutterplan {

PlanningContext::PlanningContext(const Scene& scene, std::shared_ptr<const ObjectPushModel> model)
    : scene_(scene), model_(std::move(model)) {
  CLUTTERPLAN_INVARIANT(model_ != nullptr, "a planning context needs a push model");
  bool found = false;
  samples_.resize(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& object = scene.objects[i];
    if (object.target) {
      targetIndex_ = i;
      found = true;
    }
    samples_[i].push_back(object.X_WO);
    if (!object.uncertainty || scene.planner.uncertaintySamples <= 0) continue;
    std::mt19937_64 rng(mixSeed(scene.planner.seed, i));
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int k = 0; k < scene.planner.uncertaintySamples; ++k) {
      const double dx = object.uncertainty->sigmaX * normal(rng);
      const double dy = object.uncertainty->sigmaY * normal(rng);
      const double dyaw = object.uncertainty->sigmaYaw * normal(rng);
      samples_[i].emplace_back(object.X_WO.x() + dx, object.X_WO.y() + dy,
                               wrapAngle(object.X_WO.yaw() + dyaw));
    }
  }
  if (!found) throw InvalidArgument("the scene has no target object");

  for (std::size_t j = 0; j < scene.obstacles.size(); ++j) {
    obstacleRegions_.push_back(RoundedConvex::fromShape(scene.obstacles[j].shape, scene.obstacles[j].X_WO));
    grid_.insert(static_cast<int>(j), obstacleRegions_.back().bounds());
  }
  objectRegions_.resize(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    for (std::size_t k = 0; k < samples_[i].size(); ++k) {
      objectRegions_[i].push_back(RoundedConvex::fromShape(scene.objects[i].shape, samples_[i][k]));
      grid_.insert(obstacleCount() + static_cast<int>(sampleRefs_.size()), objectRegions_[i].back().bounds());
      sampleRefs_.push_back({i, k});
    }
  }
  for (const auto& part : scene.hand.parts()) {
    handOutlines_.push_back({ShapeOutline(part.placed.shape), part.placed.X_PS});
  }
  for (const auto& object : scene.objects) objectOutlines_.emplace_back(object.shape);
}

}  // namespace clutterplan
