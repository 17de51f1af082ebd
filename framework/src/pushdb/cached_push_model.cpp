#include "clutterplan/pushdb/cached_push_model.hpp"

#include <fmt/format.h>

#include "clutterplan/core/error.hpp"

namespace clutterplan {

CachedPushModel::CachedPushModel(const Scene& scene, PushDatabase& database)
    : tables_(pushTablesForScene(scene, database)) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    for (auto pressure : scene.physics.pressure) {
      predictors_.emplace(std::make_pair(i, pressure),
                          database.predictor(scene.hand, scene.objects[i].shape, pressure,
                                             scene.frictionFor(scene.objects[i])));
    }
  }
}

PushResult CachedPushModel::predict(const Scene& scene, std::size_t objectIndex,
                                    PressureDistribution pressure, const Pose2& X_H0O,
                                    const PushOptions& options) const {
  const auto it = predictors_.find({objectIndex, pressure});
  if (it == predictors_.end()) {
    throw InvalidArgument(fmt::format("no push table for object {} under pressure '{}'",
                                      objectIndex, toString(pressure)));
  }
  const PushPredictor& predictor = it->second;
  const PushPrediction end = predictor.predict(X_H0O, options.distance);
  if (end.outcome == PushOutcome::kBeyondTable || end.outcome == PushOutcome::kOverlapping) {
    return fallback_.predict(scene, objectIndex, pressure, X_H0O, options);
  }
  PushResult result;
  double distance = options.distance;
  if (end.graspableTravel && *end.graspableTravel <= distance) {
    result.graspableTravel = end.graspableTravel;
    if (options.stopWhenGraspable) distance = *end.graspableTravel;
  }
  result.trajectory = predictor.trajectory(X_H0O, distance);
  const Pose2& last = result.trajectory.back().X_H0O;
  result.moved = end.outcome == PushOutcome::kPushed &&
                 ((last.translation() - X_H0O.translation()).norm() > 1e-9 ||
                  std::abs(wrapAngle(last.yaw() - X_H0O.yaw())) > 1e-9);
  return result;
}

}  // namespace clutterplan
