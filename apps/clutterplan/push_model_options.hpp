#pragma once
// How commands that predict pushes get their predictions: the pre-computed database (the
// default) or the engine directly (--no-cache).
#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "clutterplan/mechanics/scene_push.hpp"

namespace clutterplan::app {

struct PushModelOptions {
  std::string cache;     // --cache DIR; empty: the default cache directory
  bool noCache = false;  // --no-cache: simulate every push directly
};

std::shared_ptr<PushModelOptions> addPushModelOptions(CLI::App& command);

/// The push model the options ask for, for `scene`: the database (tables loaded, or built and
/// cached, for every object and pressure distribution) or the engine.
std::shared_ptr<const ObjectPushModel> makePushModel(const PushModelOptions& options, const Scene& scene);

}  // namespace clutterplan::app
