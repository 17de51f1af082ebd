#pragma once
// `bench --scaling`: time per evaluation over objects × uncertainty samples (scaling.csv,
// scaling.md, scaling.svg).
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "plugin_options.hpp"
#include "push_model_options.hpp"

namespace clutterplan::app {

struct ScalingCommandOptions {
  bool enabled = false;
  std::vector<int> objects = {6, 12, 24, 48};
  std::vector<int> samples = {0, 5, 10, 20};
  int scenes = 3;
  std::uint64_t seed = 1;
  std::string primitive = "clutter_grasp";
};

void addScalingOptions(CLI::App& command, ScalingCommandOptions& options);

int runScalingCommand(const ScalingCommandOptions& options, const std::string& out, bool noProgress,
                      const PluginOptions& plugins, const PushModelOptions& models);

}  // namespace clutterplan::app
