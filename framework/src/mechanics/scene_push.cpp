#include "clutterplan/mechanics/scene_push.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

// An object counts as displaced once it moved by more than this (position [m] or yaw [rad]).
constexpr double kMovedTolerance = 1e-9;

bool displaced(const Pose2& a, const Pose2& b) {
  return (a.translation() - b.translation()).norm() > kMovedTolerance ||
         std::abs(wrapAngle(a.yaw() - b.yaw())) > kMovedTolerance;
}

// First hand travel at which a hand part, sweeping along the push, touches an obstacle.
std::optional<double> handHitsObstacle(const Hand& hand, const ScenePushRequest& request,
                                       double distance, const Obstacle& obstacle) {
  std::optional<double> first;
  const Vec2 displacement = distance * request.X_WH0.xAxis();
  for (const auto& part : hand.parts()) {
    const Pose2 X_WP = request.X_WH0 * part.placed.X_PS;
    if (!sweptOverlaps(part.placed.shape, X_WP, displacement, obstacle.shape, obstacle.X_WO))
      continue;
    const auto fraction = firstContactAlongTranslation(part.placed.shape, X_WP, displacement,
                                                       obstacle.shape, obstacle.X_WO);
    const double travel = fraction.value_or(0.0) * distance;
    if (!first || travel < *first) first = travel;
  }
  return first;
}

}  // namespace

ObjectPushModel::~ObjectPushModel() = default;
PushPoseSource::~PushPoseSource() = default;

int PushPoseSource::boundsAt(double travel, BoundPoses& out) const {
  out[0] = poseAt(travel);
  return 1;
}

PlanarPose PushPoseSource::planarPoseAt(double travel) const {
  return PlanarPose::of(poseAt(travel));
}

int PushPoseSource::planarBoundsAt(double travel, PlanarBoundPoses& out, bool withPose) const {
  BoundPoses poses;
  const int n = boundsAt(travel, poses);
  const int skip = withPose ? 0 : 1;
  for (int j = skip; j < n; ++j) {
    out[static_cast<std::size_t>(j - skip)] = PlanarPose::of(poses[static_cast<std::size_t>(j)]);
  }
  return n - skip;
}

bool PushPoseSource::positionBounds(double /*from*/, double /*to*/, Aabb& /*out*/) const {
  return false;
}

bool LazyPushResult::positionBounds(std::size_t first, std::size_t last, Aabb& out) const {
  if (source_) return source_->positionBounds(travel(first), travel(last), out);
  out = Aabb{};
  for (std::size_t i = first; i <= last; ++i) {
    const Vec2 p = eager_[i].X_H0O.translation();
    out.extend(Aabb{p, p});
  }
  return true;
}

int LazyPushResult::planarBoundsAt(double travel, PlanarBoundPoses& out, bool withPose) const {
  if (source_) return source_->planarBoundsAt(travel, out, withPose);
  if (!withPose) return 0;
  out[0] = PlanarPose::of(poseAtTravel(eager_, travel));
  return 1;
}

int LazyPushResult::boundsAt(double travel, BoundPoses& out) const {
  if (source_) return source_->boundsAt(travel, out);
  out[0] = poseAtTravel(eager_, travel);
  return 1;
}

LazyPushResult::LazyPushResult(PushResult result)
    : moved(result.moved),
      graspableTravel(result.graspableTravel),
      eager_(std::move(result.trajectory)),
      count_(eager_.size()) {}

LazyPushResult::LazyPushResult(std::shared_ptr<const PushPoseSource> source, double distance,
                               double spacing)
    : source_(std::move(source)), distance_(distance), spacing_(spacing) {
  CLUTTERPLAN_INVARIANT(source_ != nullptr && spacing > 0.0 && distance >= 0.0,
                        "a lazy push result needs a source, a positive spacing and a distance");
  const auto n = static_cast<std::size_t>(std::floor(distance / spacing + 1e-9));
  hasEnd_ = distance - static_cast<double>(n) * spacing > 1e-12;
  count_ = n + 1 + (hasEnd_ ? 1 : 0);
}

LazyPushResult ObjectPushModel::predictLazy(const Scene& scene, std::size_t objectIndex,
                                            PressureDistribution pressure, const Pose2& X_H0O,
                                            const PushOptions& options) const {
  return LazyPushResult(predict(scene, objectIndex, pressure, X_H0O, options));
}

PushResult DirectPushModel::predict(const Scene& scene, std::size_t objectIndex,
                                    PressureDistribution pressure, const Pose2& X_H0O,
                                    const PushOptions& options) const {
  const SceneObject& object = scene.objects.at(objectIndex);
  PushSimulator simulator(scene.hand, object.shape, pressure, scene.frictionFor(object));
  return simulator.push(X_H0O, options);
}

Pose2 poseAtTravel(const std::vector<PushSample>& trajectory, double s) {
  CLUTTERPLAN_INVARIANT(!trajectory.empty(), "a trajectory has at least its start sample");
  if (s <= trajectory.front().travel) return trajectory.front().X_H0O;
  if (s >= trajectory.back().travel) return trajectory.back().X_H0O;
  const auto upper = std::lower_bound(trajectory.begin(), trajectory.end(), s,
                                      [](const PushSample& p, double t) { return p.travel < t; });
  const auto lower = upper - 1;
  const double span = upper->travel - lower->travel;
  const double w = span > 0 ? (s - lower->travel) / span : 1.0;
  const Pose2& a = lower->X_H0O;
  const Pose2& b = upper->X_H0O;
  return Pose2((1 - w) * a.translation() + w * b.translation(),
               a.yaw() + w * wrapAngle(b.yaw() - a.yaw()));
}

ScenePushPrediction predictScenePush(const Scene& scene, const ScenePushRequest& request,
                                     const ObjectPushModel& model) {
  ScenePushPrediction prediction;
  const Pose2 X_H0W = request.X_WH0.inverse();
  const auto targetIt = std::find_if(scene.objects.begin(), scene.objects.end(),
                                     [](const SceneObject& o) { return o.target; });
  const std::size_t targetIndex = static_cast<std::size_t>(targetIt - scene.objects.begin());

  // With stop-at-graspable, each pressure distribution's push ends where its target prediction
  // becomes graspable; so the target goes first.
  std::map<PressureDistribution, double> distanceFor;
  for (auto pressure : scene.physics.pressure) distanceFor[pressure] = request.distance;
  PushOptions options;
  options.step = request.step;
  options.sampleSpacing = request.step;

  bool graspableUnderAll = scene.hand.isGripper() && targetIt != scene.objects.end();
  double graspableAt = 0.0;
  if (targetIt != scene.objects.end()) {
    for (auto pressure : scene.physics.pressure) {
      options.distance = request.distance;
      options.stopWhenGraspable = request.stopWhenGraspable;
      PushResult result =
          model.predict(scene, targetIndex, pressure, X_H0W * targetIt->X_WO, options);
      if (result.graspableTravel) {
        graspableAt = std::max(graspableAt, *result.graspableTravel);
        if (request.stopWhenGraspable) distanceFor[pressure] = *result.graspableTravel;
      } else {
        graspableUnderAll = false;
      }
      prediction.objects.push_back({targetIndex, pressure, std::move(result), {}});
    }
  }
  if (graspableUnderAll) prediction.targetGraspableAt = graspableAt;

  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (i == targetIndex) continue;
    for (auto pressure : scene.physics.pressure) {
      options.distance = distanceFor[pressure];
      options.stopWhenGraspable = false;
      prediction.objects.push_back(
          {i,
           pressure,
           model.predict(scene, i, pressure, X_H0W * scene.objects[i].X_WO, options),
           {}});
    }
  }
  std::stable_sort(prediction.objects.begin(), prediction.objects.end(),
                   [](const ObjectPushPrediction& a, const ObjectPushPrediction& b) {
                     return a.objectIndex < b.objectIndex;
                   });
  for (auto& object : prediction.objects) {
    object.trajectory_W.reserve(object.result.trajectory.size());
    for (const auto& sample : object.result.trajectory) {
      object.trajectory_W.push_back({sample.travel, request.X_WH0 * sample.X_H0O});
    }
  }
  prediction.distance = 0.0;
  for (const auto& [pressure, distance] : distanceFor) {
    prediction.distance = std::max(prediction.distance, distance);
  }

  // Collisions, per pressure distribution: the hand against obstacles, then every displaced
  // object against every other object (at its own predicted pose) and every obstacle.
  for (auto pressure : scene.physics.pressure) {
    const double distance = distanceFor[pressure];
    for (const auto& obstacle : scene.obstacles) {
      if (auto travel = handHitsObstacle(scene.hand, request, distance, obstacle)) {
        prediction.collisions.push_back({"hand", obstacle.name, pressure, *travel});
      }
    }
    std::vector<const ObjectPushPrediction*> byObject(scene.objects.size(), nullptr);
    for (const auto& object : prediction.objects) {
      if (object.pressure == pressure) byObject[object.objectIndex] = &object;
    }
    std::map<std::pair<std::size_t, std::string>, double> firstHit;  // (mover, other) → travel
    const int samples = static_cast<int>(std::ceil(distance / request.step - 1e-9));
    for (int k = 0; k <= samples; ++k) {
      const double s = std::min(distance, k * request.step);
      std::vector<Pose2> poses(scene.objects.size());
      std::vector<bool> moving(scene.objects.size(), false);
      for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        poses[i] = poseAtTravel(byObject[i]->trajectory_W, s);
        moving[i] = displaced(poses[i], scene.objects[i].X_WO);
      }
      auto record = [&](std::size_t mover, const std::string& other) {
        firstHit.try_emplace({mover, other}, s);
      };
      for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (!moving[i]) continue;
        const auto& a = scene.objects[i];
        for (std::size_t j = 0; j < scene.objects.size(); ++j) {
          if (j == i || (moving[j] && j < i)) continue;  // a moving pair is checked once
          if (overlaps(a.shape, poses[i], scene.objects[j].shape, poses[j])) {
            record(i, scene.objects[j].name);
          }
        }
        for (const auto& obstacle : scene.obstacles) {
          if (overlaps(a.shape, poses[i], obstacle.shape, obstacle.X_WO)) record(i, obstacle.name);
        }
      }
    }
    std::vector<PredictedCollision> found;
    for (const auto& [key, travel] : firstHit) {
      found.push_back({scene.objects[key.first].name, key.second, pressure, travel});
    }
    std::stable_sort(found.begin(), found.end(),
                     [](const auto& x, const auto& y) { return x.travel < y.travel; });
    prediction.collisions.insert(prediction.collisions.end(), found.begin(), found.end());
  }
  return prediction;
}

}  // namespace clutterplan
