// Where plugins are looked for: the command line, then CLUTTERPLAN_PLUGIN_PATH, then the plugin
// folder of the install prefix, found relative to the running executable so that an installed
// app and an app in the build tree (same layout) both find the plugins built beside them.
#include <cstdlib>
#include <string>
#include <system_error>

#include "clutterplan/planning/plugin.hpp"

// Relative path from the executable's folder to the plugin folder, set by the build from
// CMAKE_INSTALL_BINDIR and CMAKE_INSTALL_LIBDIR.
#ifndef CLUTTERPLAN_PLUGIN_DIR_FROM_BINDIR
#define CLUTTERPLAN_PLUGIN_DIR_FROM_BINDIR "../lib/clutterplan/plugins"
#endif

namespace clutterplan {

std::filesystem::path pluginDirectoryBeside(const std::filesystem::path& executable) {
  return (executable.parent_path() / CLUTTERPLAN_PLUGIN_DIR_FROM_BINDIR).lexically_normal();
}

std::filesystem::path currentExecutable() {
  std::error_code error;
  auto path = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : path;
}

std::vector<PluginSearchEntry> pluginSearchPath(
    const std::vector<std::filesystem::path>& commandLine, const char* envValue,
    const std::filesystem::path& executable) {
  std::vector<PluginSearchEntry> out;
  for (const auto& path : commandLine) out.push_back({path, "the command line", true});
  if (envValue != nullptr) {
    const std::string value = envValue;
    std::size_t begin = 0;
    while (begin <= value.size()) {
      std::size_t end = value.find(':', begin);
      if (end == std::string::npos) end = value.size();
      if (end > begin) out.push_back({value.substr(begin, end - begin), kPluginPathEnvVar, true});
      begin = end + 1;
    }
  }
  if (!executable.empty()) {
    out.push_back({pluginDirectoryBeside(executable), "the install prefix", false});
  }
  return out;
}

std::vector<PluginSearchEntry> pluginSearchPath(
    const std::vector<std::filesystem::path>& commandLine) {
  return pluginSearchPath(commandLine, std::getenv(kPluginPathEnvVar), currentExecutable());
}

}  // namespace clutterplan
