#include "blocker_order.hpp"

#include <algorithm>
#include <limits>
#include <tuple>
#include <utility>

namespace clutterplan::detail {

std::vector<std::size_t> laneOrder(const std::vector<Lane>& lanes,
                                   const std::map<std::size_t, std::vector<int>>& blockedBy) {
  // Per object, its best lane: (objects in it, its place from the outside there).
  std::map<std::size_t, std::pair<std::size_t, std::size_t>> best;
  for (const Lane& lane : lanes) {
    for (std::size_t k = 0; k < lane.size(); ++k) {
      const auto [it, added] = best.try_emplace(lane[k], lane.size(), k);
      if (!added) it->second = std::min(it->second, std::pair{lane.size(), k});
    }
  }
  constexpr auto kNone = std::numeric_limits<std::size_t>::max();
  auto key = [&](std::size_t object) {
    const auto it = best.find(object);
    const auto lane = it == best.end() ? std::pair{kNone, kNone} : it->second;
    return std::tuple{lane.first, lane.second, -static_cast<long>(blockedBy.at(object).size())};
  };
  std::vector<std::size_t> out;
  for (const auto& entry : blockedBy) out.push_back(entry.first);  // ascending
  std::stable_sort(out.begin(), out.end(),
                   [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  return out;
}

}  // namespace clutterplan::detail
