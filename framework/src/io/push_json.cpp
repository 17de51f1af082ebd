#include "clutterplan/io/push_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace clutterplan {
namespace {

// Degrees rounded to 1e-9 so that a yaw written as 30 reads back as 30, not 29.999999999999996.
double cleanDegrees(double degrees) { return std::round(degrees * 1e9) / 1e9; }

nlohmann::ordered_json poseJson(const Pose2& X) { return {X.x(), X.y(), cleanDegrees(X.yawDegrees())}; }

}  // namespace

std::string pushPredictionToJson(const Scene& scene, const ScenePushPrediction& prediction,
                                 const std::string& engine, const std::string& source,
                                 int indent) {
  nlohmann::ordered_json out;
  out["schema_version"] = kPushJsonSchemaVersion;
  out["engine"] = engine;
  out["source"] = source;
  out["hand_travel"] = prediction.distance;
  auto& objects = out["objects"] = nlohmann::ordered_json::array();
  for (const auto& object : prediction.objects) {
    const auto& sceneObject = scene.objects[object.objectIndex];
    nlohmann::ordered_json entry;
    entry["name"] = sceneObject.name;
    entry["pressure"] = toString(object.pressure);
    entry["initial_pose"] = poseJson(sceneObject.X_WO);
    entry["final_pose"] = poseJson(object.trajectory_W.back().X_H0O);
    entry["moved"] = object.result.moved;
    entry["graspable_at"] = object.result.graspableTravel ? nlohmann::ordered_json(*object.result.graspableTravel)
                                                         : nlohmann::ordered_json(nullptr);
    auto& trajectory = entry["trajectory"] = nlohmann::ordered_json::array();
    for (const auto& sample : object.trajectory_W) {
      trajectory.push_back({sample.travel, sample.X_H0O.x(), sample.X_H0O.y(),
                            cleanDegrees(sample.X_H0O.yawDegrees())});
    }
    objects.push_back(std::move(entry));
  }
  out["graspable_at"] = prediction.targetGraspableAt ? nlohmann::ordered_json(*prediction.targetGraspableAt)
                                                     : nlohmann::ordered_json(nullptr);
  auto& collisions = out["collisions"] = nlohmann::ordered_json::array();
  for (const auto& c : prediction.collisions) {
    collisions.push_back({{"object", c.a},
                          {"other", c.b},
                          {"pressure", toString(c.pressure)},
                          {"hand_travel", c.travel}});
  }
  return out.dump(indent) + "\n";
}

}  // namespace clutterplan
