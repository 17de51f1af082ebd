#pragma once
// Per-primitive figures of a benchmark (medians, means, share of scenes solved), over all scenes
// or a subset such as the most complex ones; and the paper's own Table I for comparison.
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/experiments/bench_runner.hpp"

namespace clutterplan {

/// Median (mean of the middle two for an even count); NaN for no values.
CLUTTERPLAN_API double median(std::vector<double> values);
/// The p-th percentile (0–100) by linear interpolation between order statistics; NaN for no
/// values.
CLUTTERPLAN_API double percentile(std::vector<double> values, double p);
/// Arithmetic mean; NaN for no values.
CLUTTERPLAN_API double mean(const std::vector<double>& values);

/// Figures of one primitive over a set of scenes (primitiveStats).
struct PrimitiveStats {
  std::string primitive;               ///< its name (BenchResult::primitives)
  int scenes = 0;                      ///< scenes the figures are over
  int solved = 0;                      ///< scenes with at least one feasible grasp
  double meanGraspsFeasible = 0.0;     ///< feasible grasps per scene, mean
  double medianGraspsFeasible = 0.0;   ///< feasible grasps per scene, median
  double medianTimePerEvaluationS = 0.0;  ///< median over the scenes of each one's mean [s]
  double meanTimePerEvaluationS = 0.0;    ///< mean over the scenes of each one's mean [s]
  /// Over every scene: a scene without a feasible grasp counts the time to evaluate them all
  /// (as the paper's Fig. 8 does). The median [s].
  double medianTimeToFirstS = 0.0;
  double meanTimeToFirstS = 0.0;        ///< as above, the mean [s]
  double medianEvaluatedToFirst = 0.0;  ///< median of BenchRun::evaluatedToFirst

  /// solved / scenes; 0 for no scenes.
  double solvedShare() const { return scenes > 0 ? static_cast<double>(solved) / scenes : 0.0; }
};

/// Figures of `result.primitives[primitive]` over `scenes` (indices into result.scenes).
CLUTTERPLAN_API PrimitiveStats primitiveStats(const BenchResult& result, std::size_t primitive,
                                              const std::vector<std::size_t>& scenes);
/// Every scene.
CLUTTERPLAN_API std::vector<std::size_t> allScenes(const BenchResult& result);
/// The `count` most complex scenes, least complex first (fewer if there are fewer scenes).
CLUTTERPLAN_API std::vector<std::size_t> mostComplexScenes(const BenchResult& result, std::size_t count);
/// Scenes where the complexity primitive found no grasp (complexity +infinity).
CLUTTERPLAN_API std::vector<std::size_t> scenesWithoutStaticGrasp(const BenchResult& result);

/// One row of the paper's Table I (RSS 2012, Section III), in seconds.
struct PaperTableRow {
  const char* primitive;      ///< the primitive's name, as clutterplan names it
  double timePerEvaluationS;  ///< the paper's time per evaluation [s]
  double timeToFirstS;        ///< the paper's time to the first successful grasp [s]
};
/// clutter_grasp 0.14 / 0.62, push_grasp 0.08 / 2.43, static_grasp 0.03 / 2.44.
CLUTTERPLAN_API const std::vector<PaperTableRow>& paperTableI();

}  // namespace clutterplan
