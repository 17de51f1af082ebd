#pragma once
// The Python module's C++ half (`clutterplan._core`): thin functions over the framework that
// take and return plain values, JSON text and opaque handles. The typed objects Python users see
// are built from that JSON by python/clutterplan/_records.py, so they have the JSON's fields.
#include <pybind11/pybind11.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "clutterplan/io/diagnostics.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/planning/plugin.hpp"
#include "clutterplan/planning/termination.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan::python {

namespace py = pybind11;

/// A loaded scene and the file it came from (named in diagnostics).
struct SceneHandle {
  std::shared_ptr<const Scene> scene;
  std::string file;
};

/// Every diagnostic as a tuple (severity, file, line, column, path, message).
py::list diagnosticsToPython(const Diagnostics& diagnostics);

/// The registry for one plugin path (extra entries before $CLUTTERPLAN_PLUGIN_PATH and the
/// bundled plugins beside this module), loaded once per path and kept for the process: plugin
/// libraries stay loaded while their objects live.
const PluginRegistry& registryFor(const std::vector<std::string>& pluginPath);
/// The search path registryFor uses.
std::vector<PluginSearchEntry> searchPathFor(const std::vector<std::string>& pluginPath);
/// The bundled plugins' folder, found relative to this module's own file.
std::filesystem::path bundledPluginDirectory();

/// The push predictions for `scene`: the push database in `cache` (empty: the default cache
/// directory), one per directory for the process so tables load once, or the engine itself.
std::shared_ptr<const ObjectPushModel> pushModelFor(const Scene& scene, const std::string& cache,
                                                    bool noCache);

/// A termination condition that turns true when Ctrl-C reaches the interpreter: polled (with the
/// GIL, at most every 50 ms) from the thread that called, so long work stops promptly. After the
/// work, throwIfInterrupted() raises KeyboardInterrupt in Python.
class Interruption {
 public:
  Interruption();
  const TerminationCondition& condition() const { return condition_; }
  void throwIfInterrupted() const;

 private:
  struct State;
  std::shared_ptr<State> state_;
  TerminationCondition condition_;
};

void bindScenes(py::module_& m);
void bindPlanning(py::module_& m);
void bindPushes(py::module_& m);
void bindPlugins(py::module_& m);

}  // namespace clutterplan::python
