#pragma once
// Each subcommand registers itself on the CLI11 app and leaves the work to run after parsing.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace clutterplan::app {

/// What a parsed subcommand will do; returns the process exit code.
using CommandAction = std::function<int()>;

/// Options every subcommand shares.
struct GlobalOptions {
  int verbosity = 0;  // −v per level
  bool quiet = false;
};

/// Registers a subcommand on `app`; when the user picks it, `action` is set.
void registerValidateCommand(CLI::App& app, CommandAction& action);
void registerRenderCommand(CLI::App& app, CommandAction& action);
void registerPrecomputeCommand(CLI::App& app, CommandAction& action);
void registerSimulateCommand(CLI::App& app, CommandAction& action);
void registerPlanCommand(CLI::App& app, CommandAction& action);
void registerGenerateCommand(CLI::App& app, CommandAction& action);
void registerPluginsCommand(CLI::App& app, CommandAction& action);
void registerBenchCommand(CLI::App& app, CommandAction& action);
void registerCheckCommand(CLI::App& app, CommandAction& action);
void registerCacheCommand(CLI::App& app, CommandAction& action);
void registerViewCommand(CLI::App& app, CommandAction& action);

/// Adds the --version flag to a (sub)command.
void addVersionFlag(CLI::App& command);

}  // namespace clutterplan::app
