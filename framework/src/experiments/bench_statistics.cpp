#include "clutterplan/experiments/bench_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "clutterplan/experiments/scene_complexity.hpp"

namespace clutterplan {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const auto low = static_cast<std::size_t>(std::floor(rank));
  const std::size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (rank - static_cast<double>(low)) * (values[high] - values[low]);
}

double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

PrimitiveStats primitiveStats(const BenchResult& result, std::size_t primitive,
                              const std::vector<std::size_t>& scenes) {
  PrimitiveStats stats;
  stats.primitive = result.primitives.at(primitive);
  stats.scenes = static_cast<int>(scenes.size());
  std::vector<double> feasible, perEvaluation, toFirst, evaluatedToFirst;
  for (std::size_t scene : scenes) {
    const BenchRun& run = result.run(scene, primitive);
    stats.solved += run.graspsFeasible > 0 ? 1 : 0;
    feasible.push_back(run.graspsFeasible);
    perEvaluation.push_back(run.timePerEvaluationS);
    toFirst.push_back(run.timeToFirstS);
    evaluatedToFirst.push_back(run.evaluatedToFirst);
  }
  stats.meanGraspsFeasible = mean(feasible);
  stats.medianGraspsFeasible = median(feasible);
  stats.medianTimePerEvaluationS = median(perEvaluation);
  stats.meanTimePerEvaluationS = mean(perEvaluation);
  stats.medianTimeToFirstS = median(toFirst);
  stats.meanTimeToFirstS = mean(toFirst);
  stats.medianEvaluatedToFirst = median(evaluatedToFirst);
  return stats;
}

std::vector<std::size_t> allScenes(const BenchResult& result) {
  std::vector<std::size_t> all(result.scenes.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return all;
}

std::vector<std::size_t> mostComplexScenes(const BenchResult& result, std::size_t count) {
  std::vector<double> complexity;
  for (const auto& scene : result.scenes) complexity.push_back(scene.complexity);
  std::vector<std::size_t> order = orderByComplexity(complexity);
  if (order.size() > count) order.erase(order.begin(), order.end() - static_cast<std::ptrdiff_t>(count));
  return order;
}

std::vector<std::size_t> scenesWithoutStaticGrasp(const BenchResult& result) {
  std::vector<std::size_t> scenes;
  for (std::size_t i = 0; i < result.scenes.size(); ++i) {
    if (result.scenes[i].staticGrasps == 0) scenes.push_back(i);
  }
  return scenes;
}

const std::vector<PaperTableRow>& paperTableI() {
  static const std::vector<PaperTableRow> rows = {
      {"clutter_grasp", 0.14, 0.62}, {"push_grasp", 0.08, 2.43}, {"static_grasp", 0.03, 2.44}};
  return rows;
}

}  // namespace clutterplan
