#pragma once
// Process exit codes of the clutterplan app, documented in docs/cli.md.

namespace clutterplan {

/// Why the app ended, as its process exit status.
enum class ExitCode : int {
  kSuccess = 0,         ///< the command did what it was asked
  kInternalError = 1,   ///< a bug or an unexpected system failure
  kUsageError = 2,      ///< bad command line
  kInvalidInput = 3,    ///< a scene, push or plan file is invalid
  kNoFeasiblePlan = 4,  ///< the planner evaluated every candidate and none is feasible
  kCheckDisagrees = 5,  ///< the cross-checker's replay does not confirm the plan
  kInterrupted = 130,   ///< SIGINT
};

/// The process exit status of `code`.
constexpr int toInt(ExitCode code) { return static_cast<int>(code); }

}  // namespace clutterplan
