#include "scene_input.hpp"

#include <iostream>

#include "clutterplan/core/atomic_file.hpp"
#include "clutterplan/io/scene_loader.hpp"

namespace clutterplan::app {

namespace {

// Every diagnostic, then the error count when there are errors.
void report(const std::filesystem::path& file, const Diagnostics& diagnostics) {
  std::cerr << diagnostics.format();
  if (diagnostics.hasErrors()) {
    const auto count = diagnostics.errorCount();
    std::cerr << file.string() << ": " << count << (count == 1 ? " error" : " errors") << "\n";
  }
}

}  // namespace

std::optional<Scene> loadSceneReporting(const std::filesystem::path& file) {
  auto result = loadSceneFile(file);
  report(file, result.diagnostics);
  return std::move(result.scene);
}

std::optional<PushFile> loadPushFileReporting(const std::filesystem::path& file) {
  auto result = loadPushFile(file);
  report(file, result.diagnostics);
  return std::move(result.file);
}

std::optional<PlanFile> loadPlanFileReporting(const std::filesystem::path& file) {
  auto result = loadPlanFile(file);
  report(file, result.diagnostics);
  return std::move(result.file);
}

std::optional<TaskPlanFile> loadTaskPlanFileReporting(const std::filesystem::path& file) {
  auto result = loadTaskPlanFile(file);
  report(file, result.diagnostics);
  return std::move(result.file);
}

std::optional<AnySceneFile> loadAnySceneFileReporting(const std::filesystem::path& file) {
  const std::string section = loadSceneFile(file).section;
  if (section == "push") {
    auto loaded = loadPushFileReporting(file);
    if (!loaded) return std::nullopt;
    return AnySceneFile{std::move(loaded->scene), "push file", loaded->push, {}, {}};
  }
  if (section == "plan") {
    auto loaded = loadPlanFileReporting(file);
    if (!loaded) return std::nullopt;
    return AnySceneFile{std::move(loaded->scene), "plan file", {}, std::move(loaded->grasp), {}};
  }
  if (section == "task_plan") {
    auto loaded = loadTaskPlanFileReporting(file);
    if (!loaded) return std::nullopt;
    return AnySceneFile{std::move(loaded->scene), "task-plan file", {}, {}, std::move(loaded->plan)};
  }
  auto scene = loadSceneReporting(file);
  if (!scene) return std::nullopt;
  return AnySceneFile{std::move(*scene), "scene", {}, {}, {}};
}

void writeOutput(const std::string& path, const std::string& content) {
  if (path == "-") {
    std::cout << content << std::flush;
    return;
  }
  writeFileAtomically(path, content);
}

}  // namespace clutterplan::app
