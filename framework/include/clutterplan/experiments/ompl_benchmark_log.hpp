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
  std::string name;  ///< one word
  std::string type;  ///< the SQL type, e.g. "REAL"
};

/// One planner's block: its common properties and one row per run.
struct OmplLogPlanner {
  std::string name;                                         ///< one word
  std::vector<std::pair<std::string, std::string>> common;  ///< "name TYPE" and value
  /// One row per run, one value per run property ("" for none; OMPL reads it as NULL).
  std::vector<std::vector<std::string>> runs;
};

/// One experiment, everything omplBenchmarkLog writes.
struct OmplLogExperiment {
  std::string library = "clutterplan";  ///< first line: `<library> version <version>`
  std::string version;                  ///< the library's version, on the first line
  std::string name;                     ///< one word
  /// An experiment property and its value.
  struct Property {
    OmplLogProperty property;  ///< name and type
    std::string value;         ///< as written; no "; " or line break
  };
  std::vector<Property> properties;     ///< experiment properties
  std::string host;                     ///< one word
  std::string startTime;                ///< ISO 8601
  std::string setup;                    ///< free text (the <<<| |>>> block)
  std::string cpuInfo;                  ///< free text, optional block
  std::uint64_t seed = 0;               ///< the experiment's random seed
  double timeLimitS = 0.0;              ///< time limit per run [s]
  double memoryLimitMB = 0.0;           ///< memory limit per run [MB]
  int runsPerPlanner = 0;               ///< runs of each planner
  double totalSeconds = 0.0;            ///< time spent collecting the data [s]
  /// Enumerations: name, then the description of value 0, 1, …
  std::vector<std::pair<std::string, std::vector<std::string>>> enums;
  std::vector<OmplLogProperty> runProperties;  ///< the same for every planner
  std::vector<OmplLogPlanner> planners;        ///< one block each, in this order
};

/// The log text. Throws InvalidArgument when a name or the host is empty or not one word (common
/// properties' names excepted: they are "name TYPE"), a run has the wrong number of values, or a
/// value contains "; " or a line break (the format cannot hold them).
CLUTTERPLAN_API std::string omplBenchmarkLog(const OmplLogExperiment& experiment);

/// What a benchmark log needs beyond the result: where and when it ran.
struct BenchLogContext {
  std::string version;         ///< clutterplan's version (frameworkVersion())
  std::string host;            ///< host name, one word; empty: "UNKNOWN"
  std::string startTime;       ///< ISO 8601, e.g. utcTimestamp()
  std::string cpuInfo;         ///< free text, e.g. MachineInfo::describe()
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
