#include "clutterplan/io/plan_output.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include "clutterplan/core/error.hpp"
#include "clutterplan/io/scene_writer.hpp"
#include "io/check_json_value.hpp"
#include "io/plan_yaml.hpp"
#include "io/scene_reader.hpp"

namespace clutterplan {
namespace {

using Json = nlohmann::ordered_json;

// Degrees rounded to 1e-9 so that a yaw written as 30 reads back as 30, not 29.999999999999996.
double cleanDegrees(double degrees) { return std::round(degrees * 1e9) / 1e9; }

Json poseJson(const Pose2& X) { return {X.x(), X.y(), cleanDegrees(X.yawDegrees())}; }

Json graspJson(const PlannedAction& grasp) {
  return {{"approach_deg", grasp.candidate.approachDeg},
          {"lateral_offset", grasp.candidate.lateralOffset},
          {"start_pose", poseJson(grasp.X_WH_start)},
          {"close_pose", poseJson(grasp.X_WH_end())},
          {"push_distance", grasp.pushDistance}};
}

Json predictedJson(const PlannedAction& grasp) {
  Json predicted = Json::array();
  for (const auto& o : grasp.predicted) {
    predicted.push_back({{"name", o.name},
                         {"pressure", toString(o.pressure)},
                         {"initial_pose", poseJson(o.initial)},
                         {"final_pose", poseJson(o.final)},
                         {"moved", o.moved}});
  }
  return predicted;
}

using detail::yamlNumber;
using detail::yamlPose;
using detail::yamlPredicted;

}  // namespace

std::string planResultToJson(const Scene& scene, const PlanResult& result,
                             const JsonOptions& options) {
  Json out;
  const ActionOutcome* plan = result.plan();
  out["schema_version"] = kPlanJsonSchemaVersion;
  out["status"] = plan ? "found" : "none";
  out["primitive"] = result.primitive;
  out["scene"] = scene.name;
  out["uncertainty_samples"] = scene.planner.uncertaintySamples;
  out["grasps_evaluated"] = result.evaluations.size();
  out["grasps_feasible"] = result.feasibleCount;
  out["candidates"] = result.candidates;
  out["time_to_first_s"] = plan ? Json(result.timeToFirstS) : Json(nullptr);
  out["time_per_evaluation_s"] = result.timePerEvaluationS;
  const PredictionCounts& counts = result.counts;
  out["predictions"] = {{"count", counts.predictions},
                        {"engine_fallbacks", counts.fallbacks},
                        {"fallback_share", counts.fallbackShare()},
                        {"bounded", counts.bounded},
                        {"refined", counts.refined}};
  auto& reasons = out["predictions"]["fallback_reasons"] = Json::object();
  for (const auto& [why, n] : counts.fallbackReasons) reasons[why] = n;
  out["grasp"] = plan ? graspJson(plan->action) : Json(nullptr);
  out["predicted"] = plan ? predictedJson(plan->action) : Json::array();
  auto& rejections = out["rejections"] = Json::object();
  for (const auto& [code, count] : result.rejections) rejections[code] = count;
  if (options.listCandidates) {
    // Every evaluated candidate; a feasible one carries its whole grasp and predictions, so a
    // program can execute any of them, not only the first.
    auto& list = out["evaluations"] = Json::array();
    for (const auto& e : result.evaluations) {
      Json entry = {{"approach_deg", e.action.candidate.approachDeg},
                    {"lateral_offset", e.action.candidate.lateralOffset},
                    {"feasible", e.feasible},
                    {"reason_code", e.reasonCode},
                    {"reason", e.reason}};
      entry["grasp"] = e.feasible ? graspJson(e.action) : Json(nullptr);
      entry["predicted"] = e.feasible ? predictedJson(e.action) : Json::array();
      list.push_back(std::move(entry));
    }
  }
  if (options.check != nullptr) out["check"] = detail::checkJsonValue(*options.check);
  return out.dump(options.indent) + "\n";
}

std::string planFileToYaml(const Scene& scene, const PlannedAction& grasp) {
  std::string out =
      "# A plan written by `clutterplan plan --out`: the scene, then the chosen grasp.\n";
  out += sceneToYaml(scene);
  out += "plan:\n";
  out += fmt::format("  version: {}\n", kPlanFileVersion);
  out += fmt::format("  primitive: {}\n", grasp.primitive);
  out += fmt::format("  approach_deg: {}\n", yamlNumber(grasp.candidate.approachDeg));
  out += fmt::format("  lateral_offset: {}\n", yamlNumber(grasp.candidate.lateralOffset));
  out += fmt::format("  start_pose: {}\n", yamlPose(grasp.X_WH_start));
  out += fmt::format("  push_distance: {}\n", yamlNumber(grasp.pushDistance));
  out += "  predicted:\n";
  out += yamlPredicted(grasp.predicted, "    ");
  return out;
}

PlanFileLoadResult loadPlanFileString(const std::string& yaml, const std::string& displayName) {
  PlanFileLoadResult result;
  std::optional<Scene> scene;
  PlannedAction grasp;
  bool ok = false;
  detail::readSceneDocument(
      yaml, displayName, "plan", result.diagnostics,
      [&](detail::YamlContext& context, detail::MappingReader& reader, std::optional<Scene>& read) {
        scene = std::move(read);
        ok = scene.has_value();
        if (auto node =
                reader.required("plan", "the planned grasp written by `clutterplan plan --out`")) {
          detail::MappingReader plan(context, *node, "plan");
          if (plan.isMapping()) {
            if (auto v = plan.optional("version")) {  // absent in files older than versions
              ok = detail::readFileVersion(context, *v, "plan.version", kPlanFileVersion) && ok;
            }
            if (auto v = plan.required("primitive", "primitive name")) {
              auto text = detail::readString(context, *v, "plan.primitive");
              ok = ok && text.has_value();
              grasp.primitive = text.value_or("");
            }
            auto numberField = [&](const char* key, double& out) {
              if (auto v = plan.required(key, "a number")) {
                auto value = detail::readNumber(context, *v, plan.childPath(key));
                ok = ok && value.has_value();
                out = value.value_or(0.0);
              } else {
                ok = false;
              }
            };
            numberField("approach_deg", grasp.candidate.approachDeg);
            numberField("lateral_offset", grasp.candidate.lateralOffset);
            numberField("push_distance", grasp.pushDistance);
            if (auto v = plan.required("start_pose", "[x, y, yaw_deg]")) {
              auto value = detail::readPose(context, *v, "plan.start_pose");
              ok = ok && value.has_value();
              if (value) grasp.X_WH_start = *value;
            }
            if (auto v = plan.optional("predicted")) {
              ok = detail::readPredictedOutcomes(context, *v, "plan.predicted",
                                                 scene ? &*scene : nullptr, grasp.predicted) &&
                   ok;
            }
            plan.finish();
          } else {
            ok = false;
          }
        }
      });
  if (ok && !result.diagnostics.hasErrors()) {
    grasp.candidate.object = scene->targetIndex();  // a loaded scene has one target
    result.file = PlanFile{std::move(*scene), std::move(grasp)};
  }
  return result;
}

PlanFileLoadResult loadPlanFile(const std::filesystem::path& file) {
  return detail::loadFromFile<PlanFileLoadResult>(file, loadPlanFileString);
}

}  // namespace clutterplan
