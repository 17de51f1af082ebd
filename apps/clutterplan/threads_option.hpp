#pragma once
// `--threads N`, the same on every command: 1 to kMaxThreads. Results never depend on it
// (docs/hardening.md, "Determinism"); only the default differs by what a command measures.
#include <CLI/CLI.hpp>

#include <string>

namespace clutterplan::app {

inline constexpr int kMaxThreads = 256;

/// The machine's hardware threads (at least 1, at most kMaxThreads): the default where only
/// throughput matters (plan, precompute).
int allHardwareThreads();

/// Adds `--threads` to `command`, filling `threads` (whose value is the default shown).
CLI::Option* addThreadsOption(CLI::App& command, int& threads, const std::string& description);

}  // namespace clutterplan::app
