#include "clutterplan/task/task_json.hpp"
#include "clutterplan/task/task_plan_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace clutterplan {
namespace {

using Json = nlohmann::ordered_json;

// Degrees rounded to 1e-9 so that a yaw written as 30 reads back as 30 (as plan_output does).
Json poseJson(const Pose2& X) { return {X.x(), X.y(), std::round(X.yawDegrees() * 1e9) / 1e9}; }

Json stepJson(const Scene& scene, const TaskStep& step) {
  const PlannedAction& a = step.action;
  Json out = {{"primitive", a.primitive},
              {"object", scene.objects[a.candidate.object].name},
              {"approach_deg", a.candidate.approachDeg},
              {"lateral_offset", a.candidate.lateralOffset}};
  auto& transit = out["transit"] = Json::array();
  for (const Pose2& X : step.transit) transit.push_back(poseJson(X));
  out["start_pose"] = poseJson(a.X_WH_start);
  out["push_distance"] = a.pushDistance;
  out["back_out"] = step.backOut;
  if (a.X_WH_place) {  // the object lifted, where it is set down (nominal), and the hand's way
    for (const auto& o : a.predicted) {
      if (o.name != scene.objects[a.candidate.object].name) continue;
      out["place_pose"] = poseJson(a.placedPose(o.final));
      break;
    }
    out["place_hand_pose"] = poseJson(*a.X_WH_place);
    auto& carry = out["carry"] = Json::array();
    for (const Pose2& X : step.carry) carry.push_back(poseJson(X));
  }
  auto& moved = out["moves"] = Json::array();
  for (const auto& o : a.predicted) {
    if (!o.moved) continue;
    moved.push_back({{"name", o.name},
                     {"pressure", toString(o.pressure)},
                     {"initial_pose", poseJson(o.initial)},
                     {"final_pose", poseJson(o.final)}});
  }
  return out;
}

Json stepsJson(const Scene& scene, const std::vector<TaskStep>& steps) {
  Json out = Json::array();
  for (const auto& step : steps) out.push_back(stepJson(scene, step));
  return out;
}

Json countsJson(const std::map<std::string, int>& counts) {
  Json out = Json::object();
  for (const auto& [code, n] : counts) out[code] = n;
  return out;
}

Json explanationJson(const Scene& scene, const TaskExplanation& e) {
  Json out = {{"summary", e.summary},
              {"grasp_candidates", e.graspCandidates},
              {"grasp_rejections", countsJson(e.graspRejections)}};
  auto& blockers = out["blockers"] = Json::array();
  for (const auto& b : e.blockers) {
    Json tried = Json::object();
    for (const auto& [primitive, t] : b.tried) {
      tried[primitive] = {{"evaluated", t.evaluated},
                          {"feasible", t.feasible},
                          {"no_transit", t.noTransit},
                          {"rejections", countsJson(t.rejections)},
                          {"example", t.example}};
    }
    blockers.push_back({{"object", scene.objects[b.object].name},
                        {"grasps_blocked", b.graspsBlocked},
                        {"tried", std::move(tried)}});
  }
  out["best_partial"] = stepsJson(scene, e.bestPartial);
  out["best_partial_grasps_blocked"] = e.bestPartialBlocked;
  return out;
}

}  // namespace

std::vector<FinalPose> finalPoses(const Scene& scene, const SceneState& state) {
  const SceneState initial = SceneState::initial(scene);
  std::vector<FinalPose> out;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    for (PressureDistribution p : scene.physics.pressure) {
      const auto k = state.nominalSample(i, p);
      if (!k) continue;
      const Pose2& X = state.objects[i][*k].X_WO;
      const Pose2& X0 = initial.objects[i][0].X_WO;
      // The yaw difference wrapped: π and −π are one orientation, not a turn.
      const bool moved = (X.translation() - X0.translation()).norm() > 1e-9 ||
                         std::abs(wrapAngle(X.yaw() - X0.yaw())) > 1e-9;
      out.push_back({scene.objects[i].name, p, X, moved});
    }
  }
  return out;
}

namespace {

Json checkJson(const TaskPlanCheck& check) {
  Json out = {{"engine", check.engine},
              {"agrees", check.agrees()},
              {"position_tolerance", check.tolerance.position},
              {"yaw_tolerance_deg", check.tolerance.yawDeg}};
  auto& replays = out["replays"] = Json::array();
  for (const auto& r : check.replays) {
    Json pressures = Json::array();
    for (auto p : r.objectPressures) pressures.push_back(toString(p));
    replays.push_back({{"object_pressures", std::move(pressures)},
                       {"agrees", r.agrees},
                       {"target_grasped", r.targetGrasped},
                       {"disagreements", r.disagreements}});
  }
  return out;
}

}  // namespace

std::string taskPlanCheckToJson(const TaskPlanCheck& check, int indent) {
  Json out;
  out["schema_version"] = kTaskCheckJsonSchemaVersion;
  out["mode"] = "task";
  const Json fields = checkJson(check);
  for (const auto& [key, value] : fields.items()) out[key] = value;
  return out.dump(indent) + "\n";
}

std::string taskResultToJson(const Scene& scene, const TaskResult& result,
                             const TaskPlanCheck* check, int indent) {
  Json out;
  out["schema_version"] = kTaskJsonSchemaVersion;
  out["status"] = result.plan ? "found" : "none";
  out["mode"] = "task";
  out["scene"] = scene.name;
  out["uncertainty_samples"] = scene.planner.uncertaintySamples;
  if (result.plan) {
    out["steps"] = stepsJson(scene, result.plan->steps);
    out["actions"] = result.plan->steps.size();
    out["hand_travel"] = result.plan->handTravel;
    auto& trajectory = out["trajectory"] = Json::array();
    for (const HandCommand& c : handTrajectory(*result.plan)) {
      trajectory.push_back(c.X_WH ? Json{{"command", toString(c.kind)}, {"pose", poseJson(*c.X_WH)}}
                                  : Json{{"command", toString(c.kind)}});
    }
    auto& final = out["predicted_final"] = Json::array();
    for (const auto& f : finalPoses(scene, result.plan->predicted)) {
      final.push_back({{"name", f.name},
                       {"pressure", toString(f.pressure)},
                       {"final_pose", poseJson(f.X_WO)},
                       {"moved", f.moved}});
    }
  } else {  // the same keys, empty
    out["steps"] = Json::array();
    out["actions"] = 0;
    out["hand_travel"] = nullptr;
    out["trajectory"] = Json::array();
    out["predicted_final"] = Json::array();
  }
  out["planning_time_s"] = result.planningTimeS;
  out["time_to_first_plan_s"] = result.plan ? Json(result.timeToFirstPlanS) : Json(nullptr);
  out["nodes_expanded"] = result.nodesExpanded;
  out["evaluations"] = result.evaluations;
  out["terminated"] = result.terminated;
  const PredictionCounts& c = result.counts;
  out["predictions"] = {{"count", c.predictions},
                        {"engine_fallbacks", c.fallbacks},
                        {"fallback_share", c.fallbackShare()}};
  out["explanation"] = result.plan ? Json(nullptr) : explanationJson(scene, result.explanation);
  if (check != nullptr) out["check"] = checkJson(*check);
  return out.dump(indent) + "\n";
}

}  // namespace clutterplan
