#pragma once
// Progress of long work on stderr: a one-line bar redrawn in place on a terminal; elsewhere (a
// log file, CI) a plain line at most every kLineInterval seconds, so that a long run is seen to
// be alive without flooding its log.
#include <chrono>
#include <cstddef>
#include <string>

namespace clutterplan::app {

enum class ProgressMode {
  kOff,       // --no-progress
  kTerminal,  // stderr is a terminal and $CI is unset: the bar
  kLines,     // otherwise: "progress: 40% (12/30) label" lines, at a low rate
};

class ProgressBar {
 public:
  /// Seconds between two lines in ProgressMode::kLines (none before the first interval), unless
  /// $CLUTTERPLAN_PROGRESS_INTERVAL gives another number of seconds (≥ 0).
  static constexpr double kLineInterval = 10.0;

  explicit ProgressBar(ProgressMode mode);

  /// kOff with --no-progress; kTerminal when stderr is a TTY and $CI is unset or empty; else
  /// kLines.
  static ProgressMode wanted(bool noProgress);

  void label(std::string text) { label_ = std::move(text); }
  /// Redraws when the percentage changed (kTerminal), or prints a line when the interval has
  /// passed (kLines).
  void update(std::size_t done, std::size_t total);
  /// Erases the bar (before other output on stderr).
  void clear();

 private:
  ProgressMode mode_;
  std::string label_;
  int lastPercent_ = -1;
  double interval_ = kLineInterval;
  std::chrono::steady_clock::time_point lastLine_;
};

}  // namespace clutterplan::app
