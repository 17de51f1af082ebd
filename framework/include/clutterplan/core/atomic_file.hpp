#pragma once
#include <filesystem>
#include <string_view>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// Writes `content` to a temporary file beside `path`, flushes it to disk and renames it over
/// `path`, so readers see either the old file or the whole new one, never a half-written file.
/// Where `path` is a symbolic link to a regular file, the file it points to is replaced (the link
/// stays). A character device or a FIFO (/dev/null, /dev/stdout, a pipe) is written directly,
/// never replaced; any other kind of file (a directory, a socket) is refused. Throws
/// std::system_error (with the path in its message) on failure; the temporary is removed.
CLUTTERPLAN_API void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

/// Removes the temporaries writeFileAtomically left in `dir` (".NAME.tmp.PID.N") whose writer,
/// process PID, is no longer alive: an interrupted run's leftovers. A live writer's are spared.
/// Returns how many were removed; a missing or unreadable directory removes none.
CLUTTERPLAN_API int removeStaleTemporaries(const std::filesystem::path& dir);

}  // namespace clutterplan
