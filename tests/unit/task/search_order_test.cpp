// expandedAfter: the order in which the task planner expands its states.
#include "task/search_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <queue>
#include <vector>

namespace clutterplan::detail {
namespace {

// Greedy on the estimate: a state with fewer objects still to be moved comes first, however
// many actions it took. In A*'s order (actions plus the estimate) the shallow state below would
// come first, and a lane that needs six cylinders cleared would wait behind every state of three
// or four actions that looks as close.
TEST(SearchOrder, FewerObjectsStillToMoveFirstHoweverManyActions) {
  const StateRank deep{1, 5, 3.0, 9};
  const StateRank shallow{3, 1, 0.5, 2};
  EXPECT_TRUE(expandedAfter(shallow, deep));
  EXPECT_FALSE(expandedAfter(deep, shallow));
}

// Then fewest actions, then least travel, then the first made.
TEST(SearchOrder, TiesGoToFewerActionsThenLessTravelThenTheFirstMade) {
  EXPECT_TRUE(expandedAfter({2, 3, 0.1, 1}, {2, 2, 9.0, 8}));
  EXPECT_TRUE(expandedAfter({2, 2, 1.5, 1}, {2, 2, 1.0, 8}));
  EXPECT_TRUE(expandedAfter({2, 2, 1.0, 8}, {2, 2, 1.0, 1}));
  EXPECT_FALSE(expandedAfter({2, 2, 1.0, 1}, {2, 2, 1.0, 1}));  // a strict order
}

// As a priority queue orders them (the planner's open states): the best on top.
TEST(SearchOrder, APriorityQueueGivesTheBestFirst) {
  struct Later {
    bool operator()(const StateRank& a, const StateRank& b) const { return expandedAfter(a, b); }
  };
  std::priority_queue<StateRank, std::vector<StateRank>, Later> open;
  for (const StateRank& r : std::vector<StateRank>{
           {2, 1, 0.4, 1}, {0, 6, 4.0, 2}, {1, 2, 1.0, 3}, {1, 2, 0.8, 4}, {3, 0, 0.0, 0}}) {
    open.push(r);
  }
  std::vector<long> ids;
  while (!open.empty()) {
    ids.push_back(open.top().id);
    open.pop();
  }
  EXPECT_EQ(ids, (std::vector<long>{2, 4, 3, 1, 0}));
}

}  // namespace
}  // namespace clutterplan::detail
