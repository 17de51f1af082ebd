#pragma once
// The hook behind `bench --check`: replaying each planned grasp with a cross-checker plugin
// (the Box2D checker) gives the check columns of runs.csv and the rows of checks.csv.
#include <optional>
#include <string>

#include "clutterplan/experiments/bench_runner.hpp"
#include "clutterplan/planning/grasp_check.hpp"
#include "clutterplan/planning/perturbation_check.hpp"
#include "clutterplan/planning/plugin.hpp"

namespace clutterplan::app {

/// The check for `bench --check`: checker `name` from `registry` with its default parameters,
/// comparing within `tolerance`; nullopt when no such checker is loaded. The function returned is
/// called concurrently from the benchmark's worker threads (each replay builds its own world).
/// With perturbation.draws > 0, each plan is also replayed on that many draws of the true poses
/// (checkUnderPerturbation), seeded by perturbation.seed mixed with the scene's planner.seed.
std::optional<BenchCheck> benchCheckFrom(const PluginRegistry& registry, const std::string& name,
                                         const CheckTolerance& tolerance,
                                         const PerturbationOptions& perturbation);

}  // namespace clutterplan::app
