#include "progress_bar.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace clutterplan::app {

bool ProgressBar::wanted(bool noProgress) {
  const char* ci = std::getenv("CI");
  return !noProgress && ::isatty(STDERR_FILENO) != 0 && (ci == nullptr || *ci == '\0');
}

void ProgressBar::update(std::size_t done, std::size_t total) {
  if (!enabled_ || total == 0) return;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(kWidth * done / total);
  const int percent = static_cast<int>(100 * done / total);
  if (percent == lastPercent_) return;
  lastPercent_ = percent;
  std::fprintf(stderr, "\r[%s%s] %3d%% %s", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, ' ').c_str(), percent, label_.c_str());
  std::fflush(stderr);
}

void ProgressBar::clear() {
  if (!enabled_ || lastPercent_ < 0) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  lastPercent_ = -1;
}

}  // namespace clutterplan::app
