#pragma once
// Locations the tests read from: the source tree, the build tree and ../shared (optional).
#include <filesystem>
#include <optional>
#include <string>

namespace clutterplan::testing {

std::filesystem::path sourceRoot();
std::filesystem::path binaryDir();
/// ../shared beside the checkout, or nullopt when it is absent (tests then skip).
std::optional<std::filesystem::path> sharedDir();
/// A fresh empty directory under the build tree for one test's files.
std::filesystem::path scratchDir(const std::string& name);

/// What a shell command printed and its exit code (−1 if it did not exit normally).
struct CommandResult {
  int exitCode = -1;
  std::string output;
};
/// Runs `command` with /bin/sh and collects its standard output (add "2>&1" for stderr too).
CommandResult runShell(const std::string& command);

}  // namespace clutterplan::testing
