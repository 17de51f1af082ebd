#include "shard_option.hpp"

#include <fmt/format.h>

#include <exception>

namespace clutterplan::app {

std::optional<Shard> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  try {
    std::size_t used = 0;
    const int k = std::stoi(text.substr(0, slash), &used);
    if (used != slash) return std::nullopt;
    const std::string rest = text.substr(slash + 1);
    const int n = std::stoi(rest, &used);
    if (used != rest.size() || n < 1 || n > 100000 || k < 1 || k > n) return std::nullopt;
    return Shard{k - 1, n};
  } catch (const std::exception&) {  // not a number, or out of int's range
    return std::nullopt;
  }
}

CLI::Option* addShardOption(CLI::App& command, std::string& text, const std::string& description) {
  return command.add_option("--shard", text, description)->check([](const std::string& value) {
    return parseShard(value)
               ? std::string()
               : fmt::format("expected K/N with 1 <= K <= N (e.g. 2/4), got '{}'", value);
  });
}

}  // namespace clutterplan::app
