#pragma once
// Scene complexity as the paper's Section III defines it: the inverse of the number of grasps
// the static-grasp planner finds when it evaluates every candidate. The fewer grasps that need
// no push at all, the more cluttered and constrained the target's surroundings.
#include <cstddef>
#include <vector>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// 1 / staticGraspsFound; +infinity when static_grasp finds none (the most complex scenes).
/// Throws InvalidArgument for a negative count.
CLUTTERPLAN_API double sceneComplexity(int staticGraspsFound);

/// Indices of `complexity` from the least to the most complex; equal complexities (e.g. every
/// scene where static_grasp finds nothing) keep index order, so the order is reproducible.
CLUTTERPLAN_API std::vector<std::size_t> orderByComplexity(const std::vector<double>& complexity);

}  // namespace clutterplan
