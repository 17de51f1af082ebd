#include "test_paths.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>

namespace clutterplan::testing {

std::filesystem::path sourceRoot() { return CLUTTERPLAN_SOURCE_ROOT; }
std::filesystem::path binaryDir() { return CLUTTERPLAN_BINARY_DIR; }

std::optional<std::filesystem::path> sharedDir() {
  if (const char* env = std::getenv("CLUTTERPLAN_SHARED_DIR")) {
    if (std::filesystem::is_directory(env)) return std::filesystem::path(env);
  }
  const std::filesystem::path dir = CLUTTERPLAN_SHARED_DIR;
  if (std::filesystem::is_directory(dir)) return std::filesystem::weakly_canonical(dir);
  return std::nullopt;
}

std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = binaryDir() / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

CommandResult runShell(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) result.output += buffer.data();
  const int status = ::pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace clutterplan::testing
