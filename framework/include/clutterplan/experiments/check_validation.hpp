#pragma once
// What `bench --check` adds: checks.csv (predicted vs simulated final pose of every moved object
// of every checked plan) and validation.md (the share of plans the cross-checker confirms and the
// error distribution), the report docs/validation.md quotes.
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/experiments/bench_runner.hpp"

namespace clutterplan {

/// One row per checked plan × moved object × pressure distribution: scene, primitive, object,
/// pressure, target, position_error, yaw_error_deg, yaw_checked.
CLUTTERPLAN_API std::string benchChecksCsv(const BenchResult& result);

/// Per primitive: plans checked, target grasped, agreeing, with contacts; then the distribution
/// of position and yaw errors of moved objects (all, and objects other than the target).
CLUTTERPLAN_API std::string checkValidationMarkdown(const BenchResult& result, const std::string& command);

}  // namespace clutterplan
