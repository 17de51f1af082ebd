#pragma once
// How commands that predict pushes get their predictions: the pre-computed database (the
// default) or the engine directly (--no-cache).
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/pushdb/push_table.hpp"

namespace clutterplan::app {

struct PushModelOptions {
  std::string cache;     // --cache DIR; empty: the default cache directory
  bool noCache = false;  // --no-cache: simulate every push directly
};

std::shared_ptr<PushModelOptions> addPushModelOptions(CLI::App& command);

/// What loading push tables for many scenes did.
struct PushModelStats {
  int built = 0;   // simulated now (the pre-computation)
  int loaded = 0;  // read from the cache directory
  int shared = 0;  // already in memory for an earlier scene
  double buildSeconds = 0.0;
  double loadSeconds = 0.0;
  std::vector<std::shared_ptr<const PushTable>> tables;  // each table once, for its refined rows
  /// "N tables built in X s, M loaded from the cache in Y s", then the refined rows the lookups
  /// have simulated so far, if any ("; R refined rows simulated by the lookups in Z s").
  std::string describe() const;
};

/// Push models for many scenes that share one database, so a table is loaded or built once
/// (not once per scene); the factory adds to `stats`. Not thread-safe: call it from one thread.
std::function<std::shared_ptr<const ObjectPushModel>(const Scene&)> makePushModelFactory(
    const PushModelOptions& options, std::shared_ptr<PushModelStats> stats);

/// The push model the options ask for, for `scene`: the database (tables loaded, or built and
/// cached, for every object and pressure distribution) or the engine.
std::shared_ptr<const ObjectPushModel> makePushModel(const PushModelOptions& options,
                                                     const Scene& scene);

}  // namespace clutterplan::app
