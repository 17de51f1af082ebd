#include "clutterplan/task/plan_scene.hpp"

#include <fmt/format.h>

#include "clutterplan/core/error.hpp"
#include "clutterplan/io/primitive_parameters.hpp"
#include "clutterplan/task/task_check.hpp"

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

// The primitive `name`, set up with the scene's planner.params values; nullptr after adding the
// diagnostics that say why not.
std::shared_ptr<ActionPrimitive> setUpPrimitive(const Scene& scene, const std::string& sceneFile,
                                                const PluginRegistry& registry,
                                                const std::string& name, ScenePlan& out) {
  std::shared_ptr<ActionPrimitive> primitive;
  try {
    primitive = registry.createPrimitive(name);
  } catch (const PluginError& e) {
    addError(out, e.what());
    return nullptr;
  }
  auto parameters =
      resolvePrimitiveParameters(scene, name, primitive->parameters(), out.diagnostics);
  if (!parameters) return nullptr;
  try {
    primitive->setup(std::move(*parameters));
  } catch (const InvalidArgument& e) {  // values valid one by one that do not fit together
    out.diagnostics.add(aboutParameters(Severity::kError, scene, sceneFile, name, e.what()));
    return nullptr;
  }
  return primitive;
}

// Whether the checker the request names (if any) is loaded: a usage error when not, as it came
// from the command line.
bool checkerKnown(const PluginRegistry& registry, const std::string& name, ScenePlan& out) {
  if (name.empty() || registry.find(kCheckerKind, name)) return true;
  try {
    registry.createChecker(name);  // the registry's message: what is available
  } catch (const PluginError& e) {
    addError(out, e.what());
  }
  out.error = ScenePlanError::kUnknownChecker;
  return false;
}

struct CheckerSetUp {
  std::shared_ptr<PlanChecker> checker;
  ParameterSet parameters;
};

// The checker `name` (known) with the scene's planner.params values for it; nullopt after adding
// the diagnostics that say why not.
std::optional<CheckerSetUp> setUpChecker(const Scene& scene, const PluginRegistry& registry,
                                         const std::string& name, ScenePlan& out) {
  CheckerSetUp setUp;
  try {
    setUp.checker = registry.createChecker(name);
  } catch (const PluginError& e) {
    addError(out, e.what());
    return std::nullopt;
  }
  auto parameters =
      resolvePrimitiveParameters(scene, name, setUp.checker->parameters(), out.diagnostics);
  if (!parameters) return std::nullopt;
  setUp.parameters = std::move(*parameters);
  return setUp;
}

// An error about a value of the scene at `where` (the scene file, unlocated, when unknown).
Diagnostic errorAt(const SourceLocation& where, const std::string& sceneFile, std::string path,
                   std::string message) {
  Diagnostic out{Severity::kError, sceneFile, 0, 0, std::move(path), std::move(message)};
  if (where.line != 0) {
    if (!where.file.empty()) out.file = where.file;
    out.line = where.line;
    out.column = where.column;
  }
  return out;
}

// The task planner over the scene's planner.task.primitives.
ScenePlan planTaskScene(const Scene& scene, const std::string& sceneFile,
                        const PluginRegistry& registry, const ScenePlanRequest& request) {
  ScenePlan out;
  if (!checkerKnown(registry, request.checker, out)) return out;
  const TaskSettings& settings = scene.planner.task;
  std::vector<std::shared_ptr<const ActionPrimitive>> primitives;
  bool grasps = false;
  for (std::size_t i = 0; i < settings.primitives.size(); ++i) {
    const std::string& name = settings.primitives[i];
    if (!registry.find(kPrimitiveKind, name)) {  // the registry's message, where the name is
      try {
        registry.createPrimitive(name);
      } catch (const PluginError& e) {
        const SourceLocation where =
            i < settings.primitiveAt.size() ? settings.primitiveAt[i] : SourceLocation{};
        out.diagnostics.add(
            errorAt(where, sceneFile, fmt::format("planner.task.primitives[{}]", i), e.what()));
      }
      continue;
    }
    auto primitive = setUpPrimitive(scene, sceneFile, registry, name, out);
    if (!primitive) continue;
    grasps = grasps || primitive->capabilities().graspsTarget;
    primitives.push_back(std::move(primitive));
  }
  std::optional<CheckerSetUp> checker;
  if (!request.checker.empty()) checker = setUpChecker(scene, registry, request.checker, out);
  if (primitives.size() != settings.primitives.size() || (!request.checker.empty() && !checker)) {
    out.error = ScenePlanError::kInvalidInput;
    return out;
  }
  if (!grasps) {
    out.diagnostics.add(errorAt(settings.primitivesAt, sceneFile, "planner.task.primitives",
                                "none of the primitives ends with the target grasped, and a task "
                                "plan must; add a grasp primitive such as clutter_grasp"));
    out.error = ScenePlanError::kInvalidInput;
    return out;
  }
  warnUnclaimedParameters(scene, sceneFile, registry, out.diagnostics);
  TaskRequest task = taskRequestFor(scene);
  task.maxActions = request.task->maxActions.value_or(task.maxActions);
  task.timeBudgetS = request.task->timeBudgetS.value_or(task.timeBudgetS);
  task.nodeBudget = request.task->nodeBudget;
  task.threads = request.threads;
  task.seed = request.seed.value_or(task.seed);
  task.stop = request.stop;
  out.task = planTask(scene, primitives, request.pushModel(scene), task);
  if (checker && out.task->plan) {
    out.taskCheck = checkTaskPlan(*checker->checker, checker->parameters, scene, *out.task->plan,
                                  request.tolerance);
  }
  return out;
}

}  // namespace

ScenePlan planScene(const Scene& scene, const std::string& sceneFile,
                    const PluginRegistry& registry, const ScenePlanRequest& request) {
  if (!request.pushModel) throw InvalidArgument("planScene needs a push model");
  if (request.task) return planTaskScene(scene, sceneFile, registry, request);
  ScenePlan out;
  const std::string name = request.primitive.empty() ? scene.planner.primitive : request.primitive;
  const PluginDescriptor* found = registry.find(kPrimitiveKind, name);
  if (!found) {
    setUpPrimitive(scene, sceneFile, registry, name, out);  // the registry's message
    // Named by the request, it is a usage error; named by the scene, the scene is wrong.
    out.error = request.primitive.empty() ? ScenePlanError::kInvalidInput
                                          : ScenePlanError::kUnknownPrimitive;
    return out;
  }
  if (!found->capabilities.graspsTarget) {
    addError(out, fmt::format("primitive '{}' does not end with the target grasped, and a plan "
                              "of one action must; choose a grasp primitive",
                              name));
    out.error = ScenePlanError::kInvalidInput;
    return out;
  }
  if (!checkerKnown(registry, request.checker, out)) return out;
  const auto primitive = setUpPrimitive(scene, sceneFile, registry, name, out);
  std::optional<CheckerSetUp> checker;
  if (!request.checker.empty()) checker = setUpChecker(scene, registry, request.checker, out);
  if (!primitive || (!request.checker.empty() && !checker)) {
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
    out.check = checkGrasp(*checker->checker, checker->parameters, scene,
                           out.result->plan()->action, request.tolerance);
  }
  return out;
}

}  // namespace clutterplan
