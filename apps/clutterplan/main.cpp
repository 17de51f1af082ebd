// clutterplan: the command-line app. Exit codes are documented in docs/cli.md.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/core/version.hpp"
#include "clutterplan/io/diagnostics.hpp"
#include "command.hpp"

namespace {

extern "C" void onInterrupt(int /*signal*/) {
  // Outputs are written atomically (temp file + rename), so stopping here loses nothing.
  static const char message[] = "\nclutterplan: interrupted\n";
  [[maybe_unused]] auto ignored = ::write(STDERR_FILENO, message, sizeof(message) - 1);
  ::_exit(clutterplan::toInt(clutterplan::ExitCode::kInterrupted));
}

void configureLogging(const clutterplan::app::GlobalOptions& options) {
  auto logger = spdlog::stderr_color_mt("clutterplan");
  logger->set_pattern("%^%l%$: %v");
  spdlog::set_default_logger(logger);
  if (options.quiet) {
    spdlog::set_level(spdlog::level::err);
  } else if (options.verbosity >= 2) {
    spdlog::set_level(spdlog::level::trace);
  } else if (options.verbosity == 1) {
    spdlog::set_level(spdlog::level::debug);
  } else {
    spdlog::set_level(spdlog::level::info);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using clutterplan::ExitCode;
  using clutterplan::toInt;
  std::signal(SIGINT, onInterrupt);

  CLI::App app{"clutterplan: physics-based grasp planning through clutter"};
  app.require_subcommand(1, 1);
  clutterplan::app::addVersionFlag(app);
  clutterplan::app::GlobalOptions options;
  app.add_flag("-v,--verbose", options.verbosity, "More log output (repeat for more)");
  app.add_flag("-q,--quiet", options.quiet, "Only errors on stderr");
  app.footer("Exit codes: 0 success, 1 internal error, 2 usage error, 3 invalid input, "
             "4 no feasible plan, 5 the cross-check disagrees, 130 interrupted.");

  clutterplan::app::CommandAction action;
  clutterplan::app::registerValidateCommand(app, action);
  clutterplan::app::registerRenderCommand(app, action);
  clutterplan::app::registerPrecomputeCommand(app, action);
  clutterplan::app::registerSimulateCommand(app, action);
  clutterplan::app::registerPlanCommand(app, action);
  clutterplan::app::registerGenerateCommand(app, action);
  clutterplan::app::registerPluginsCommand(app, action);
  clutterplan::app::registerBenchCommand(app, action);
  clutterplan::app::registerCheckCommand(app, action);
  clutterplan::app::registerCacheCommand(app, action);
  clutterplan::app::registerViewCommand(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? toInt(ExitCode::kSuccess) : toInt(ExitCode::kUsageError);
  }
  configureLogging(options);
  try {
    return action ? action() : toInt(ExitCode::kUsageError);
  } catch (const clutterplan::InputError& e) {
    std::cerr << e.diagnostics().format();
    return toInt(ExitCode::kInvalidInput);
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return toInt(ExitCode::kInternalError);
  }
}
