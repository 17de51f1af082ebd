#include "clutterplan/io/check_json.hpp"

#include <cmath>
#include <set>
#include <utility>

#include "io/check_json_value.hpp"

namespace clutterplan {
namespace detail {
namespace {

using Json = nlohmann::ordered_json;

// Degrees rounded to 1e-9 so that 30 prints as 30, not 29.999999999999996.
double cleanDegrees(double degrees) { return std::round(degrees * 1e9) / 1e9; }
Json poseJson(const Pose2& X) { return {X.x(), X.y(), cleanDegrees(X.yawDegrees())}; }

Json contactPairs(const std::vector<ReplayContact>& contacts) {
  Json out = Json::array();
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& c : contacts) {
    if (seen.insert({c.a, c.b}).second) out.push_back({c.a, c.b});
  }
  return out;
}

Json objectJson(const ObjectCheck& o, PressureDistribution pressure) {
  return {{"name", o.name},
          {"pressure", toString(pressure)},
          {"predicted_final", poseJson(o.predictedFinal)},
          {"simulated_final", poseJson(o.simulatedFinal)},
          {"position_error", o.positionError},
          {"yaw_error_deg", cleanDegrees(o.yawErrorDeg)},
          {"yaw_checked", o.yawChecked},
          {"predicted_moved", o.predictedMoved},
          {"simulated_moved", o.simulatedMoved}};
}

}  // namespace

nlohmann::ordered_json poseJsonValue(const Pose2& X_WO) { return poseJson(X_WO); }

nlohmann::ordered_json checkJsonValue(const GraspCheck& check) {
  Json out;
  out["engine"] = check.engine;
  out["target_grasped"] = check.targetGrasped();
  out["agrees"] = check.agrees();
  out["tolerance"] = {{"position", check.tolerance.position}, {"yaw_deg", check.tolerance.yawDeg}};
  std::vector<ReplayContact> all;
  Json objects = Json::array();
  Json pressures = Json::array();
  for (const auto& p : check.pressures) {
    all.insert(all.end(), p.contacts.begin(), p.contacts.end());
    Json block;
    block["engine"] = check.engine;
    block["pressure"] = p.mixed() ? "mixed" : toString(p.pressure);
    Json perObject = Json::object();
    for (const auto& o : p.objects) perObject[o.name] = toString(o.pressure);
    block["object_pressures"] = std::move(perObject);
    block["target_grasped"] = p.targetGrasped;
    block["agrees"] = p.agrees;
    block["contacts"] = contactPairs(p.contacts);
    Json firstTouch = Json::array();
    for (const auto& c : p.contacts) {
      firstTouch.push_back({{"object", c.a},
                            {"other", c.b},
                            {"hand_travel", c.travel},
                            {"while_closing", c.whileClosing}});
    }
    block["first_touch"] = std::move(firstTouch);
    Json blockObjects = Json::array();
    for (const auto& o : p.objects) {
      blockObjects.push_back(objectJson(o, o.pressure));
      objects.push_back(objectJson(o, o.pressure));
    }
    block["objects"] = std::move(blockObjects);
    block["disagreements"] = p.disagreements;
    block["steps"] = p.steps;
    pressures.push_back(std::move(block));
  }
  out["contacts"] = contactPairs(all);
  out["objects"] = std::move(objects);
  out["pressures"] = std::move(pressures);
  return out;
}

}  // namespace detail

namespace {

// A standalone report: its schema version first, then the check.
nlohmann::ordered_json checkDocument(const GraspCheck& check) {
  nlohmann::ordered_json out;
  out["schema_version"] = kCheckJsonSchemaVersion;
  out.update(detail::checkJsonValue(check));
  return out;
}

}  // namespace

std::string graspCheckToJson(const GraspCheck& check, int indent) {
  return checkDocument(check).dump(indent) + "\n";
}

std::string graspCheckToJson(const GraspCheck& check, const PerturbationCheck& perturbed,
                             int indent) {
  using Json = nlohmann::ordered_json;
  Json out = checkDocument(check);
  Json block;
  block["draws"] = perturbed.options.draws;
  block["seed"] = perturbed.options.seed;
  block["succeeded"] = perturbed.succeeded();
  Json replays = Json::array();
  for (const auto& r : perturbed.replays) {
    Json entry;
    entry["success"] = r.success;
    entry["failure"] = r.failure;
    entry["redraws"] = r.redraws;
    Json poses = Json::array();
    for (const auto& X : r.X_WO) poses.push_back(detail::poseJsonValue(X));
    entry["poses"] = std::move(poses);
    Json pressures = Json::array();
    for (auto p : r.pressures) pressures.push_back(toString(p));
    entry["pressures"] = std::move(pressures);
    replays.push_back(std::move(entry));
  }
  block["replays"] = std::move(replays);
  out["perturbed"] = std::move(block);
  return out.dump(indent) + "\n";
}

}  // namespace clutterplan
