#pragma once
#include <filesystem>
#include <string_view>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// Writes `content` to a temporary file beside `path`, flushes it to disk and renames it over
/// `path`, so readers see either the old file or the whole new one, never a half-written file.
/// Throws std::system_error (with the path in its message) on failure; the temporary is removed.
CLUTTERPLAN_API void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace clutterplan
