#include "clutterplan/planning/grasp_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "clutterplan/core/error.hpp"

namespace clutterplan {

namespace {

// True if the objects do not all rest with the same distribution.
bool differ(const std::vector<PressureDistribution>& pressures) {
  return std::any_of(pressures.begin(), pressures.end(),
                     [&](PressureDistribution p) { return p != pressures.front(); });
}

bool poseChanged(const Pose2& a, const Pose2& b) {
  return (a.translation() - b.translation()).norm() > kReplayMovedTolerance ||
         std::abs(wrapAngle(a.yaw() - b.yaw())) > kReplayMovedTolerance;
}

const ObjectOutcome* predictionFor(const std::vector<ObjectOutcome>& predicted,
                                   const std::string& name, PressureDistribution pressure) {
  for (const auto& outcome : predicted) {
    if (outcome.name == name && outcome.pressure == pressure) return &outcome;
  }
  return nullptr;
}

PressureCheck comparePressure(const Scene& scene, const PlannedAction& grasp,
                              const std::vector<PressureDistribution>& pressures,
                              const ReplayResult& replay, const CheckTolerance& tolerance,
                              bool closes = true) {
  PressureCheck check;
  check.objectPressures = pressures;
  check.pressure = pressures.front();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].target) check.pressure = pressures[i];
  }
  check.targetGrasped = replay.targetGrasped.value_or(false);
  check.contacts = replay.contacts;
  check.steps = replay.steps;
  if (closes && !check.targetGrasped) {
    check.disagreements.push_back("the target is not between the fingers");
  }
  for (const auto& c : replay.contacts) {
    check.disagreements.push_back(
        c.whileClosing ? fmt::format("'{}' touched '{}' while the fingers closed", c.a, c.b)
                       : fmt::format("'{}' touched '{}' after {:.3f} m of hand travel", c.a, c.b, c.travel));
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& object = scene.objects[i];
    ObjectCheck entry;
    entry.name = object.name;
    entry.pressure = pressures[i];
    const ObjectOutcome* predicted = predictionFor(grasp.predicted, object.name, pressures[i]);
    entry.predictedFinal = predicted ? predicted->final : object.X_WO;
    entry.predictedMoved = predicted ? predicted->moved : false;
    entry.simulatedFinal = replay.trajectories_W.at(i).back().X_H0O;
    entry.simulatedMoved = poseChanged(object.X_WO, entry.simulatedFinal);
    entry.positionError = (entry.predictedFinal.translation() - entry.simulatedFinal.translation()).norm();
    entry.yawErrorDeg =
        radToDeg(std::abs(wrapAngle(entry.predictedFinal.yaw() - entry.simulatedFinal.yaw())));
    entry.yawChecked = object.shape.type() != ShapeType::kCircle;
    if (entry.positionError > tolerance.position || (entry.yawChecked && entry.yawErrorDeg > tolerance.yawDeg)) {
      check.disagreements.push_back(fmt::format(
          "'{}' ends {:.1f} mm and {:.1f} deg from its predicted pose (tolerance {:g} mm, "
          "{:g} deg)",
          object.name, entry.positionError * 1e3, entry.yawErrorDeg, tolerance.position * 1e3,
          tolerance.yawDeg));
    }
    check.objects.push_back(std::move(entry));
  }
  check.agrees = check.disagreements.empty();
  return check;
}

}  // namespace

bool PressureCheck::mixed() const { return differ(objectPressures); }

bool GraspCheck::targetGrasped() const {
  return !pressures.empty() &&
         std::all_of(pressures.begin(), pressures.end(), [](const auto& p) { return p.targetGrasped; });
}

bool GraspCheck::agrees() const {
  return !pressures.empty() &&
         std::all_of(pressures.begin(), pressures.end(), [](const auto& p) { return p.agrees; });
}

std::vector<std::vector<PressureDistribution>> replayPressureCombinations(
    const Scene& scene, const std::vector<ObjectOutcome>& predicted) {
  const auto& distributions = scene.physics.pressure;
  const std::size_t objects = scene.objects.size();
  std::vector<std::vector<PressureDistribution>> out;
  for (const PressureDistribution p : distributions) out.emplace_back(objects, p);
  std::vector<std::size_t> moved;  // objects the plan moves under some distribution
  for (std::size_t i = 0; i < objects; ++i) {
    const bool moves = std::any_of(predicted.begin(), predicted.end(), [&](const ObjectOutcome& o) {
      return o.name == scene.objects[i].name && o.moved;
    });
    if (moves) moved.push_back(i);
  }
  const std::size_t n = distributions.size();
  if (n < 2 || moved.size() < 2) return out;
  std::size_t all = 1;  // n^|moved|, stopping once past the cap
  for (std::size_t k = 0; k < moved.size() && all <= kMaxPressureCombinations; ++k) all *= n;
  if (all <= kMaxPressureCombinations) {
    for (std::size_t code = 0; code < all; ++code) {  // digit k: moved[k]'s distribution
      std::vector<PressureDistribution> c(objects);
      std::size_t rest = code;
      std::vector<PressureDistribution> ofMoved;
      for (std::size_t k = 0; k < moved.size(); ++k, rest /= n) {
        ofMoved.push_back(distributions[rest % n]);
      }
      for (std::size_t i = 0; i < objects; ++i) c[i] = ofMoved.front();
      for (std::size_t k = 0; k < moved.size(); ++k) c[moved[k]] = ofMoved[k];
      if (differ(c)) out.push_back(std::move(c));
    }
    return out;
  }
  for (std::size_t a = 0; a < moved.size(); ++a) {
    for (std::size_t b = a + 1; b < moved.size(); ++b) {
      for (const PressureDistribution p : distributions) {
        for (const PressureDistribution q : distributions) {
          if (p == q) continue;
          std::vector<PressureDistribution> c(objects, p);
          c[moved[b]] = q;
          out.push_back(std::move(c));
        }
      }
    }
  }
  return out;
}

PressureCheck checkActionUnder(const PlanChecker& checker, const ParameterSet& parameters,
                               const Scene& scene, const PlannedAction& action,
                               const std::vector<PressureDistribution>& pressures, bool grasp,
                               const CheckTolerance& tolerance) {
  if (grasp && !scene.hand.isGripper())
    throw InvalidArgument("checking a grasp needs a gripper hand");
  ReplayRequest request;
  request.X_WH0 = action.X_WH_start;
  request.distance = action.pushDistance;
  request.pressure = pressures.front();
  request.objectPressures = pressures;
  request.closeFingers = grasp;
  const ReplayResult replay = checker.replay(scene, parameters, request);
  return comparePressure(scene, action, pressures, replay, tolerance, grasp);
}

GraspCheck checkGrasp(const PlanChecker& checker, const ParameterSet& parameters,
                      const Scene& scene, const PlannedAction& grasp,
                      const CheckTolerance& tolerance) {
  if (!scene.hand.isGripper()) throw InvalidArgument("checking a grasp needs a gripper hand");
  GraspCheck out;
  out.engine = checker.name();
  out.tolerance = tolerance;
  for (auto& pressures : replayPressureCombinations(scene, grasp.predicted)) {
    out.pressures.push_back(
        checkActionUnder(checker, parameters, scene, grasp, pressures, true, tolerance));
  }
  return out;
}

ScenePushPrediction replayScenePush(const PlanChecker& checker, const ParameterSet& parameters,
                                    const Scene& scene, const ScenePushRequest& request) {
  ScenePushPrediction out;
  const auto region = graspRegionOf(scene.hand);
  bool graspableUnderAll = region.has_value();
  double graspableAt = 0.0;
  for (const PressureDistribution pressure : scene.physics.pressure) {
    ReplayRequest replayRequest;
    replayRequest.X_WH0 = request.X_WH0;
    replayRequest.distance = request.distance;
    replayRequest.pressure = pressure;
    replayRequest.stopWhenGraspable = request.stopWhenGraspable;
    replayRequest.sampleSpacing = request.step;
    const ReplayResult replay = checker.replay(scene, parameters, replayRequest);
    out.distance = std::max(out.distance, replay.travel);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      ObjectPushPrediction object;
      object.objectIndex = i;
      object.pressure = pressure;
      object.trajectory_W = replay.trajectories_W.at(i);
      const Pose2 X_H0W = request.X_WH0.inverse();
      for (const auto& sample : object.trajectory_W) {
        const Pose2 X_H0O = X_H0W * sample.X_H0O;
        object.result.trajectory.push_back({sample.travel, X_H0O});
        if (region && !object.result.graspableTravel) {
          // The hand has moved `travel` along its +x: the COM in the current hand frame.
          const Vec2 com_H = X_H0O.translation() - Vec2(sample.travel, 0.0);
          if (region->contains(com_H)) object.result.graspableTravel = sample.travel;
        }
      }
      object.result.moved = poseChanged(scene.objects[i].X_WO, object.trajectory_W.back().X_H0O);
      if (scene.objects[i].target) {
        if (replay.targetGraspableAt) {
          graspableAt = std::max(graspableAt, *replay.targetGraspableAt);
        } else {
          graspableUnderAll = false;
        }
      }
      out.objects.push_back(std::move(object));
    }
    for (const auto& c : replay.contacts) out.collisions.push_back({c.a, c.b, pressure, c.travel});
  }
  if (graspableUnderAll) out.targetGraspableAt = graspableAt;
  // Object-major like the quasi-static engine's output.
  std::stable_sort(out.objects.begin(), out.objects.end(),
                   [](const auto& a, const auto& b) { return a.objectIndex < b.objectIndex; });
  return out;
}

}  // namespace clutterplan
