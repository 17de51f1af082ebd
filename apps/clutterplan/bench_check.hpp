#pragma once
// The hook behind `bench --check`: replaying each planned grasp with a cross-checker plugin
// (issue 6's Box2D checker) gives the check_target_grasped and check_agrees columns.
#include <optional>

#include "clutterplan/experiments/bench_runner.hpp"
#include "clutterplan/planning/plugin.hpp"

namespace clutterplan::app {

/// The check for `bench --check`, from the checker plugins in `registry`; nullopt when no checker
/// is available (the command then fails with "no checker plugin loaded"). The function returned
/// is called concurrently from the benchmark's worker threads.
std::optional<BenchCheck> benchCheckFrom(const PluginRegistry& registry);

}  // namespace clutterplan::app
