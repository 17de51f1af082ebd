#include "clutterplan/io/scene_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

#include "io/check_json_value.hpp"

namespace clutterplan {
namespace {

using Json = nlohmann::ordered_json;

Json shapeJson(const Shape& shape) {
  if (const Box* box = shape.asBox()) {
    return {{"type", "box"}, {"size", {box->size().x(), box->size().y()}}};
  }
  if (const Circle* circle = shape.asCircle()) {
    return {{"type", "circle"}, {"radius", circle->radius()}};
  }
  Json vertices = Json::array();
  for (const Vec2& v : shape.vertices()) vertices.push_back({v.x(), v.y()});
  return {{"type", "polygon"}, {"vertices", std::move(vertices)}};
}

Json uncertaintyJson(const std::optional<PoseUncertainty>& u) {
  if (!u) return nullptr;
  return {{"sigma_x", u->sigmaX},
          {"sigma_y", u->sigmaY},
          {"sigma_yaw_deg", std::round(u->sigmaYaw * 180.0 / M_PI * 1e9) / 1e9}};
}

}  // namespace

std::string sceneToJson(const Scene& scene, int indent) {
  Json out;
  out["schema_version"] = kSceneJsonSchemaVersion;
  out["name"] = scene.name;
  out["target"] = scene.target().name;
  out["hand"] = scene.hand.presetName();
  auto& objects = out["objects"] = Json::array();
  for (const SceneObject& o : scene.objects) {
    objects.push_back({{"name", o.name},
                       {"shape", shapeJson(o.replayShape())},
                       {"pose", detail::poseJsonValue(o.X_WO)},
                       {"target", o.target},
                       {"uncertainty", uncertaintyJson(o.uncertainty)},
                       {"friction", o.friction ? Json(*o.friction) : Json(nullptr)}});
  }
  auto& obstacles = out["obstacles"] = Json::array();
  for (const Obstacle& o : scene.obstacles) {
    obstacles.push_back({{"name", o.name},
                         {"shape", shapeJson(o.replayShape())},
                         {"pose", detail::poseJsonValue(o.X_WO)}});
  }
  out["planner"] = {{"primitive", scene.planner.primitive},
                    {"uncertainty_samples", scene.planner.uncertaintySamples},
                    {"seed", scene.planner.seed},
                    {"task_primitives", scene.planner.task.primitives}};
  return out.dump(indent) + "\n";
}

}  // namespace clutterplan
