// One linear push through a scene (as `clutterplan simulate`): predicted by the quasi-static
// engine or the push database, or replayed by a checker plugin with full contact.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "clutterplan/io/primitive_parameters.hpp"
#include "clutterplan/io/push_json.hpp"
#include "clutterplan/planning/grasp_check.hpp"

namespace clutterplan::python {
namespace {

/// (json or None, (refusal kind or '', diagnostics)).
py::tuple simulate(const SceneHandle& handle, const std::vector<double>& start, double distance,
                   bool stopWhenGraspable, double step, const std::string& engine,
                   const std::string& cache, bool noCache,
                   const std::vector<std::string>& pluginPath) {
  if (start.size() != 3) throw py::value_error("start_pose is (x, y, yaw_deg)");
  if (!(distance >= 0.0) || distance > 10.0) {
    throw py::value_error("distance must be in [0, 10] m");
  }
  if (!(step >= 1e-5 && step <= 0.05)) throw py::value_error("step must be in [1e-5, 0.05] m");
  const Scene& scene = *handle.scene;
  ScenePushRequest request;
  request.X_WH0 = Pose2(start[0], start[1], start[2] * M_PI / 180.0);
  request.distance = distance;
  request.stopWhenGraspable = stopWhenGraspable;
  request.step = step;
  if (engine == "quasistatic") {
    std::string json;
    {
      const py::gil_scoped_release release;
      const auto model = pushModelFor(scene, cache, noCache);
      json = pushPredictionToJson(scene, predictScenePush(scene, request, *model), engine,
                                  model->name());
    }
    return py::make_tuple(json, py::make_tuple("", py::list()));
  }
  const PluginRegistry& registry = registryFor(pluginPath);
  Diagnostics diagnostics;
  if (!registry.find(kCheckerKind, engine)) {
    std::string engines = "quasistatic";
    for (const auto& name : registry.names(kCheckerKind)) engines += ", " + name;
    diagnostics.add({Severity::kError, handle.file, 0, 0, "",
                     "engine '" + engine + "': no such engine (available: " + engines + ")"});
    return py::make_tuple(py::none(), py::make_tuple("usage", diagnosticsToPython(diagnostics)));
  }
  const auto checker = registry.createChecker(engine);
  const auto parameters =
      resolvePrimitiveParameters(scene, engine, checker->parameters(), diagnostics);
  if (!parameters) {
    return py::make_tuple(py::none(), py::make_tuple("input", diagnosticsToPython(diagnostics)));
  }
  std::string json;
  {
    const py::gil_scoped_release release;
    json = pushPredictionToJson(scene, replayScenePush(*checker, *parameters, scene, request),
                                engine, engine);
  }
  return py::make_tuple(json, py::make_tuple("", diagnosticsToPython(diagnostics)));
}

}  // namespace

void bindPushes(py::module_& m) {
  m.def("simulate", &simulate, py::arg("scene"), py::arg("start_pose"), py::arg("distance"),
        py::arg("stop_when_graspable"), py::arg("step"), py::arg("engine"), py::arg("cache"),
        py::arg("no_cache"), py::arg("plugin_path"));
}

}  // namespace clutterplan::python
