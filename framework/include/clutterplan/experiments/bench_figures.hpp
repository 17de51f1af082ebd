#pragma once
// The paper's Fig. 7 (grasps found) and Fig. 8 (time to the first grasp), drawn from a
// benchmark: the `mostComplex` most complex scenes, sorted by complexity (least complex left).
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/experiments/bench_runner.hpp"

namespace clutterplan {

/// Feasible grasps on each of the `mostComplex` most complex scenes, least complex left, one
/// series per primitive (the paper's Fig. 7).
CLUTTERPLAN_API std::string graspsVsComplexitySvg(const BenchResult& result, std::size_t mostComplex = 60);
/// Time to the first feasible grasp in ms on a log axis; a scene without one shows the time to
/// evaluate every candidate (as in the paper).
CLUTTERPLAN_API std::string timeToFirstSvg(const BenchResult& result, std::size_t mostComplex = 60);

}  // namespace clutterplan
