#pragma once
// Text from files, checked and printed safely: names must be UTF-8 without control characters,
// and anything echoed in a message is escaped so that one message stays one line.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// Why `text` is not UTF-8 text without control characters ("byte 3 is not valid UTF-8",
/// "a control character (U+000D) at byte 5"), or nullopt if it is.
CLUTTERPLAN_API std::optional<std::string> textProblem(std::string_view text);

/// `text` with control characters and bytes that are not UTF-8 written as escapes (`\r`, `\t`,
/// `\n`, `\xNN`); valid UTF-8 is kept as it is.
CLUTTERPLAN_API std::string printable(std::string_view text);

/// "1 obstacle", "2 obstacles", "0 threads": a count and its noun, plural unless it is one.
/// `plural` for nouns that do not take an "s".
CLUTTERPLAN_API std::string counted(long long count, std::string_view noun,
                                    std::string_view plural = {});

/// The candidate closest to `text` by edit distance (insertions, deletions, substitutions and
/// swaps of neighbours), if it is close enough to be a typo of it: at most a third of its
/// length, and at least one edit. For "did you mean" hints.
CLUTTERPLAN_API std::optional<std::string> closestMatch(std::string_view text,
                                                        const std::vector<std::string>& candidates);

}  // namespace clutterplan
