#include "progress_bar.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace clutterplan::app {

ProgressBar::ProgressBar(ProgressMode mode)
    : mode_(mode), lastLine_(std::chrono::steady_clock::now()) {
  if (const char* text = std::getenv("CLUTTERPLAN_PROGRESS_INTERVAL"); text != nullptr) {
    char* end = nullptr;
    const double seconds = std::strtod(text, &end);
    if (end != text && *end == '\0' && seconds >= 0.0 && seconds < 1e9) interval_ = seconds;
  }
}

ProgressMode ProgressBar::wanted(bool noProgress) {
  if (noProgress) return ProgressMode::kOff;
  const char* ci = std::getenv("CI");
  return ::isatty(STDERR_FILENO) != 0 && (ci == nullptr || *ci == '\0') ? ProgressMode::kTerminal
                                                                        : ProgressMode::kLines;
}

void ProgressBar::update(std::size_t done, std::size_t total) {
  if (mode_ == ProgressMode::kOff || total == 0) return;
  const int percent = static_cast<int>(100 * done / total);
  if (mode_ == ProgressMode::kLines) {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - lastLine_).count() < interval_) return;
    lastLine_ = now;
    std::fprintf(stderr, "progress: %d%% (%zu/%zu) %s\n", percent, done, total, label_.c_str());
    std::fflush(stderr);
    return;
  }
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(kWidth * done / total);
  if (percent == lastPercent_) return;
  lastPercent_ = percent;
  std::fprintf(stderr, "\r[%s%s] %3d%% %s", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, ' ').c_str(), percent, label_.c_str());
  std::fflush(stderr);
}

void ProgressBar::clear() {
  if (mode_ != ProgressMode::kTerminal || lastPercent_ < 0) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  lastPercent_ = -1;
}

}  // namespace clutterplan::app
