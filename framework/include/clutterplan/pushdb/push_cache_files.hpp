#pragma once
// The push database's files on disk, for `clutterplan cache`: what a cache directory holds, and
// removing tables nobody used for a while. A table's modification time is its last use: the
// database touches a file when it loads it (push_database.cpp).
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// What a cache directory holds (inspectPushCache()).
struct PushCacheInfo {
  /// The directory inspected.
  std::filesystem::path dir;
  bool exists = false;       ///< it is a directory; when false, the counts are zero
  int tables = 0;            ///< *.cpdb files
  std::uintmax_t bytes = 0;  ///< their total size
  int temporaries = 0;       ///< unfinished writes (".NAME.tmp.PID.N"), of live writers or not
  int refinedFiles = 0;      ///< *.cpdr files (refined rows kept beside tables)
  std::uintmax_t refinedBytes = 0;                                 ///< their total size
  std::optional<std::chrono::system_clock::time_point> oldestUse;  ///< of the tables
  std::optional<std::chrono::system_clock::time_point> newestUse;  ///< of the tables
};

/// Counts the tables in `dir`, their total size and last uses, and the unfinished writes.
CLUTTERPLAN_API PushCacheInfo inspectPushCache(const std::filesystem::path& dir);

/// What cleanPushCache() did.
struct PushCacheCleaning {
  int removed = 0;           ///< tables removed
  std::uintmax_t bytes = 0;  ///< their size, with their refined rows
  int kept = 0;              ///< tables used within the age limit
  int temporaries = 0;       ///< stale temporaries removed (their writer is gone)
};

/// Removes every table last used more than `olderThan` ago (every table for zero) with its
/// refined rows, refined rows whose table is gone, and the temporaries of writers that are no
/// longer running. Files that are not the database's are
/// left alone. Throws std::filesystem::filesystem_error only if the directory cannot be read.
CLUTTERPLAN_API PushCacheCleaning cleanPushCache(const std::filesystem::path& dir,
                                                 std::chrono::seconds olderThan);

/// Marks a table as used now (its modification time); errors are ignored (a read-only cache).
CLUTTERPLAN_API void markPushTableUsed(const std::filesystem::path& file);

}  // namespace clutterplan
