#include "threads_option.hpp"

#include <algorithm>
#include <thread>

namespace clutterplan::app {

int allHardwareThreads() {
  return std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, kMaxThreads);
}

CLI::Option* addThreadsOption(CLI::App& command, int& threads, const std::string& description) {
  return command.add_option("--threads", threads, description)
      ->check(CLI::Range(1, kMaxThreads))
      ->capture_default_str();
}

}  // namespace clutterplan::app
