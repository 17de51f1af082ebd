#include "clutterplan/planning/planning_context.hpp"

#include "clutterplan/core/error.hpp"

namespace clutterplan {

PlanningContext::PlanningContext(const Scene& scene, std::shared_ptr<const ObjectPushModel> model)
    : PlanningContext(scene, SceneState::initial(scene), std::move(model)) {}

PlanningContext::PlanningContext(const Scene& scene, SceneState state,
                                 std::shared_ptr<const ObjectPushModel> model)
    : scene_(scene), state_(std::move(state)), model_(std::move(model)) {
  CLUTTERPLAN_INVARIANT(model_ != nullptr, "a planning context needs a push model");
  targetIndex_ = scene.targetIndex();  // throws without a target
  if (auto problem = stateProblem(scene, state_)) {
    throw InvalidArgument("cannot plan in this scene state: " + *problem);
  }
  samples_.resize(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    for (const auto& sample : state_.objects[i]) samples_[i].push_back(sample.X_WO);
  }

  for (std::size_t j = 0; j < scene.obstacles.size(); ++j) {
    obstacleRegions_.push_back(
        RoundedConvex::fromShape(scene.obstacles[j].shape, scene.obstacles[j].X_WO));
    grid_.insert(static_cast<int>(j), obstacleRegions_.back().bounds());
    objectGrid_.insert(static_cast<int>(j), obstacleRegions_.back().bounds());
  }
  objectRegions_.resize(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    firstSampleIndices_.push_back(sampleRefs_.size());
    for (std::size_t k = 0; k < samples_[i].size(); ++k) {
      objectRegions_[i].push_back(RoundedConvex::fromShape(scene.objects[i].shape, samples_[i][k]));
      grid_.insert(obstacleCount() + static_cast<int>(sampleRefs_.size()),
                   objectRegions_[i].back().bounds());
      sampleRefs_.push_back({i, k});
    }
    objectHulls_.push_back(RoundedConvex::hullOf(objectRegions_[i].data(),
                                                 static_cast<int>(objectRegions_[i].size()), 0.0));
    objectGrid_.insert(obstacleCount() + static_cast<int>(i), objectHulls_.back().bounds());
  }
  for (const auto& part : scene.hand.parts()) {
    handOutlines_.push_back({ShapeOutline(part.placed.shape), part.placed.X_PS});
  }
  for (const auto& object : scene.objects) objectOutlines_.emplace_back(object.shape);
}

}  // namespace clutterplan
