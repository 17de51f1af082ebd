#pragma once
// Everything an action primitive needs to evaluate candidates in one scene state, prepared once
// per state and shared by every primitive planning in it: the scene, the state (every object's
// pose samples, scene_state.hpp), the push predictions (the pre-computed database or the engine)
// and broad-phase structures over them. A primitive's own parameter values are its own
// (ActionPrimitive::setup).
#include <memory>
#include <vector>

#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/collision/spatial_grid.hpp"
#include "clutterplan/core/export.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/planning/scene_state.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// Everything a primitive needs to evaluate candidates in one scene state, prepared once and
/// shared by every primitive planning in it.
class CLUTTERPLAN_API PlanningContext {
 public:
  /// The scene before any action (SceneState::initial). `model` must be safe to call
  /// concurrently (both built-in models are). Throws InvalidArgument without a target.
  PlanningContext(const Scene& scene, std::shared_ptr<const ObjectPushModel> model);
  /// The scene in `state` (for instance an action's predicted next state). Throws
  /// InvalidArgument if stateProblem() finds one.
  PlanningContext(const Scene& scene, SceneState state,
                  std::shared_ptr<const ObjectPushModel> model);
  /// Refused: the context holds the scene by reference, and a temporary would not outlive it.
  PlanningContext(Scene&& scene, std::shared_ptr<const ObjectPushModel> model) = delete;
  /// Refused, as above.
  PlanningContext(Scene&& scene, SceneState state,
                  std::shared_ptr<const ObjectPushModel> model) = delete;

  /// The scene, held by reference: it must outlive the context.
  const Scene& scene() const { return scene_; }
  /// The model that predicts how pushed objects move.
  const ObjectPushModel& pushModel() const { return *model_; }
  /// The same model, shared: for contexts of later states.
  const std::shared_ptr<const ObjectPushModel>& sharedPushModel() const { return model_; }

  /// The state planned in: every object's pose samples.
  const SceneState& state() const { return state_; }
  /// Pose samples of object i, state().objects[i]'s poses (in the initial state, [0] is the
  /// nominal pose and the draws of its `uncertainty` follow).
  const std::vector<Pose2>& samplesOf(std::size_t objectIndex) const {
    return samples_[objectIndex];
  }
  /// Whether sample k of object i may rest with `pressure` (it was not committed to another).
  bool admits(std::size_t object, std::size_t sample, PressureDistribution pressure) const {
    return state_.objects[object][sample].admits(pressure);
  }
  std::size_t targetIndex() const { return targetIndex_; }  ///< the target's scene index

  /// Footprints at their initial poses, prepared for fast collision tests.
  const RoundedConvex& obstacleRegion(std::size_t obstacle) const {
    return obstacleRegions_[obstacle];
  }
  /// As above, for sample `sample` of object `object`.
  const RoundedConvex& objectRegion(std::size_t object, std::size_t sample) const {
    return objectRegions_[object][sample];
  }
  /// Broad phase over every obstacle and every object sample at its initial pose. An id below
  /// obstacleCount() is an obstacle; the others decode with sampleOfId().
  const SpatialGrid& staticGrid() const { return grid_; }
  /// The number of obstacles in the scene.
  int obstacleCount() const { return static_cast<int>(scene_.obstacles.size()); }
  /// One object sample: sample `sample` of object `object`.
  struct SampleRef {
    std::size_t object;  ///< scene index of the object
    std::size_t sample;  ///< index into samplesOf(object)
  };
  /// The object sample a staticGrid() id at or above obstacleCount() stands for.
  SampleRef sampleOfId(int id) const {
    return sampleRefs_[static_cast<std::size_t>(id - obstacleCount())];
  }
  /// Position of sample `sample` of object `object` among every object's samples, object by
  /// object (its staticGrid() id less obstacleCount()): an index for per-sample arrays.
  std::size_t sampleIndex(std::size_t object, std::size_t sample) const {
    return firstSampleIndices_[object] + sample;
  }
  /// Every sample of every object: the size of a per-sample array.
  std::size_t sampleCount() const { return sampleRefs_.size(); }

  /// The broad phase one level up: every obstacle (an id below obstacleCount()) and every object
  /// as one box around all its samples (id obstacleCount() + the object's scene index), so that
  /// a test against a distant object costs one box whatever its number of samples.
  const SpatialGrid& objectGrid() const { return objectGrid_; }
  /// A region that holds every sample of object `object` (RoundedConvex::hullOf): what misses it
  /// misses them all.
  const RoundedConvex& objectHull(std::size_t object) const { return objectHulls_[object]; }

  /// Footprints as outlines in their own frames, extracted once so the evaluator's loops place
  /// them without allocating: every hand part (with its pose in the hand frame) and every object.
  struct HandPartOutline {
    ShapeOutline outline;  ///< the part's shape, in its own frame S
    Pose2 X_HS;            ///< pose of the part's shape in the hand frame H
  };
  /// Every hand part's outline, in the hand's order of parts.
  const std::vector<HandPartOutline>& handOutlines() const { return handOutlines_; }
  /// The outline of object `object` (scene index), in its own frame.
  const ShapeOutline& objectOutline(std::size_t object) const { return objectOutlines_[object]; }

 private:
  const Scene& scene_;
  SceneState state_;
  std::shared_ptr<const ObjectPushModel> model_;
  std::vector<std::vector<Pose2>> samples_;
  std::size_t targetIndex_ = 0;
  std::vector<RoundedConvex> obstacleRegions_;
  std::vector<std::vector<RoundedConvex>> objectRegions_;
  std::vector<SampleRef> sampleRefs_;
  std::vector<std::size_t> firstSampleIndices_;  // per object: sampleRefs_ index of its sample 0
  SpatialGrid grid_;
  SpatialGrid objectGrid_;
  std::vector<RoundedConvex> objectHulls_;
  std::vector<HandPartOutline> handOutlines_;
  std::vector<ShapeOutline> objectOutlines_;
};

}  // namespace clutterplan
