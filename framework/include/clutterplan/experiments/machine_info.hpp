#pragma once
// Where a benchmark ran and what it cost the process: host, CPU, memory, peak resident size.
#include <cstdint>
#include <string>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// The machine a benchmark runs on, as its reports describe it.
struct CLUTTERPLAN_API MachineInfo {
  std::string host;        ///< gethostname
  std::string cpu;         ///< /proc/cpuinfo "model name", else "unknown CPU"
  unsigned logicalCpus = 0;       ///< `std::thread::hardware_concurrency()`; 0 if unknown
  std::uint64_t memoryBytes = 0;  ///< /proc/meminfo MemTotal; 0 if unknown
  /// Logical CPUs × model, then memory when known: "2 × AMD EPYC …, 23.4 GiB".
  std::string describe() const;
};

/// This machine's host name, CPU model, logical CPU count and memory.
CLUTTERPLAN_API MachineInfo currentMachine();

/// The process's peak resident set size so far (getrusage ru_maxrss), in bytes.
CLUTTERPLAN_API std::uint64_t peakResidentBytes();

/// The current time in UTC as ISO 8601, e.g. "2025-01-31T12:00:00Z".
CLUTTERPLAN_API std::string utcTimestamp();

}  // namespace clutterplan
