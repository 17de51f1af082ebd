// The plugins a plugin path provides (as `clutterplan plugins --json`).
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "clutterplan/io/plugins_json.hpp"

namespace clutterplan::python {

void bindPlugins(py::module_& m) {
  m.def(
      "plugins",
      [](const std::vector<std::string>& pluginPath) {
        return pluginsToJson(registryFor(pluginPath), searchPathFor(pluginPath));
      },
      py::arg("plugin_path"));
  m.def("bundled_plugin_directory", [] { return bundledPluginDirectory().string(); });
}

}  // namespace clutterplan::python
