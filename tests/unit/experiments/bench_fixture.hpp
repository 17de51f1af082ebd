#pragma once
// A small benchmark shared by the experiments tests: three random scenes, the three grasp
// policies, push predictions from the database in the build tree's test cache; run once with one
// thread and once with two.
#include "clutterplan/experiments/bench_runner.hpp"
#include "clutterplan/planning/grasp_primitive.hpp"

namespace clutterplan::testing {

/// The three policies under the plugins' names.
std::vector<std::shared_ptr<const ActionPrimitive>> graspPolicies();

/// Options of the shared benchmark (3 scenes of 6 objects from seed 11, database predictions).
BenchOptions smallBenchOptions(int threads);

/// runBench(smallBenchOptions(threads)), computed once per thread count.
const BenchResult& smallBench(int threads);

}  // namespace clutterplan::testing
