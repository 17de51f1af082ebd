#include "clutterplan/task/plan_scene.hpp"

#include <fmt/format.h>

#include "clutterplan/core/error.hpp"
#include "clutterplan/io/primitive_parameters.hpp"

namespace clutterplan {
namespace {

// A plugin the request or the scene names is not available: the registry's message says which are.
void addError(ScenePlan& plan, std::string message) {
  plan.diagnostics.add({Severity::kError, "", 0, 0, "", std::move(message)});
}

// A diagnostic about planner.params.<owner>, at the first value the scene wrote there (the scene
// file, unlocated, when it wrote none).
Diagnostic aboutParameters(Severity severity, const Scene& scene, const std::string& sceneFile,
                           const std::string& owner, std::string message) {
  Diagnostic out{severity, sceneFile, 0, 0, "planner.params." + owner, std::move(message)};
  const auto it = scene.planner.params.find(owner);
  if (it != scene.planner.params.end() && !it->second.empty()) {
    const RawParameter& first = it->second.begin()->second;
    out.file = first.file.empty() ? sceneFile : first.file;
    out.line = first.line;
    out.column = first.column;
  }
  return out;
}

// Values under planner.params for a plugin that is not loaded are not checked by anyone: say so,
// where they were written.
void warnUnclaimedParameters(const Scene& scene, const std::string& sceneFile,
                             const PluginRegistry& registry, Diagnostics& diagnostics) {
  for (const auto& entry : scene.planner.params) {
    const std::string& owner = entry.first;
    if (registry.find(kPrimitiveKind, owner) || registry.find(kCheckerKind, owner)) continue;
    diagnostics.add(aboutParameters(
        Severity::kWarning, scene, sceneFile, owner,
        fmt::format("no primitive or checker '{}' is loaded; its values are not checked", owner)));
  }
}

}  // namespace

ScenePlan planScene(const Scene& scene, const std::string& sceneFile,
                    const PluginRegistry& registry, const ScenePlanRequest& request) {
  if (!request.pushModel) throw InvalidArgument("planScene needs a push model");
  ScenePlan out;
  const std::string name = request.primitive.empty() ? scene.planner.primitive : request.primitive;
  std::shared_ptr<ActionPrimitive> primitive;
  try {
    primitive = registry.createPrimitive(name);
  } catch (const PluginError& e) {
    addError(out, e.what());
    out.error = ScenePlanError::kInvalidInput;
    return out;
  }
  if (!primitive->capabilities().graspsTarget) {
    addError(out, fmt::format("primitive '{}' does not end with the target grasped, and a plan "
                              "of one action must; choose a grasp primitive",
                              name));
    out.error = ScenePlanError::kInvalidInput;
    return out;
  }
  auto parameters =
      resolvePrimitiveParameters(scene, name, primitive->parameters(), out.diagnostics);
  if (!parameters) {
    out.error = ScenePlanError::kInvalidInput;
    return out;
  }
  std::shared_ptr<PlanChecker> checker;
  std::optional<ParameterSet> checkerParameters;
  if (!request.checker.empty()) {
    if (!registry.find(kCheckerKind, request.checker)) {
      try {
        registry.createChecker(request.checker);  // the registry's message: what is available
      } catch (const PluginError& e) {
        addError(out, e.what());
      }
      out.error = ScenePlanError::kUnknownChecker;
      return out;
    }
    try {
      checker = registry.createChecker(request.checker);
    } catch (const PluginError& e) {
      addError(out, e.what());
      out.error = ScenePlanError::kInvalidInput;
      return out;
    }
    checkerParameters =
        resolvePrimitiveParameters(scene, request.checker, checker->parameters(), out.diagnostics);
  }
  if (checker && !checkerParameters) {
    out.error = ScenePlanError::kInvalidInput;
    return out;
  }
  try {
    primitive->setup(std::move(*parameters));
  } catch (const InvalidArgument& e) {  // values valid one by one that do not fit together
    out.diagnostics.add(aboutParameters(Severity::kError, scene, sceneFile, name, e.what()));
    out.error = ScenePlanError::kInvalidInput;
    return out;
  }
  warnUnclaimedParameters(scene, sceneFile, registry, out.diagnostics);

  const PlanningContext context(scene, request.pushModel(scene));
  PlanRequest plan;
  plan.evaluateAll = request.evaluateAll;
  plan.threads = request.threads;
  plan.seed = request.seed.value_or(scene.planner.seed);
  plan.stop = request.stop;
  out.result = runPlanner(*primitive, context, plan);
  if (checker && out.result->plan()) {
    out.check = checkGrasp(*checker, *checkerParameters, scene, out.result->plan()->action,
                           request.tolerance);
  }
  return out;
}

}  // namespace clutterplan
