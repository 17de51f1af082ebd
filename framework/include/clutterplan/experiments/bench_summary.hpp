#pragma once
// summary.md of a benchmark: the paper's Table I beside ours, grasps found and scenes solved
// (overall and on the most complex scenes), whether the paper's ordering holds, rejection
// reasons, and what the run cost.
#include <cstdint>
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/experiments/bench_runner.hpp"

namespace clutterplan {

struct BenchSummaryContext {
  std::string command;             ///< how it was run, quoted verbatim
  std::string machine;             ///< e.g. MachineInfo::describe()
  std::string startTime;
  std::string version;
  std::string precomputation;      ///< what building the push tables took (one line), or empty
  double totalSeconds = 0.0;       ///< the whole command, wall time
  std::uint64_t peakResidentBytes = 0;
  std::size_t mostComplex = 60;    ///< the paper's figures show the 60 most complex of 100
};

CLUTTERPLAN_API std::string benchSummaryMarkdown(const BenchResult& result,
                                                 const BenchSummaryContext& context);

}  // namespace clutterplan
