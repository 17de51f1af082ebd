#pragma once
// A one-line progress bar on stderr, redrawn in place; only on a terminal, not under CI.
#include <cstddef>
#include <string>

namespace clutterplan::app {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}

  /// True when a bar should be drawn: not --no-progress, stderr is a TTY, $CI is unset or empty.
  static bool wanted(bool noProgress);

  void label(std::string text) { label_ = std::move(text); }
  /// Redraws when the percentage changed.
  void update(std::size_t done, std::size_t total);
  /// Erases the bar (before other output on stderr).
  void clear();

 private:
  bool enabled_;
  std::string label_;
  int lastPercent_ = -1;
};

}  // namespace clutterplan::app
