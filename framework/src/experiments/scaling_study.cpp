#include "clutterplan/experiments/scaling_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>

#include "clutterplan/core/error.hpp"
#include "clutterplan/experiments/bench_statistics.hpp"
#include "clutterplan/planning/planning_context.hpp"
#include "clutterplan/viz/chart_svg.hpp"

namespace clutterplan {
namespace {

constexpr int kPaperObjects = 6;
constexpr double kPaperAreaX = 0.4;
constexpr double kPaperAreaY = 0.5;

}  // namespace

std::pair<double, double> scaledArea(int objects) {
  const double scale = std::sqrt(static_cast<double>(objects) / kPaperObjects);
  return {kPaperAreaX * scale, kPaperAreaY * scale};
}

ScalingResult runScalingStudy(const ScalingOptions& options) {
  if (!options.primitive) throw InvalidArgument("the scaling study needs a primitive");
  if (options.objects.empty() || options.samples.empty() || options.scenesPerCell < 1) {
    throw InvalidArgument("the scaling study needs object counts, sample counts and ≥ 1 scene");
  }
  for (int o : options.objects) {
    if (o < 1) throw InvalidArgument(fmt::format("object counts must be ≥ 1, got {}", o));
  }
  for (int n : options.samples) {
    if (n < 0) throw InvalidArgument(fmt::format("sample counts must be ≥ 0, got {}", n));
  }
  const auto start = std::chrono::steady_clock::now();
  ScalingResult result;
  result.primitive = options.primitive->name();
  result.uncertainty = options.uncertainty;
  const std::size_t total = options.objects.size() * options.samples.size() *
                            static_cast<std::size_t>(options.scenesPerCell);
  std::size_t done = 0;
  for (int objects : options.objects) {
    // The same scenes for every sample count: only the uncertainty differs along a row.
    const auto [areaX, areaY] = scaledArea(objects);
    std::vector<Scene> scenes;
    std::vector<std::shared_ptr<const ObjectPushModel>> models;
    for (int k = 0; k < options.scenesPerCell; ++k) {
      SceneGeneratorOptions generator;
      generator.objects = objects;
      generator.areaX = areaX;
      generator.areaY = areaY;
      generator.seed = options.seed + static_cast<std::uint64_t>(k);
      scenes.push_back(generateScene(generator));
      models.push_back(options.pushModel ? options.pushModel(scenes.back())
                                         : std::make_shared<DirectPushModel>());
    }
    for (int samples : options.samples) {
      ScalingCell cell{objects, samples, areaX, areaY, options.scenesPerCell, 0, 0,
                       0.0,     0.0,     "",    0.0};
      std::vector<double> perScene;
      double seconds = 0.0;
      std::map<std::string, int> rejections;
      for (std::size_t k = 0; k < scenes.size(); ++k) {
        Scene scene = scenes[k];
        scene.planner.uncertaintySamples = samples;
        for (auto& object : scene.objects) {
          if (samples > 0) object.uncertainty = options.uncertainty;
        }
        const PlanningContext context(scene, models[k]);
        PlanRequest request;
        request.evaluateAll = true;
        request.seed = scene.planner.seed;
        const PlanResult r = runPlanner(*options.primitive, context, request);
        perScene.push_back(r.timePerEvaluationS);
        seconds += r.timePerEvaluationS * static_cast<double>(r.evaluations.size());
        cell.evaluations += static_cast<int>(r.evaluations.size());
        cell.feasible += r.feasibleCount;
        for (const auto& [code, n] : r.rejections) rejections[code] += n;
        if (options.progress) options.progress(++done, total);
      }
      cell.medianTimePerEvaluationS = median(perScene);
      cell.meanTimePerEvaluationS = cell.evaluations > 0 ? seconds / cell.evaluations : 0.0;
      for (const auto& [code, n] : rejections) {
        const double share = static_cast<double>(n) / std::max(1, cell.evaluations);
        if (share > cell.commonestRejectionShare) {
          cell.commonestRejection = code;
          cell.commonestRejectionShare = share;
        }
      }
      result.cells.push_back(cell);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::string scalingCsv(const ScalingResult& result) {
  std::string out =
      "objects,samples,area_x,area_y,scenes,evaluations,feasible,median_time_per_evaluation_s,"
      "mean_time_per_evaluation_s,commonest_rejection,commonest_rejection_share\n";
  for (const auto& c : result.cells) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", c.objects, c.samples, c.areaX, c.areaY,
                       c.scenes, c.evaluations, c.feasible, c.medianTimePerEvaluationS,
                       c.meanTimePerEvaluationS, c.commonestRejection, c.commonestRejectionShare);
  }
  return out;
}

namespace {

std::vector<int> distinctSamples(const ScalingResult& result) {
  std::vector<int> samples;
  for (const auto& c : result.cells) {
    if (std::find(samples.begin(), samples.end(), c.samples) == samples.end())
      samples.push_back(c.samples);
  }
  return samples;
}

std::vector<int> distinctObjects(const ScalingResult& result) {
  std::vector<int> objects;
  for (const auto& c : result.cells) {
    if (std::find(objects.begin(), objects.end(), c.objects) == objects.end())
      objects.push_back(c.objects);
  }
  return objects;
}

const ScalingCell* cellAt(const ScalingResult& result, int objects, int samples) {
  for (const auto& c : result.cells) {
    if (c.objects == objects && c.samples == samples) return &c;
  }
  return nullptr;
}

// One markdown table over objects × samples of `value(cell)`.
std::string table(const ScalingResult& result,
                  const std::function<std::string(const ScalingCell&)>& value) {
  const auto samples = distinctSamples(result);
  std::string out = "| objects (area) |";
  for (int n : samples) out += fmt::format(" N = {} |", n);
  out += "\n|---|";
  for (std::size_t i = 0; i < samples.size(); ++i) out += "---:|";
  out += "\n";
  for (int o : distinctObjects(result)) {
    const ScalingCell* first = cellAt(result, o, samples.front());
    out += fmt::format("| {} ({:.2f} m × {:.2f} m) |", o, first->areaX, first->areaY);
    for (int n : samples) {
      const ScalingCell* c = cellAt(result, o, n);
      out += fmt::format(" {} |", c ? value(*c) : std::string("–"));
    }
    out += "\n";
  }
  return out + "\n";
}

}  // namespace

std::string scalingMarkdown(const ScalingResult& result, const std::string& command) {
  std::string out = fmt::format(
      "# Scaling: time per {} evaluation\n\n- Command: `{}`\n- Uncertainty: σ = {:g} mm, {:g} mm, "
      "{:.1f}° on every object when N > 0; N samples per object besides the nominal pose\n"
      "- Scenes: random, area scaled with the object count so the density stays the paper's; "
      "every candidate evaluated, one thread; {:.1f} s in all\n\n",
      result.primitive, command, result.uncertainty.sigmaX * 1e3, result.uncertainty.sigmaY * 1e3,
      result.uncertainty.sigmaYaw * 180.0 / 3.141592653589793, result.seconds);
  out += "## Median time per evaluation (µs)\n\n";
  out += table(result, [](const ScalingCell& c) {
    return fmt::format("{:.1f}", c.medianTimePerEvaluationS * 1e6);
  });
  out +=
      "## Per object sample: median µs / (O × (N + 1))\n\nFlat along rows and columns when "
      "growth is linear in objects × samples.\n\n";
  out += table(result, [](const ScalingCell& c) {
    return fmt::format("{:.3f}",
                       c.medianTimePerEvaluationS * 1e6 / (c.objects * (c.samples + 1.0)));
  });
  out += "## Feasible candidates, and the commonest rejection\n\n";
  out += table(result, [](const ScalingCell& c) {
    return fmt::format("{:.0f} % feasible; {} {:.0f} %",
                       100.0 * c.feasible / std::max(1, c.evaluations),
                       c.commonestRejection.empty() ? "–" : c.commonestRejection,
                       100.0 * c.commonestRejectionShare);
  });
  return out;
}

std::string scalingSvg(const ScalingResult& result) {
  static const char* palette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"};
  ChartSpec spec;
  spec.title = fmt::format("Time per {} evaluation against objects × samples", result.primitive);
  spec.x.label = "object samples O × (N + 1)";
  spec.y.label = "median time per evaluation [µs]";
  spec.x.log = true;
  spec.y.log = true;
  std::size_t i = 0;
  for (int n : distinctSamples(result)) {
    ChartSeries series;
    series.name = fmt::format("N = {}", n);
    series.colour = palette[i++ % std::size(palette)];
    for (const auto& c : result.cells) {
      if (c.samples != n) continue;
      series.points.emplace_back(c.objects * (n + 1.0), c.medianTimePerEvaluationS * 1e6);
    }
    spec.series.push_back(std::move(series));
  }
  // Linear growth through the smallest case, for the eye.
  const ScalingCell* smallest = nullptr;
  double largest = 0.0;
  for (const auto& c : result.cells) {
    const double x = c.objects * (c.samples + 1.0);
    if (!smallest || x < smallest->objects * (smallest->samples + 1.0)) smallest = &c;
    largest = std::max(largest, x);
  }
  if (smallest) {
    const double x0 = smallest->objects * (smallest->samples + 1.0);
    const double y0 = smallest->medianTimePerEvaluationS * 1e6;
    ChartSeries linear;
    linear.name = "linear";
    linear.colour = "#888888";
    linear.dash = "5 4";
    linear.markers = false;
    linear.points = {Vec2(x0, y0), Vec2(largest, y0 * largest / x0)};
    spec.series.push_back(std::move(linear));
  }
  return renderChartSvg(spec);
}

}  // namespace clutterplan
