#pragma once
// What `clutterplan plugins --json` prints (docs/cli.md, "plugins"): every available plugin with
// its declared parameters and capabilities, every load problem, and the search path.
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/plugin.hpp"

namespace clutterplan {

/// `schema_version` of the plugin list.
inline constexpr int kPluginsJsonSchemaVersion = 1;

/// {"schema_version", "plugins": [{"kind", "name", "description", "file", "built_in",
/// "framework_version", "parameters": [{"name", "type", "default", "min", "max", "description"}],
/// "capabilities" (primitives)}], "problems": [{"file", "plugin", "message"}], "search_path":
/// [{"path", "source"}]}. `indent` < 0: one line.
CLUTTERPLAN_API std::string pluginsToJson(const PluginRegistry& registry,
                                          const std::vector<PluginSearchEntry>& searchPath,
                                          int indent = -1);

}  // namespace clutterplan
