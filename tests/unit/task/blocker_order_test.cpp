// laneOrder: which blockers the task planner tries to move first.
#include "task/blocker_order.hpp"

#include <gtest/gtest.h>

namespace clutterplan::detail {
namespace {

std::map<std::size_t, std::vector<int>> blocking(const std::map<std::size_t, int>& counts) {
  std::map<std::size_t, std::vector<int>> out;
  for (const auto& [object, n] : counts)
    out[object] = std::vector<int>(static_cast<std::size_t>(n));
  return out;
}

// The shortest lane first, each from the outside in, however many grasps the inner ones block.
TEST(LaneOrder, ShortestLaneFirstFromTheOutsideIn) {
  const std::vector<Lane> lanes = {{7, 3, 5}, {4, 2}};
  const auto blockedBy = blocking({{2, 9}, {3, 1}, {4, 1}, {5, 8}, {7, 1}});
  EXPECT_EQ(laneOrder(lanes, blockedBy), (std::vector<std::size_t>{4, 2, 7, 3, 5}));
}

// An object in several lanes ranks by its best one; where lanes tie, the most blocking first,
// then the index; an object in no lane comes last.
TEST(LaneOrder, BestLaneThenMostBlockingThenIndex) {
  const std::vector<Lane> lanes = {{1, 6}, {6, 8, 9}, {2, 4}};
  const auto blockedBy = blocking({{1, 1}, {2, 3}, {4, 1}, {6, 2}, {8, 1}, {9, 1}, {11, 5}});
  // Lanes of 2: 1 and 2 at place 0 (2 blocks more), then 6 and 4 at place 1 (6 blocks more).
  EXPECT_EQ(laneOrder(lanes, blockedBy), (std::vector<std::size_t>{2, 1, 6, 4, 8, 9, 11}));
}

TEST(LaneOrder, WithoutLanesTheMostBlockingFirst) {
  const auto blockedBy = blocking({{0, 1}, {3, 4}, {5, 4}, {8, 2}});
  EXPECT_EQ(laneOrder({}, blockedBy), (std::vector<std::size_t>{3, 5, 8, 0}));
}

}  // namespace
}  // namespace clutterplan::detail
