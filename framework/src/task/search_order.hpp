#pragma once
// The order in which the task planner expands its scene states (docs/task-planner.md, "Greedy,
// not shortest first"). Private to the task layer.
#include <cstddef>

namespace clutterplan::detail {

/// What a state is ranked by.
struct StateRank {
  int toClear = 0;          ///< objects estimated still to be moved before a grasp
  std::size_t actions = 0;  ///< actions so far
  double travel = 0.0;      ///< hand travel so far [m]
  long id = 0;              ///< creation order
};

/// Whether `a` is expanded after `b`: fewest objects estimated still to be moved first (greedy
/// on the estimate: the search follows one lane down to its grasp), then fewest actions, then
/// least travel, then first made.
inline bool expandedAfter(const StateRank& a, const StateRank& b) {
  if (a.toClear != b.toClear) return a.toClear > b.toClear;
  if (a.actions != b.actions) return a.actions > b.actions;
  if (a.travel != b.travel) return a.travel > b.travel;
  return a.id > b.id;
}

}  // namespace clutterplan::detail
