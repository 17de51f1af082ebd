#pragma once
// `--shard K/N`, the same on bench and precompute: part K of N, taking item i when
// i mod N = K - 1 (docs/benchmarks.md, "Sharding").
#include <CLI/CLI.hpp>

#include <cstddef>
#include <optional>
#include <string>

namespace clutterplan::app {

/// Part `index + 1` of `count`.
struct Shard {
  int index = 0;  ///< 0-based, below count
  int count = 1;  ///< parts in all

  /// Whether item `i` of the whole list is this part's.
  bool owns(std::size_t i) const {
    return i % static_cast<std::size_t>(count) == static_cast<std::size_t>(index);
  }
};

/// "K/N" with 1 <= K <= N <= 100000 as a shard, or nullopt.
std::optional<Shard> parseShard(const std::string& text);

/// Adds `--shard K/N` to `command`, filling `text` (empty: not given); a value that is not K/N is
/// a usage error.
CLI::Option* addShardOption(CLI::App& command, std::string& text, const std::string& description);

}  // namespace clutterplan::app
