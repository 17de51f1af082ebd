#include "scene_input.hpp"

#include <iostream>

#include "clutterplan/core/atomic_file.hpp"
#include "clutterplan/io/scene_loader.hpp"

namespace clutterplan::app {

std::optional<Scene> loadSceneReporting(const std::filesystem::path& file) {
  auto result = loadSceneFile(file);
  std::cerr << result.diagnostics.format();
  if (result.diagnostics.hasErrors()) {
    const auto count = result.diagnostics.errorCount();
    std::cerr << file.string() << ": " << count << (count == 1 ? " error" : " errors") << "\n";
  }
  return std::move(result.scene);
}

void writeOutput(const std::string& path, const std::string& content) {
  if (path == "-") {
    std::cout << content << std::flush;
    return;
  }
  writeFileAtomically(path, content);
}

}  // namespace clutterplan::app
