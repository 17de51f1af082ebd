#include "clutterplan/task/task_plan_file.hpp"

#include <fmt/format.h>

#include <array>
#include <utility>

#include "clutterplan/io/scene_writer.hpp"
#include "io/plan_yaml.hpp"
#include "io/scene_reader.hpp"

namespace clutterplan {
namespace {

using detail::MappingReader;
using detail::YamlContext;
using detail::yamlNumber;
using detail::yamlPose;

constexpr std::array<std::pair<HandCommand::Kind, const char*>, 8> kCommandNames{{
    {HandCommand::Kind::kMove, "move"},
    {HandCommand::Kind::kPush, "push"},
    {HandCommand::Kind::kClose, "close"},
    {HandCommand::Kind::kLift, "lift"},
    {HandCommand::Kind::kMoveAbove, "move_above"},
    {HandCommand::Kind::kPlace, "place"},
    {HandCommand::Kind::kOpen, "open"},
    {HandCommand::Kind::kLower, "lower"},
}};

bool takesPose(HandCommand::Kind kind) {
  return kind == HandCommand::Kind::kMove || kind == HandCommand::Kind::kPush ||
         kind == HandCommand::Kind::kMoveAbove;
}

std::string poseList(const std::vector<Pose2>& poses) {
  std::string out = "[";
  for (std::size_t i = 0; i < poses.size(); ++i) out += (i ? ", " : "") + yamlPose(poses[i]);
  return out + "]";
}

// Reads a list of poses ([[x, y, yaw_deg], ...]).
bool readPoses(YamlContext& context, const YAML::Node& node, const std::string& path,
               std::vector<Pose2>& out) {
  bool ok = true;
  ok = detail::readSequence(context, node, path,
                            [&](const YAML::Node& item, const std::string& at) {
                              auto pose = detail::readPose(context, item, at);
                              ok = ok && pose.has_value();
                              if (pose) out.push_back(*pose);
                            }) &&
       ok;
  return ok;
}

// The fields of one step, read into `step`; `scene` names the objects (null when it did not load).
bool readStep(YamlContext& context, const YAML::Node& node, const std::string& path,
              const Scene* scene, TaskStep& step) {
  MappingReader reader(context, node, path);
  if (!reader.isMapping()) return false;
  bool ok = true;
  PlannedAction& a = step.action;
  if (auto v = reader.required("primitive", "primitive name")) {
    auto text = detail::readString(context, *v, reader.childPath("primitive"));
    ok = ok && text.has_value();
    a.primitive = text.value_or("");
  }
  if (auto v = reader.required("object", "the name of the object the step acts on")) {
    auto name = detail::readString(context, *v, reader.childPath("object"));
    ok = ok && name.has_value();
    if (name && scene) {
      if (const SceneObject* o = scene->findObject(*name)) {
        a.candidate.object = static_cast<std::size_t>(o - scene->objects.data());
      } else {
        context.error(*v, reader.childPath("object"),
                      fmt::format("no object '{}' in the scene", *name));
        ok = false;
      }
    }
  }
  auto number = [&](const char* key, double& out, bool required) {
    auto v = required ? reader.required(key, "a number") : reader.optional(key);
    if (!v) {
      ok = ok && !required;
      return;
    }
    auto value = detail::readNumber(context, *v, reader.childPath(key));
    ok = ok && value.has_value();
    out = value.value_or(0.0);
  };
  auto pose = [&](const char* key, bool required) -> std::optional<Pose2> {
    auto v = required ? reader.required(key, "[x, y, yaw_deg]") : reader.optional(key);
    if (!v) {
      ok = ok && !required;
      return std::nullopt;
    }
    auto value = detail::readPose(context, *v, reader.childPath(key));
    ok = ok && value.has_value();
    return value;
  };
  auto poses = [&](const char* key, std::vector<Pose2>& out, bool required) {
    auto v = required ? reader.required(key, "a list of [x, y, yaw_deg]") : reader.optional(key);
    if (!v) {
      ok = ok && !required;
      return;
    }
    ok = readPoses(context, *v, reader.childPath(key), out) && ok;
  };
  number("approach_deg", a.candidate.approachDeg, true);
  number("lateral_offset", a.candidate.lateralOffset, true);
  number("back_off", a.candidate.backOff, false);
  poses("transit", step.transit, true);
  if (auto start = pose("start_pose", true)) a.X_WH_start = *start;
  number("push_distance", a.pushDistance, true);
  number("back_out", step.backOut, false);
  a.X_WH_place = pose("place_hand_pose", false);
  poses("carry", step.carry, false);
  if (auto v = reader.optional("predicted")) {
    ok = detail::readPredictedOutcomes(context, *v, reader.childPath("predicted"), scene,
                                       a.predicted) &&
         ok;
  }
  reader.finish();
  if (ok && !step.carry.empty() && !a.X_WH_place) {
    context.error(node, path, "a step with `carry` sets an object down: give `place_hand_pose`");
    ok = false;
  }
  return ok;
}

bool readCommand(YamlContext& context, const YAML::Node& node, const std::string& path,
                 HandCommand& out) {
  MappingReader reader(context, node, path);
  if (!reader.isMapping()) return false;
  bool ok = true;
  if (auto v =
          reader.required("command", "move, push, close, lift, move_above, place, open or lower")) {
    auto text = detail::readString(context, *v, reader.childPath("command"));
    auto kind = text ? handCommandFromString(*text) : std::nullopt;
    if (!kind) {
      if (text) {
        context.error(*v, reader.childPath("command"),
                      fmt::format("unknown command '{}'; expected move, push, close, lift, "
                                  "move_above, place, open or lower",
                                  *text));
      }
      ok = false;
    } else {
      out.kind = *kind;
    }
  } else {
    ok = false;
  }
  if (ok && takesPose(out.kind)) {
    if (auto v = reader.required("pose", "[x, y, yaw_deg]")) {
      out.X_WH = detail::readPose(context, *v, reader.childPath("pose"));
      ok = ok && out.X_WH.has_value();
    } else {
      ok = false;
    }
  }
  reader.finish();
  return ok;
}

}  // namespace

const char* toString(HandCommand::Kind kind) {
  for (const auto& [k, name] : kCommandNames) {
    if (k == kind) return name;
  }
  return "?";
}

std::optional<HandCommand::Kind> handCommandFromString(const std::string& text) {
  for (const auto& [k, name] : kCommandNames) {
    if (text == name) return k;
  }
  return std::nullopt;
}

std::vector<HandCommand> handTrajectory(const TaskPlan& plan) {
  using Kind = HandCommand::Kind;
  std::vector<HandCommand> out;
  for (std::size_t s = 0; s < plan.steps.size(); ++s) {
    const TaskStep& step = plan.steps[s];
    const bool last = s + 1 == plan.steps.size();
    // The first step's transit starts where the hand rests; the others' where the last left it.
    for (std::size_t w = s == 0 ? 0 : 1; w < step.transit.size(); ++w) {
      out.push_back({Kind::kMove, step.transit[w]});
    }
    out.push_back({Kind::kPush, step.action.X_WH_end()});
    if (last) {
      out.push_back({Kind::kClose, std::nullopt});
      out.push_back({Kind::kLift, std::nullopt});
    } else if (!step.carry.empty()) {
      out.push_back({Kind::kClose, std::nullopt});
      out.push_back({Kind::kLift, std::nullopt});
      out.push_back({Kind::kMoveAbove, step.carry.front()});
      out.push_back({Kind::kPlace, std::nullopt});
      out.push_back({Kind::kOpen, std::nullopt});
      out.push_back({Kind::kLift, std::nullopt});
      for (std::size_t w = 1; w < step.carry.size(); ++w) {
        out.push_back({Kind::kMoveAbove, step.carry[w]});
      }
      out.push_back({Kind::kLower, std::nullopt});
    } else if (step.backOut > 0.0) {
      out.push_back({Kind::kMove, step.X_WH_after()});
    }
  }
  return out;
}

std::string taskPlanFileToYaml(const Scene& scene, const TaskPlan& plan) {
  std::string out =
      "# A task plan written by `clutterplan plan --task --out`: the scene, then the plan's "
      "steps\n# and the hand's trajectory. Poses [x, y, yaw_deg] in the world frame, metres.\n";
  out += sceneToYaml(scene);
  out += "task_plan:\n";
  out += fmt::format("  version: {}\n", kTaskPlanFileVersion);
  out += fmt::format("  hand_travel: {}\n", yamlNumber(plan.handTravel));
  out += "  steps:\n";
  for (const auto& step : plan.steps) {
    const PlannedAction& a = step.action;
    out += fmt::format("    - primitive: {}\n", a.primitive);
    out += fmt::format("      object: {}\n", scene.objects[a.candidate.object].name);
    out += fmt::format("      approach_deg: {}\n", yamlNumber(a.candidate.approachDeg));
    out += fmt::format("      lateral_offset: {}\n", yamlNumber(a.candidate.lateralOffset));
    out += fmt::format("      back_off: {}\n", yamlNumber(a.candidate.backOff));
    out += fmt::format("      transit: {}\n", poseList(step.transit));
    out += fmt::format("      start_pose: {}\n", yamlPose(a.X_WH_start));
    out += fmt::format("      push_distance: {}\n", yamlNumber(a.pushDistance));
    out += fmt::format("      back_out: {}\n", yamlNumber(step.backOut));
    if (a.X_WH_place) {
      out += fmt::format("      place_hand_pose: {}\n", yamlPose(*a.X_WH_place));
      out += fmt::format("      carry: {}\n", poseList(step.carry));
    }
    out += "      predicted:\n";
    out += detail::yamlPredicted(a.predicted, "        ");
  }
  out += "  trajectory:\n";
  for (const HandCommand& c : handTrajectory(plan)) {
    out += c.X_WH ? fmt::format("    - {{command: {}, pose: {}}}\n", toString(c.kind),
                                yamlPose(*c.X_WH))
                  : fmt::format("    - {{command: {}}}\n", toString(c.kind));
  }
  return out;
}

TaskPlanFileLoadResult loadTaskPlanFileString(const std::string& yaml,
                                              const std::string& displayName) {
  TaskPlanFileLoadResult result;
  std::optional<Scene> scene;
  TaskPlanFile file;
  bool ok = false;
  detail::readSceneDocument(
      yaml, displayName, "task_plan", result.diagnostics,
      [&](YamlContext& context, MappingReader& root, std::optional<Scene>& read) {
        scene = std::move(read);
        ok = scene.has_value();
        auto node =
            root.required("task_plan", "the task plan written by `clutterplan plan --task --out`");
        if (!node) {
          ok = false;
          return;
        }
        MappingReader plan(context, *node, "task_plan");
        if (!plan.isMapping()) {
          ok = false;
          return;
        }
        if (auto v = plan.required("version", fmt::format("{}", kTaskPlanFileVersion))) {
          ok =
              detail::readFileVersion(context, *v, "task_plan.version", kTaskPlanFileVersion) && ok;
        } else {
          ok = false;
        }
        if (auto v = plan.optional("hand_travel")) {
          auto travel = detail::readNumber(context, *v, "task_plan.hand_travel");
          ok = ok && travel.has_value();
          file.plan.handTravel = travel.value_or(0.0);
        }
        if (auto v = plan.required("steps", "a list of steps")) {
          ok = detail::readSequence(
                   context, *v, "task_plan.steps",
                   [&](const YAML::Node& item, const std::string& at) {
                     TaskStep step;
                     ok = readStep(context, item, at, scene ? &*scene : nullptr, step) && ok;
                     file.plan.steps.push_back(std::move(step));
                   }) &&
               ok;
          if (ok && file.plan.steps.empty()) {
            context.error(*v, "task_plan.steps", "a task plan has at least one step");
            ok = false;
          }
        } else {
          ok = false;
        }
        if (auto v = plan.optional("trajectory")) {
          ok = detail::readSequence(context, *v, "task_plan.trajectory",
                                    [&](const YAML::Node& item, const std::string& at) {
                                      HandCommand c;
                                      ok = readCommand(context, item, at, c) && ok;
                                      file.trajectory.push_back(c);
                                    }) &&
               ok;
        }
        plan.finish();
      });
  if (ok && !result.diagnostics.hasErrors()) {
    file.scene = std::move(*scene);
    result.file = std::move(file);
  }
  return result;
}

TaskPlanFileLoadResult loadTaskPlanFile(const std::filesystem::path& file) {
  return detail::loadFromFile<TaskPlanFileLoadResult>(file, loadTaskPlanFileString);
}

bool isTaskPlanFile(const std::filesystem::path& file) {
  Diagnostics ignored;
  YamlContext context(file.string(), ignored);
  const auto text = detail::readFileText(context, file);
  if (!text) return false;
  const auto root = detail::parseYaml(context, *text);
  return root && root->IsMap() && (*root)["task_plan"].IsDefined();
}

}  // namespace clutterplan
