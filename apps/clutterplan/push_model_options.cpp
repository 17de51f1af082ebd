#include "push_model_options.hpp"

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

std::shared_ptr<const ObjectPushModel> makePushModel(const PushModelOptions& options, const Scene& scene) {
  if (options.noCache) return std::make_shared<DirectPushModel>();
  PushBuildOptions build;
  build.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  PushDatabase database(options.cache.empty() ? defaultPushCacheDir() : std::filesystem::path(options.cache),
                        PushGridSpec{}, build);
  auto model = std::make_shared<CachedPushModel>(scene, database);
  for (const auto& item : model->tables().items) {
    const bool built = item.entry.outcome == PushCacheOutcome::kBuilt ||
                       item.entry.outcome == PushCacheOutcome::kRebuilt;
    if (built) {
      spdlog::info("push database: built '{}' ({}) in {:.2f} s", item.object, toString(item.pressure),
                   item.entry.seconds);
    } else {
      spdlog::debug("push database: {} '{}' ({})", toString(item.entry.outcome), item.object,
                    toString(item.pressure));
    }
  }
  return model;
}

}  // namespace clutterplan::app
