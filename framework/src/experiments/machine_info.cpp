#include "clutterplan/experiments/machine_info.hpp"

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <array>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>

namespace clutterplan {
namespace {

// The value after "key:" on the first line of `file` that starts with key.
std::string procValue(const char* file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const auto start = line.find_first_not_of(" \t", colon + 1);
    return start == std::string::npos ? "" : line.substr(start);
  }
  return "";
}

}  // namespace

std::string MachineInfo::describe() const {
  std::string text = fmt::format("{} × {}", logicalCpus, cpu);
  if (memoryBytes > 0) text += fmt::format(", {:.1f} GiB", static_cast<double>(memoryBytes) / (1u << 30));
  return text;
}

MachineInfo currentMachine() {
  MachineInfo info;
  std::array<char, 256> host{};
  if (::gethostname(host.data(), host.size() - 1) == 0) info.host = host.data();
  info.cpu = procValue("/proc/cpuinfo", "model name");
  if (info.cpu.empty()) info.cpu = "unknown CPU";
  info.logicalCpus = std::thread::hardware_concurrency();
  const std::string kib = procValue("/proc/meminfo", "MemTotal");  // "24576000 kB"
  if (!kib.empty()) info.memoryBytes = std::stoull(kib) * 1024u;
  return info;
}

std::uint64_t peakResidentBytes() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024u;  // Linux reports KiB
}

std::string utcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  std::array<char, 32> text{};
  std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text.data();
}

}  // namespace clutterplan
