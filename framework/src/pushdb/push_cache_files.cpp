#include "clutterplan/pushdb/push_cache_files.hpp"

#include <algorithm>
#include <string>

#include "clutterplan/core/atomic_file.hpp"

namespace clutterplan {
namespace {

bool isTable(const std::filesystem::directory_entry& entry) {
  std::error_code ec;
  return entry.path().extension() == ".cpdb" && entry.is_regular_file(ec);
}

bool isRefinedRows(const std::filesystem::directory_entry& entry) {
  std::error_code ec;
  return entry.path().extension() == ".cpdr" && entry.is_regular_file(ec);
}

bool isTemporary(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  return !name.empty() && name[0] == '.' && name.find(".tmp.") != std::string::npos;
}

// A file time as a system-clock time (C++20's clock_cast is not in GCC 12).
std::chrono::system_clock::time_point toSystemTime(std::filesystem::file_time_type t) {
  return std::chrono::time_point_cast<std::chrono::system_clock::duration>(
      t - std::filesystem::file_time_type::clock::now() + std::chrono::system_clock::now());
}

}  // namespace

PushCacheInfo inspectPushCache(const std::filesystem::path& dir) {
  PushCacheInfo info;
  info.dir = dir;
  std::error_code ec;
  info.exists = std::filesystem::is_directory(dir, ec);
  if (!info.exists) return info;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (isTemporary(entry.path())) {
      ++info.temporaries;
      continue;
    }
    if (isRefinedRows(entry)) {
      ++info.refinedFiles;
      info.refinedBytes += entry.file_size(ec);
      continue;
    }
    if (!isTable(entry)) continue;
    ++info.tables;
    info.bytes += entry.file_size(ec);
    const auto used = toSystemTime(entry.last_write_time(ec));
    info.oldestUse = info.oldestUse ? std::min(*info.oldestUse, used) : used;
    info.newestUse = info.newestUse ? std::max(*info.newestUse, used) : used;
  }
  return info;
}

PushCacheCleaning cleanPushCache(const std::filesystem::path& dir, std::chrono::seconds olderThan) {
  PushCacheCleaning out;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return out;
  const auto now = std::chrono::system_clock::now();
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!isTable(entry)) continue;
    const auto used = toSystemTime(entry.last_write_time(ec));
    if (olderThan.count() > 0 && now - used <= olderThan) {
      ++out.kept;
      continue;
    }
    const auto size = entry.file_size(ec);
    if (std::filesystem::remove(entry.path(), ec)) {
      ++out.removed;
      out.bytes += size;
    }
  }
  // Refined rows go with their table.
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!isRefinedRows(entry)) continue;
    std::filesystem::path table = entry.path();
    table.replace_extension(".cpdb");
    if (std::filesystem::exists(table, ec)) continue;
    const auto size = entry.file_size(ec);
    if (std::filesystem::remove(entry.path(), ec)) out.bytes += size;
  }
  out.temporaries = removeStaleTemporaries(dir);
  return out;
}

void markPushTableUsed(const std::filesystem::path& file) {
  std::error_code ec;
  std::filesystem::last_write_time(file, std::filesystem::file_time_type::clock::now(), ec);
}

}  // namespace clutterplan
