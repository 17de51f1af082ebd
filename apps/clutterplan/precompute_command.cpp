// clutterplan precompute SCENE...: builds (or reuses) the push tables scenes need, optionally one
// shard of them.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/core/text.hpp"
#include "clutterplan/pushdb/push_database.hpp"
#include "command.hpp"
#include "progress_bar.hpp"
#include "scene_input.hpp"
#include "shard_option.hpp"
#include "threads_option.hpp"

namespace clutterplan::app {
namespace {

std::string describe(const SceneObject& object) {
  const Shape& s = object.shape;
  if (const Box* box = s.asBox()) {
    return fmt::format("box {:g}x{:g} mm", box->size().x() * 1e3, box->size().y() * 1e3);
  }
  if (const Circle* circle = s.asCircle())
    return fmt::format("circle r {:g} mm", circle->radius() * 1e3);
  return fmt::format("polygon, {} vertices", s.asPolygon()->size());
}

// The scene files `given` names, in order: a file as it is, a directory's *.yaml and *.yml
// files (not its subdirectories) sorted by name, so that every shard sees the same list.
std::vector<std::filesystem::path> sceneFiles(const std::vector<std::string>& given) {
  std::vector<std::filesystem::path> files;
  for (const std::string& entry : given) {
    const std::filesystem::path path(entry);
    std::error_code ec;
    if (!std::filesystem::is_directory(path, ec)) {
      files.push_back(path);
      continue;
    }
    std::vector<std::filesystem::path> inside;
    for (const auto& file : std::filesystem::directory_iterator(path, ec)) {
      const auto extension = file.path().extension();
      if (file.is_regular_file(ec) && (extension == ".yaml" || extension == ".yml")) {
        inside.push_back(file.path());
      }
    }
    std::sort(inside.begin(), inside.end());
    if (inside.empty()) spdlog::warn("{}: no .yaml or .yml scene in this directory", entry);
    files.insert(files.end(), inside.begin(), inside.end());
  }
  return files;
}

// One distinct table: the inputs of the first object that needs it, and who that is.
struct TableJob {
  PushTableInputs inputs;
  const Scene* scene = nullptr;
  const SceneObject* object = nullptr;
};

// Every table the scenes need, once each (objects of the same shape, friction and pressure
// share one), in scene, object and pressure order.
std::vector<TableJob> tableJobs(const std::vector<Scene>& scenes, const PushGridSpec& grid) {
  std::vector<TableJob> jobs;
  std::set<std::string> seen;
  for (const Scene& scene : scenes) {
    for (const SceneObject& object : scene.objects) {
      for (PressureDistribution pressure : scene.physics.pressure) {
        PushTableInputs inputs{scene.hand, object.shape, pressure, scene.frictionFor(object), grid};
        if (seen.insert(pushTableKey(inputs).hex()).second) {
          jobs.push_back({std::move(inputs), &scene, &object});
        }
      }
    }
  }
  return jobs;
}

struct PrecomputeOptions {
  std::vector<std::string> scenes;
  std::string cache;
  std::string shard;
  int threads = allHardwareThreads();
  bool noProgress = false;
};

int runPrecompute(const PrecomputeOptions& options) {
  const auto files = sceneFiles(options.scenes);
  if (files.empty()) {
    spdlog::error("no scene to precompute");
    return toInt(ExitCode::kInvalidInput);
  }
  std::vector<Scene> scenes;
  scenes.reserve(files.size());  // jobs keep pointers into it
  bool valid = true;
  for (const auto& file : files) {
    auto scene = loadSceneReporting(file);
    valid = valid && scene.has_value();
    if (scene) scenes.push_back(std::move(*scene));
  }
  if (!valid) return toInt(ExitCode::kInvalidInput);  // every file's problems are reported

  const std::filesystem::path dir =
      options.cache.empty() ? defaultPushCacheDir() : std::filesystem::path(options.cache);
  auto bar = std::make_shared<ProgressBar>(ProgressBar::wanted(options.noProgress));
  PushBuildOptions build;
  build.threads = options.threads;
  build.progress = [bar](std::size_t done, std::size_t total) { bar->update(done, total); };
  PushDatabase database(dir, PushGridSpec{}, build);
  const Shard shard = options.shard.empty() ? Shard{} : *parseShard(options.shard);
  const auto jobs = tableJobs(scenes, database.grid());

  const auto start = std::chrono::steady_clock::now();
  int built = 0;
  int reused = 0;
  double bytes = 0.0;
  if (scenes.size() == 1 && shard.count == 1) {
    std::cout << fmt::format("precompute '{}': cache {}\n", scenes.front().name, dir.string());
  } else {
    std::size_t mine = 0;
    for (std::size_t j = 0; j < jobs.size(); ++j) mine += shard.owns(j);
    std::cout << fmt::format(
        "precompute {}: {}{}: cache {}\n", counted(scenes.size(), "scene"),
        counted(jobs.size(), "distinct table"),
        shard.count > 1 ? fmt::format(", {} in shard {} of {}", mine, shard.index + 1, shard.count)
                        : std::string(),
        dir.string());
  }
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (!shard.owns(j)) continue;
    const TableJob& job = jobs[j];
    const SceneObject& object = *job.object;
    const std::string who =
        scenes.size() == 1 ? object.name : fmt::format("{}/{}", job.scene->name, object.name);
    bar->label(fmt::format("{} / {}", who, toString(job.inputs.pressure)));
    const PushCacheEntry e = database.entry(job.inputs);
    bar->clear();
    if (!e.table) {
      spdlog::error("{}: {}", who, e.diagnostic);
      return toInt(ExitCode::kInternalError);
    }
    const bool fresh =
        e.outcome == PushCacheOutcome::kBuilt || e.outcome == PushCacheOutcome::kRebuilt;
    (fresh ? built : reused) += 1;
    bytes += static_cast<double>(e.table->bytes().size());
    std::cout << fmt::format(
        "  {:<8} {} ({}), {}, mu {:g}: {} rows in contact, {:.2f} MB, {:.2f} s{}\n",
        toString(e.outcome), who, describe(object), toString(job.inputs.pressure),
        job.inputs.friction, e.table->rowsInContact(), e.table->bytes().size() / 1e6, e.seconds,
        e.file.empty() ? "" : " -> " + e.file.filename().string());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << fmt::format("precompute: {} ({} built, {} reused), {:.1f} MB, {:.2f} s, {}\n",
                           counted(built + reused, "table"), built, reused, bytes / 1e6, seconds,
                           counted(options.threads, "thread"));
  return toInt(ExitCode::kSuccess);
}

}  // namespace

void registerPrecomputeCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand(
      "precompute",
      "Build the push tables scenes need (every object x pressure distribution), once per "
      "distinct table; several scenes, folders of them and shards for a cluster");
  addVersionFlag(*command);
  auto options = std::make_shared<PrecomputeOptions>();
  command
      ->add_option("SCENE", options->scenes,
                   "Scene files (YAML), or folders whose .yaml and .yml files are scenes")
      ->required();
  command->add_option("--cache", options->cache,
                      "Cache directory (default: $CLUTTERPLAN_CACHE_DIR, else "
                      "$XDG_CACHE_HOME/clutterplan, else ~/.cache/clutterplan)");
  addThreadsOption(*command, options->threads,
                   "Worker threads for the simulation (default: every hardware thread)");
  addShardOption(*command, options->shard,
                 "Build only part K of N of the distinct tables (table j when j mod N = K - 1), "
                 "for shards sharing one cache directory");
  command->add_flag("--no-progress", options->noProgress, "No progress bar on stderr");
  command->callback([&action, options] { action = [options] { return runPrecompute(*options); }; });
}

}  // namespace clutterplan::app
