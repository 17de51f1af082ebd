// `clutterplan._core`: the C++ half of the Python package (python/clutterplan/__init__.py).
#include "bindings.hpp"

#include "clutterplan/core/version.hpp"

PYBIND11_MODULE(_core, m) {
  namespace cp = clutterplan::python;
  m.doc() = "clutterplan's C++ core; use the `clutterplan` package, not this module";
  m.attr("__version__") = std::string(clutterplan::frameworkVersion());
  cp::bindScenes(m);
  cp::bindPlanning(m);
  cp::bindPushes(m);
  cp::bindPlugins(m);
}
