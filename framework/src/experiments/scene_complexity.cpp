#include "clutterplan/experiments/scene_complexity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "clutterplan/core/error.hpp"

namespace clutterplan {

double sceneComplexity(int staticGraspsFound) {
  if (staticGraspsFound < 0) {
    throw InvalidArgument(fmt::format("a grasp count cannot be negative, got {}", staticGraspsFound));
  }
  if (staticGraspsFound == 0) return std::numeric_limits<double>::infinity();
  return 1.0 / static_cast<double>(staticGraspsFound);
}

std::vector<std::size_t> orderByComplexity(const std::vector<double>& complexity) {
  std::vector<std::size_t> order(complexity.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return complexity[a] < complexity[b]; });
  return order;
}

}  // namespace clutterplan
