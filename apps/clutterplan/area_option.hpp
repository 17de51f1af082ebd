#pragma once
// The `--area XxY` option of the scene-generating commands.
#include <optional>
#include <string>
#include <utility>

namespace clutterplan::app {

/// "0.4x0.5" → (0.4, 0.5); nullopt unless both are positive numbers.
std::optional<std::pair<double, double>> parseArea(const std::string& text);

/// CLI11 validator text: empty when `text` parses.
std::string checkArea(const std::string& text);

}  // namespace clutterplan::app
