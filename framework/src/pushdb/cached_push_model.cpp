#include "clutterplan/pushdb/cached_push_model.hpp"

#include <fmt/format.h>

#include <cmath>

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

LazyPushResult::LazyPushResult(PushResult result)
    : moved(result.moved),
      graspableTravel(result.graspableTravel),
      eager_(std::move(result.trajectory)),
      count_(eager_.size()) {}

const PushPredictor& CachedPushModel::predictorFor(std::size_t objectIndex,
                                                   PressureDistribution pressure) const {
  const auto it = predictors_.find({objectIndex, pressure});
  if (it == predictors_.end()) {
    throw InvalidArgument(fmt::format("no push table for object {} under pressure '{}'",
                                      objectIndex, toString(pressure)));
  }
  return it->second;
}

LazyPushResult CachedPushModel::predictLazy(const Scene& scene, std::size_t objectIndex,
                                            PressureDistribution pressure, const Pose2& X_H0O,
                                            const PushOptions& options) const {
  const PushPredictor& predictor = predictorFor(objectIndex, pressure);
  const PushPrediction end = predictor.predict(X_H0O, options.distance);
  if (end.outcome == PushOutcome::kBeyondTable || end.outcome == PushOutcome::kOverlapping) {
    return LazyPushResult(fallback_.predict(scene, objectIndex, pressure, X_H0O, options));
  }
  // The same decisions as predict(); the samples are those PushTable::trajectory would give.
  LazyPushResult result;
  double distance = options.distance;
  if (end.graspableTravel && *end.graspableTravel <= distance) {
    result.graspableTravel = end.graspableTravel;
    if (options.stopWhenGraspable) distance = *end.graspableTravel;
  }
  const PushTable& table = predictor.table();
  const double spacing = table.inputs().grid.sampleSpacing;
  const auto n = static_cast<std::size_t>(std::floor(distance / spacing + 1e-9));
  result.table_ = &table;
  result.X_H0O_ = X_H0O;
  result.distance_ = distance;
  result.spacing_ = spacing;
  result.hasEnd_ = distance - static_cast<double>(n) * spacing > 1e-12;
  result.count_ = n + 1 + (result.hasEnd_ ? 1 : 0);
  const Pose2 last = result.pose(result.count_ - 1);
  result.moved = end.outcome == PushOutcome::kPushed &&
                 ((last.translation() - X_H0O.translation()).norm() > 1e-9 ||
                  std::abs(wrapAngle(last.yaw() - X_H0O.yaw())) > 1e-9);
  return result;
}

PushResult CachedPushModel::predict(const Scene& scene, std::size_t objectIndex,
                                    PressureDistribution pressure, const Pose2& X_H0O,
                                    const PushOptions& options) const {
  const PushPredictor& predictor = predictorFor(objectIndex, pressure);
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
