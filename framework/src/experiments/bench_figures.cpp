#include "clutterplan/experiments/bench_figures.hpp"

#include <fmt/format.h>

#include <functional>

#include "clutterplan/experiments/bench_statistics.hpp"
#include "clutterplan/viz/chart_svg.hpp"

namespace clutterplan {
namespace {

const char* colourOf(std::size_t i) {
  static const char* palette[] = {"#2ca02c", "#1f77b4", "#d62728", "#ff7f0e", "#9467bd", "#8c564b"};
  return palette[i % std::size(palette)];
}

ChartSpec perSceneChart(const BenchResult& result, std::size_t mostComplex,
                        const std::function<double(const BenchRun&)>& value) {
  const auto scenes = mostComplexScenes(result, mostComplex);
  ChartSpec spec;
  spec.x.label = fmt::format("the {} most complex of {} scenes, sorted by complexity (1 / static grasps)",
                             scenes.size(), result.scenes.size());
  spec.x.min = 0.0;
  spec.x.max = static_cast<double>(scenes.size()) + 1.0;
  for (std::size_t p = 0; p < result.primitives.size(); ++p) {
    ChartSeries series;
    series.name = result.primitives[p];
    series.colour = colourOf(p);
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      series.points.emplace_back(static_cast<double>(k + 1), value(result.run(scenes[k], p)));
    }
    spec.series.push_back(std::move(series));
  }
  return spec;
}

}  // namespace

std::string graspsVsComplexitySvg(const BenchResult& result, std::size_t mostComplex) {
  ChartSpec spec = perSceneChart(result, mostComplex,
                                 [](const BenchRun& run) { return run.graspsFeasible; });
  spec.title = "Grasps found per scene (the paper's Fig. 7)";
  spec.y.label = "feasible grasps";
  spec.y.min = 0.0;
  return renderChartSvg(spec);
}

std::string timeToFirstSvg(const BenchResult& result, std::size_t mostComplex) {
  ChartSpec spec = perSceneChart(result, mostComplex,
                                 [](const BenchRun& run) { return run.timeToFirstS * 1e3; });
  spec.title = "Time until the first feasible grasp (the paper's Fig. 8)";
  spec.y.label = "time to first grasp [ms] (all candidates when none is found)";
  spec.y.log = true;
  return renderChartSvg(spec);
}

}  // namespace clutterplan
