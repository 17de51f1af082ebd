#pragma once
// runs.csv: one row per scene × primitive of a benchmark (docs/benchmarks.md gives the schema).
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/experiments/bench_runner.hpp"

namespace clutterplan {

/// The header's columns: the seven first, then the details; `check_target_grasped`,
/// `check_agrees`, `perturbed_draws` and `perturbed_succeeded` only when the result was checked,
/// `engine_feasible`, `accepted_wrongly` and `missed` only with the differential check.
CLUTTERPLAN_API std::vector<std::string> benchCsvColumns(bool checked, bool differential = false);

/// The whole file, header included. Complexity is `inf` when static_grasp found nothing and
/// empty when there was no complexity primitive; check cells are empty for runs without a plan.
CLUTTERPLAN_API std::string benchRunsCsv(const BenchResult& result);

}  // namespace clutterplan
