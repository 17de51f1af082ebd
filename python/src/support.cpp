// What every binding shares: diagnostics as tuples, the plugin registries, the push models and
// Ctrl-C.
#include <dlfcn.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <map>
#include <mutex>
#include <thread>

#include "bindings.hpp"
#include "clutterplan/pushdb/cached_push_model.hpp"
#include "clutterplan/pushdb/push_database.hpp"

namespace clutterplan::python {

py::list diagnosticsToPython(const Diagnostics& diagnostics) {
  py::list out;
  for (const Diagnostic& d : diagnostics.items()) {
    out.append(py::make_tuple(d.severity == Severity::kError ? "error" : "warning", d.file, d.line,
                              d.column, d.path, d.message));
  }
  return out;
}

std::filesystem::path bundledPluginDirectory() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<const void*>(&bundledPluginDirectory), &info) == 0 ||
      info.dli_fname == nullptr) {
    return {};
  }
  const std::filesystem::path here = std::filesystem::path(info.dli_fname).parent_path();
  // The build tree (build/python/clutterplan → build/lib/clutterplan/plugins) and the install
  // layout (<prefix>/<python site dir>/clutterplan → <prefix>/<libdir>/clutterplan/plugins); the
  // relative paths come from CMake (python/CMakeLists.txt).
  for (const char* relative : {CLUTTERPLAN_PYTHON_PLUGINS_FROM_BUILD_MODULE,
                               CLUTTERPLAN_PYTHON_PLUGINS_FROM_INSTALLED_MODULE}) {
    const auto candidate = (here / relative).lexically_normal();
    std::error_code error;
    if (std::filesystem::is_directory(candidate, error)) return candidate;
  }
  return (here / CLUTTERPLAN_PYTHON_PLUGINS_FROM_INSTALLED_MODULE).lexically_normal();
}

std::vector<PluginSearchEntry> searchPathFor(const std::vector<std::string>& pluginPath) {
  auto entries =
      pluginSearchPath({pluginPath.begin(), pluginPath.end()}, std::getenv(kPluginPathEnvVar), {});
  entries.push_back({bundledPluginDirectory(), "beside the Python module", false});
  return entries;
}

const PluginRegistry& registryFor(const std::vector<std::string>& pluginPath) {
  static std::mutex mutex;
  // Never destroyed: plugin libraries must outlive every object made from them, Python's
  // included, whose order of destruction at exit is not ours to choose.
  static auto* registries = new std::map<std::vector<std::string>, std::unique_ptr<PluginRegistry>>;
  const std::lock_guard lock(mutex);
  auto& slot = (*registries)[pluginPath];
  if (!slot) {
    slot = std::make_unique<PluginRegistry>();
    slot->loadSearchPath(searchPathFor(pluginPath));
  }
  return *slot;
}

std::shared_ptr<const ObjectPushModel> pushModelFor(const Scene& scene, const std::string& cache,
                                                    bool noCache) {
  if (noCache) return std::make_shared<DirectPushModel>();
  static std::mutex mutex;
  static auto* databases = new std::map<std::string, std::unique_ptr<PushDatabase>>;
  PushDatabase* database = nullptr;
  {
    const std::lock_guard lock(mutex);
    auto& slot = (*databases)[cache];
    if (!slot) {
      PushBuildOptions build;
      build.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      slot = std::make_unique<PushDatabase>(
          cache.empty() ? defaultPushCacheDir() : std::filesystem::path(cache), PushGridSpec{},
          build);
    }
    database = slot.get();
  }
  return std::make_shared<CachedPushModel>(scene, *database);  // PushDatabase is thread-safe
}

struct Interruption::State {
  std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> interrupted{false};
  std::mutex poll;
  std::chrono::steady_clock::time_point lastPoll = std::chrono::steady_clock::now();
};

Interruption::Interruption() : state_(std::make_shared<State>()) {
  condition_ = TerminationCondition([state = state_] {
    if (state->interrupted) return true;
    if (std::this_thread::get_id() != state->caller) return false;  // workers do not poll
    const auto now = std::chrono::steady_clock::now();
    if (now - state->lastPoll < std::chrono::milliseconds(50)) return false;
    state->lastPoll = now;
    const py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) state->interrupted = true;  // the error stays set
    return state->interrupted.load();
  });
}

void Interruption::throwIfInterrupted() const {
  if (!state_->interrupted) return;
  if (PyErr_Occurred() == nullptr) PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

}  // namespace clutterplan::python
