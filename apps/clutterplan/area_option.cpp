#include "area_option.hpp"

#include <exception>

namespace clutterplan::app {

std::optional<std::pair<double, double>> parseArea(const std::string& text) {
  const auto cut = text.find('x');
  if (cut == std::string::npos) return std::nullopt;
  try {
    std::size_t used = 0;
    const double x = std::stod(text.substr(0, cut), &used);
    if (used != cut) return std::nullopt;
    const std::string rest = text.substr(cut + 1);
    const double y = std::stod(rest, &used);
    if (used != rest.size() || !(x > 0) || !(y > 0)) return std::nullopt;
    return std::make_pair(x, y);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string checkArea(const std::string& text) {
  return parseArea(text) ? std::string() : std::string("expected XxY with positive metres, e.g. 0.4x0.5");
}

}  // namespace clutterplan::app
