#include "push_model_options.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>

#include "clutterplan/pushdb/cached_push_model.hpp"

namespace clutterplan::app {

std::shared_ptr<PushModelOptions> addPushModelOptions(CLI::App& command) {
  auto options = std::make_shared<PushModelOptions>();
  command.add_option("--cache", options->cache,
                     "Push database directory (default: $CLUTTERPLAN_CACHE_DIR, else "
                     "$XDG_CACHE_HOME/clutterplan, else ~/.cache/clutterplan)");
  command.add_flag("--no-cache", options->noCache,
                   "Simulate every push with the engine instead of the pre-computed database");
  return options;
}

namespace {

std::unique_ptr<PushDatabase> openDatabase(const PushModelOptions& options) {
  PushBuildOptions build;
  build.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::make_unique<PushDatabase>(
      options.cache.empty() ? defaultPushCacheDir() : std::filesystem::path(options.cache),
      PushGridSpec{}, build);
}

std::shared_ptr<const ObjectPushModel> loadModel(PushDatabase& database, const Scene& scene,
                                                 PushModelStats* stats) {
  auto model = std::make_shared<CachedPushModel>(scene, database);
  for (const auto& item : model->tables().items) {
    const auto outcome = item.entry.outcome;
    const bool built = outcome == PushCacheOutcome::kBuilt || outcome == PushCacheOutcome::kRebuilt;
    if (built) {
      spdlog::info("push database: built '{}' ({}) in {:.2f} s", item.object,
                   toString(item.pressure), item.entry.seconds);
    } else {
      spdlog::debug("push database: {} '{}' ({})", toString(outcome), item.object,
                    toString(item.pressure));
    }
    if (!stats) continue;
    if (std::find(stats->tables.begin(), stats->tables.end(), item.entry.table) ==
        stats->tables.end()) {
      stats->tables.push_back(item.entry.table);
    }
    if (built) {
      ++stats->built;
      stats->buildSeconds += item.entry.seconds;
    } else if (outcome == PushCacheOutcome::kLoaded) {
      ++stats->loaded;
      stats->loadSeconds += item.entry.seconds;
    } else {
      ++stats->shared;
    }
  }
  return model;
}

}  // namespace

std::string PushModelStats::describe() const {
  std::string out = fmt::format("{} tables built in {:.2f} s, {} loaded from the cache in {:.2f} s",
                                built, buildSeconds, loaded, loadSeconds);
  std::size_t rows = 0;
  double seconds = 0.0;
  for (const auto& table : tables) {
    rows += table->refinedRowsMade();
    seconds += table->refinedRowSeconds();
  }
  if (rows > 0) {
    out += fmt::format("; {} refined rows simulated by the lookups in {:.2f} s", rows, seconds);
  }
  return out;
}

std::function<std::shared_ptr<const ObjectPushModel>(const Scene&)> makePushModelFactory(
    const PushModelOptions& options, std::shared_ptr<PushModelStats> stats) {
  if (options.noCache) {
    return [](const Scene&) -> std::shared_ptr<const ObjectPushModel> {
      return std::make_shared<DirectPushModel>();
    };
  }
  std::shared_ptr<PushDatabase> database = openDatabase(options);
  return [database, stats](const Scene& scene) { return loadModel(*database, scene, stats.get()); };
}

std::shared_ptr<const ObjectPushModel> makePushModel(const PushModelOptions& options,
                                                     const Scene& scene) {
  if (options.noCache) return std::make_shared<DirectPushModel>();
  auto database = openDatabase(options);
  return loadModel(*database, scene, nullptr);
}

}  // namespace clutterplan::app
