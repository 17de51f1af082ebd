// Scenes: loading (every diagnostic returned, raised as SceneError by the Python side), writing
// back, describing as JSON, and the random scene generators.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "clutterplan/core/atomic_file.hpp"
#include "clutterplan/io/push_file.hpp"
#include "clutterplan/io/scene_json.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/io/scene_writer.hpp"
#include "clutterplan/scene/scene_generator.hpp"

namespace clutterplan::python {
namespace {

py::tuple loaded(SceneLoadResult result, const std::string& file) {
  py::object handle = py::none();
  if (result.scene) {
    handle = py::cast(SceneHandle{std::make_shared<const Scene>(std::move(*result.scene)), file});
  }
  return py::make_tuple(handle, diagnosticsToPython(result.diagnostics));
}

py::tuple loadedPush(PushFileLoadResult result, const std::string& file) {
  py::object handle = py::none();
  py::object push = py::none();
  if (result.file) {
    const PushSpec& spec = result.file->push;
    push = py::make_tuple(py::make_tuple(spec.X_WH0.x(), spec.X_WH0.y(), spec.X_WH0.yawDegrees()),
                          spec.distance, spec.stopWhenGraspable);
    handle =
        py::cast(SceneHandle{std::make_shared<const Scene>(std::move(result.file->scene)), file});
  }
  return py::make_tuple(handle, push, diagnosticsToPython(result.diagnostics));
}

std::optional<PoseUncertainty> uncertaintyFrom(const std::optional<std::vector<double>>& sigmas) {
  if (!sigmas) return std::nullopt;
  if (sigmas->size() != 3)
    throw py::value_error("uncertainty is (sigma_x, sigma_y, sigma_yaw_deg)");
  return PoseUncertainty{(*sigmas)[0], (*sigmas)[1], (*sigmas)[2] * M_PI / 180.0};
}

}  // namespace

void bindScenes(py::module_& m) {
  py::class_<SceneHandle>(m, "SceneHandle", "A loaded scene (opaque; see clutterplan.Scene)")
      .def_property_readonly("file", [](const SceneHandle& h) { return h.file; })
      .def("to_json", [](const SceneHandle& h) { return sceneToJson(*h.scene); })
      .def("to_yaml", [](const SceneHandle& h) { return sceneToYaml(*h.scene); })
      .def("save", [](const SceneHandle& h, const std::string& path) {
        writeFileAtomically(path, sceneToYaml(*h.scene));
      });

  m.def(
      "load_scene",
      [](const std::string& path) {
        SceneLoadResult result;
        {
          const py::gil_scoped_release release;
          result = loadSceneFile(path);
        }
        return loaded(std::move(result), path);
      },
      "(handle or None, diagnostics)");
  m.def("load_scene_string", [](const std::string& yaml, const std::string& name) {
    return loaded(loadSceneString(yaml, name), name);
  });
  m.def("load_push_file",
        [](const std::string& path) { return loadedPush(loadPushFile(path), path); });
  m.def("load_push_string", [](const std::string& yaml, const std::string& name) {
    return loadedPush(loadPushFileString(yaml, name), name);
  });

  m.def(
      "generate_scene",
      [](int objects, std::uint64_t seed, double areaX, double areaY, bool shelf,
         const std::optional<std::vector<double>>& uncertainty, int samples) {
        SceneGeneratorOptions options;
        options.objects = objects;
        options.seed = seed;
        options.areaX = areaX;
        options.areaY = areaY;
        options.shelf = shelf;
        options.uncertainty = uncertaintyFrom(uncertainty);
        options.uncertaintySamples = samples;
        return SceneHandle{std::make_shared<const Scene>(generateScene(options)), "generated"};
      },
      py::arg("objects"), py::arg("seed"), py::arg("area_x"), py::arg("area_y"), py::arg("shelf"),
      py::arg("uncertainty"), py::arg("uncertainty_samples"));
  m.def(
      "generate_dense_shelf",
      [](int cylinders, std::uint64_t seed, double radius, double width, double depth) {
        DenseShelfOptions options;
        options.cylinders = cylinders;
        options.seed = seed;
        options.radius = radius;
        options.width = width;
        options.depth = depth;
        return SceneHandle{std::make_shared<const Scene>(generateDenseShelf(options)), "generated"};
      },
      py::arg("cylinders"), py::arg("seed"), py::arg("radius"), py::arg("width"), py::arg("depth"));
}

}  // namespace clutterplan::python
