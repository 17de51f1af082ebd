#pragma once
// A shard's part of a benchmark (`bench --shard K/N`) as a file, and the merge of every part into
// the result of one run (`bench --merge DIR...`), so that thousands of scenes can run on a
// cluster and still give one runs.csv, summary.md and bench.log (docs/benchmarks.md, "Sharding").
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/experiments/bench_runner.hpp"
#include "clutterplan/experiments/bench_summary.hpp"

namespace clutterplan {

/// What a shard ran and how: everything the merged outputs need from it.
struct BenchPart {
  BenchResult result;           ///< the shard's scenes and runs (BenchResult::shard says which)
  BenchSummaryContext summary;  ///< its command without `--shard`, machine, times, cost
  std::string host;             ///< the machine's host name (bench.log)
};

/// The version of the part file's JSON (`schema_version`); a reader refuses any other.
inline constexpr int kBenchPartSchemaVersion = 1;

/// The part as one JSON document (`bench-part.json`): every count, verdict and error of every
/// run, written exactly (doubles round-trip), so that the merge reproduces a single run.
CLUTTERPLAN_API std::string benchPartJson(const BenchPart& part);

/// Reads a part written by benchPartJson. Throws InvalidArgument naming `file` and what is wrong
/// (not JSON, another schema version, a missing or mistyped field).
CLUTTERPLAN_API BenchPart readBenchPart(const std::string& text, const std::string& file);

/// Every shard of one benchmark as the result of a single run: scenes and runs in scene order,
/// preparation and run times summed, the context of the first part with the times summed and the
/// peak memory the largest. Throws InvalidArgument when the parts do not belong together (another
/// command, version or shard count), a shard is missing or given twice, or their scenes do not
/// make up the whole benchmark.
CLUTTERPLAN_API BenchPart mergeBenchParts(std::vector<BenchPart> parts);

}  // namespace clutterplan
