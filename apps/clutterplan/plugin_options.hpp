#pragma once
// The plugin options every planning subcommand shares: `--plugin-path` on the command line, the
// registry built from it, and the error reported when a requested plugin is unavailable.
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "clutterplan/planning/plugin.hpp"

namespace clutterplan::app {

struct PluginOptions {
  std::vector<std::string> paths;  // --plugin-path, in the order given
};

/// Adds `--plugin-path PATH` (repeatable) to `command`; the options are filled while parsing.
std::shared_ptr<PluginOptions> addPluginOptions(CLI::App& command);

/// The search path for `options` (command line, CLUTTERPLAN_PLUGIN_PATH, install prefix).
std::vector<PluginSearchEntry> pluginSearchPathFor(const PluginOptions& options);

/// Built-in primitives plus every plugin on the search path. Each load problem is logged as a
/// warning unless `logProblems` is false (the caller reports them itself).
PluginRegistry loadPluginRegistry(const PluginOptions& options, bool logProblems = true);

/// The primitive `name`, or nullptr after logging an error that lists the available primitives and
/// every load problem of a library that would have provided it (callers exit with kUsageError:
/// primitives are named on the command line).
std::shared_ptr<ActionPrimitive> createPrimitiveReporting(const PluginRegistry& registry,
                                                          const std::string& name);
/// The same for a primitive that must end with the target grasped (what `bench` compares): logs
/// an error and returns nullptr for one that does not (a push, say).
std::shared_ptr<ActionPrimitive> createGraspPrimitiveReporting(const PluginRegistry& registry,
                                                               const std::string& name);

}  // namespace clutterplan::app
