#pragma once
// The order in which the task planner tries to move the objects that block the target's grasps:
// the objects of the shortest lane first, each lane from the outside in. Private to the task
// layer.
#include <cstddef>
#include <map>
#include <vector>

namespace clutterplan::detail {

/// A blocked grasp's lane: the objects in its way (those its evaluation named and those in its
/// corridor to the outside), the one nearest the outside first.
using Lane = std::vector<std::size_t>;

/// The blockers (the keys of `blockedBy`: object → the grasps it blocks) ranked by their best
/// lane: fewest objects in it first, then their place in it from the outside, then the most
/// grasps blocked, then the object's index. An object in no lane comes after every one in one.
std::vector<std::size_t> laneOrder(const std::vector<Lane>& lanes,
                                   const std::map<std::size_t, std::vector<int>>& blockedBy);

}  // namespace clutterplan::detail
