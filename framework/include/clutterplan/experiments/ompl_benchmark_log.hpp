#pragma once
// OMPL's benchmark log format (OMPL 1.5, doc/markdown/benchmark.md), so that
// `ompl_benchmark_statistics` and Planner Arena read our runs. A generic writer over plain
// structs, and the mapping of a clutterplan benchmark onto it: one experiment, each primitive a
// "planner", each scene a "run".
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/experiments/bench_runner.hpp"

namespace clutterplan {

/// A named, typed value; type is an SQL type as OMPL uses them: REAL, INTEGER, BOOLEAN, ENUM,
/// VARCHAR(n). Names must not contain spaces (they become SQLite columns).
struct OmplLogProperty {
  std::string name;
  std::string type;
};

struct OmplLogPlanner {
  std::string name;
  std::vector<std::pair<std::string, std::string>> common;  ///< "name TYPE" and value
  /// One row per run, one value per run property ("" for none; OMPL reads it as NULL).
  std::vector<std::vector<std::string>> runs;
};

struct OmplLogExperiment {
  std::string library = "clutterplan";  ///< first line: "<library> version <version>"
  std::string version;
  std::string name;                     ///< one word
  struct Property {
    OmplLogProperty property;
    std::string value;
  };
  std::vector<Property> properties;     ///< experiment properties
  std::string host;                     ///< one word
  std::string startTime;                ///< ISO 8601
  std::string setup;                    ///< free text (the <<<| |>>> block)
  std::string cpuInfo;                  ///< free text, optional block
  std::uint64_t seed = 0;
  double timeLimitS = 0.0;
  double memoryLimitMB = 0.0;
  int runsPerPlanner = 0;
  double totalSeconds = 0.0;
  /// Enumerations: name, then the description of value 0, 1, …
  std::vector<std::pair<std::string, std::vector<std::string>>> enums;
  std::vector<OmplLogProperty> runProperties;  ///< the same for every planner
  std::vector<OmplLogPlanner> planners;
};

/// The log text. Throws InvalidArgument when a name has a space or a run has the wrong number
/// of values, or a value contains "; " or a line break (the format cannot hold them).
CLUTTERPLAN_API std::string omplBenchmarkLog(const OmplLogExperiment& experiment);

/// What a benchmark log needs beyond the result: where and when it ran.
struct BenchLogContext {
  std::string version;
  std::string host;
  std::string startTime;
  std::string cpuInfo;
  std::string setup;           ///< e.g. the command line
  double totalSeconds = 0.0;   ///< wall time of the whole benchmark
};

/// The benchmark as an OMPL experiment. Run properties: `time` (time to the first feasible
/// grasp, s), `solved`, `status` (enum: grasp found / no feasible grasp), `time_per_evaluation`,
/// `grasps_evaluated`, `grasps_feasible`, `evaluated_to_first`, `scene`, `scene_seed`,
/// `complexity` (inf → NULL), `static_grasps`, and with a check `check_target_grasped`,
/// `check_agrees`.
CLUTTERPLAN_API OmplLogExperiment benchOmplExperiment(const BenchResult& result,
                                                      const BenchLogContext& context);

}  // namespace clutterplan
