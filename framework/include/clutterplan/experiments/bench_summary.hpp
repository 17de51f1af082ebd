#pragma once
// summary.md of a benchmark: the paper's Table I beside ours, grasps found and scenes solved
// (overall and on the most complex scenes), whether the paper's ordering holds, rejection
// reasons, and what the run cost.
#include <cstdint>
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/experiments/bench_runner.hpp"

namespace clutterplan {

/// What summary.md states beyond the result: how, where and when the benchmark ran, and its cost.
struct BenchSummaryContext {
  std::string command;             ///< how it was run, quoted verbatim
  std::string machine;             ///< e.g. MachineInfo::describe()
  std::string startTime;           ///< when it started, e.g. utcTimestamp()
  std::string version;             ///< clutterplan's version (frameworkVersion())
  std::string precomputation;      ///< what building the push tables took (one line), or empty
  double totalSeconds = 0.0;       ///< the whole command, wall time
  std::uint64_t peakResidentBytes = 0;  ///< peak resident set size in bytes (peakResidentBytes())
  std::size_t mostComplex = 60;    ///< the paper's figures show the 60 most complex of 100
};

/// summary.md as text: Table I, grasps found, the paper's ordering, rejections, push predictions,
/// the differential check when it ran, and the cost.
CLUTTERPLAN_API std::string benchSummaryMarkdown(const BenchResult& result,
                                                 const BenchSummaryContext& context);

}  // namespace clutterplan
