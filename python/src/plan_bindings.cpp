// Planning and checking: one action or a task plan through planScene (as `clutterplan plan`),
// and the Box2D replay of a plan made here or read from a file (as `clutterplan check`).
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>
#include <thread>

#include "bindings.hpp"
#include "clutterplan/core/atomic_file.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/io/check_json.hpp"
#include "clutterplan/io/plan_output.hpp"
#include "clutterplan/io/primitive_parameters.hpp"
#include "clutterplan/planning/perturbation_check.hpp"
#include "clutterplan/task/plan_scene.hpp"
#include "clutterplan/task/task_json.hpp"
#include "clutterplan/task/task_plan_file.hpp"

namespace clutterplan::python {
namespace {

/// A plan to check or save: a single action's, or a task plan's, with its scene.
struct PlanHandle {
  std::shared_ptr<const Scene> scene;
  std::optional<PlannedAction> action;
  std::optional<TaskPlan> task;
};

struct CheckOptions {
  std::string checker = "box2d";
  CheckTolerance tolerance;
  int perturb = 0;
  std::uint64_t perturbSeed = 1;
  std::vector<std::string> pluginPath;
};

/// The outcome of a request the framework refused: (kind, diagnostics), kind "usage" for what
/// the caller named (a primitive or checker not loaded), "input" for what the scene got wrong.
py::tuple refused(const char* kind, const Diagnostics& diagnostics) {
  return py::make_tuple(py::none(), py::none(),
                        py::make_tuple(kind, diagnosticsToPython(diagnostics)));
}

py::tuple plan(const SceneHandle& handle, const std::string& primitive, bool task,
               std::optional<int> maxActions, std::optional<double> timeBudgetS, long nodeBudget,
               bool evaluateAll, int threads, std::optional<std::uint64_t> seed,
               const std::string& checker, double positionTolerance, double yawToleranceDeg,
               const std::string& cache, bool noCache, const std::vector<std::string>& pluginPath) {
  const Scene& scene = *handle.scene;
  const PluginRegistry& registry = registryFor(pluginPath);
  ScenePlanRequest request;
  request.primitive = primitive;
  if (task) request.task = TaskOverrides{maxActions, timeBudgetS, nodeBudget};
  request.evaluateAll = evaluateAll;
  // 0: every hardware thread, the app's default (the plan does not depend on it).
  request.threads =
      threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  request.seed = seed;
  request.pushModel = [cache, noCache](const Scene& s) { return pushModelFor(s, cache, noCache); };
  request.checker = checker;
  request.tolerance = {positionTolerance, yawToleranceDeg};
  const Interruption interruption;
  request.stop = interruption.condition();
  ScenePlan planned;
  {
    const py::gil_scoped_release release;
    planned = planScene(scene, handle.file, registry, request);
  }
  interruption.throwIfInterrupted();
  if (planned.error == ScenePlanError::kUnknownChecker ||
      planned.error == ScenePlanError::kUnknownPrimitive) {
    return refused("usage", planned.diagnostics);
  }
  if (planned.error != ScenePlanError::kNone) return refused("input", planned.diagnostics);
  PlanHandle out{handle.scene, std::nullopt, std::nullopt};
  std::string json;
  if (planned.task) {
    json =
        taskResultToJson(scene, *planned.task, planned.taskCheck ? &*planned.taskCheck : nullptr);
    out.task = planned.task->plan;
  } else {
    JsonOptions options;
    options.listCandidates = evaluateAll;
    options.check = planned.check ? &*planned.check : nullptr;
    json = planResultToJson(scene, *planned.result, options);
    if (const ActionOutcome* o = planned.plan()) out.action = o->action;
  }
  py::object plan = py::none();
  if (out.action || out.task) plan = py::cast(std::move(out));
  return py::make_tuple(json, plan, py::make_tuple("", diagnosticsToPython(planned.diagnostics)));
}

/// The checker `name` set up with the scene's planner.params; problems as (kind, diagnostics).
struct ReadyChecker {
  std::shared_ptr<PlanChecker> checker;
  ParameterSet parameters;
};

std::optional<ReadyChecker> prepareChecker(const Scene& scene, const CheckOptions& options,
                                           const std::string& file, py::tuple& problem) {
  const PluginRegistry& registry = registryFor(options.pluginPath);
  Diagnostics diagnostics;
  std::shared_ptr<PlanChecker> checker;
  try {
    checker = registry.createChecker(options.checker);
  } catch (const PluginError& e) {
    diagnostics.add({Severity::kError, file, 0, 0, "", e.what()});
    problem = py::make_tuple("usage", diagnosticsToPython(diagnostics));
    return std::nullopt;
  }
  auto parameters =
      resolvePrimitiveParameters(scene, options.checker, checker->parameters(), diagnostics);
  if (!parameters) {
    problem = py::make_tuple("input", diagnosticsToPython(diagnostics));
    return std::nullopt;
  }
  return ReadyChecker{std::move(checker), std::move(*parameters)};
}

/// (json or None, (kind, diagnostics)).
py::tuple check(const PlanHandle& plan, const CheckOptions& options, const std::string& file) {
  const Scene& scene = *plan.scene;
  py::tuple problem = py::make_tuple("", py::list());
  const auto ready = prepareChecker(scene, options, file, problem);
  if (!ready) return py::make_tuple(py::none(), problem);
  if (plan.task) {
    if (options.perturb > 0) {
      throw py::value_error("perturb replays single grasps only, not task plans");
    }
    TaskPlanCheck result;
    {
      const py::gil_scoped_release release;
      result =
          checkTaskPlan(*ready->checker, ready->parameters, scene, *plan.task, options.tolerance);
    }
    return py::make_tuple(taskPlanCheckToJson(result), problem);
  }
  if (!scene.hand.isGripper()) {
    throw py::value_error("the scene's hand is not a gripper, so there is no grasp to check");
  }
  std::string json;
  {
    const py::gil_scoped_release release;
    const GraspCheck result =
        checkGrasp(*ready->checker, ready->parameters, scene, *plan.action, options.tolerance);
    if (options.perturb > 0) {
      if (std::none_of(scene.objects.begin(), scene.objects.end(),
                       [](const SceneObject& o) { return o.uncertainty.has_value(); })) {
        const py::gil_scoped_acquire gil;
        throw py::value_error(
            "perturb draws the true poses from the objects' `uncertainty`, and no object of the "
            "scene states one");
      }
      PerturbationOptions perturbation;
      perturbation.draws = options.perturb;
      perturbation.seed = options.perturbSeed;
      json = graspCheckToJson(result, checkUnderPerturbation(*ready->checker, ready->parameters,
                                                             scene, *plan.action, perturbation));
    } else {
      json = graspCheckToJson(result);
    }
  }
  return py::make_tuple(json, problem);
}

/// A plan file or task-plan file: (handle or None, diagnostics).
py::tuple loadPlanFileAny(const std::string& path) {
  if (isTaskPlanFile(path)) {
    TaskPlanFileLoadResult loaded = loadTaskPlanFile(path);
    py::object handle = py::none();
    if (loaded.file) {
      handle = py::cast(PlanHandle{std::make_shared<const Scene>(std::move(loaded.file->scene)),
                                   std::nullopt, std::move(loaded.file->plan)});
    }
    return py::make_tuple(handle, diagnosticsToPython(loaded.diagnostics));
  }
  PlanFileLoadResult loaded = loadPlanFile(path);
  py::object handle = py::none();
  if (loaded.file) {
    handle = py::cast(PlanHandle{std::make_shared<const Scene>(std::move(loaded.file->scene)),
                                 std::move(loaded.file->grasp), std::nullopt});
  }
  return py::make_tuple(handle, diagnosticsToPython(loaded.diagnostics));
}

std::string planFileText(const PlanHandle& plan) {
  return plan.task ? taskPlanFileToYaml(*plan.scene, *plan.task)
                   : planFileToYaml(*plan.scene, *plan.action);
}

}  // namespace

void bindPlanning(py::module_& m) {
  py::class_<PlanHandle>(m, "PlanHandle", "A plan to check or save (opaque)")
      .def_property_readonly("is_task", [](const PlanHandle& p) { return p.task.has_value(); })
      .def("scene",
           [](const PlanHandle& p) {
             return SceneHandle{p.scene, "plan"};
           })
      .def("to_yaml", &planFileText)
      .def("save", [](const PlanHandle& p,
                      const std::string& path) { writeFileAtomically(path, planFileText(p)); })
      .def(
          "check",
          [](const PlanHandle& p, const std::string& checker, double position, double yawDeg,
             int perturb, std::uint64_t perturbSeed, const std::vector<std::string>& pluginPath,
             const std::string& file) {
            return check(
                p, CheckOptions{checker, {position, yawDeg}, perturb, perturbSeed, pluginPath},
                file);
          },
          py::arg("checker"), py::arg("position_tolerance"), py::arg("yaw_tolerance_deg"),
          py::arg("perturb"), py::arg("perturb_seed"), py::arg("plugin_path"), py::arg("file"));

  m.def("plan", &plan, py::arg("scene"), py::arg("primitive"), py::arg("task"),
        py::arg("max_actions"), py::arg("time_budget_s"), py::arg("node_budget"),
        py::arg("evaluate_all"), py::arg("threads"), py::arg("seed"), py::arg("checker"),
        py::arg("position_tolerance"), py::arg("yaw_tolerance_deg"), py::arg("cache"),
        py::arg("no_cache"), py::arg("plugin_path"),
        "(json or None, plan handle or None, (refusal kind or '', diagnostics))");
  m.def("load_plan_file", &loadPlanFileAny, py::arg("path"));
}

}  // namespace clutterplan::python
