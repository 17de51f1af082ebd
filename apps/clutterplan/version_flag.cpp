#include <fmt/format.h>

#include "clutterplan/core/version.hpp"
#include "command.hpp"

namespace clutterplan::app {

void addVersionFlag(CLI::App& command) {
  command.set_version_flag("--version", fmt::format("clutterplan {}", frameworkVersion()),
                           "Print the version and exit");
}

}  // namespace clutterplan::app
