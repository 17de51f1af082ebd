#include "clutterplan/experiments/bench_summary.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <optional>

#include "clutterplan/experiments/bench_statistics.hpp"

namespace clutterplan {
namespace {

std::string micro(double s) { return std::isnan(s) ? "–" : fmt::format("{:.1f} µs", s * 1e6); }
std::string milli(double s) { return std::isnan(s) ? "–" : fmt::format("{:.3f} ms", s * 1e3); }
std::string share(int part, int whole) {
  return whole > 0 ? fmt::format("{} / {} ({:.0f} %)", part, whole, 100.0 * part / whole) : "–";
}

const PaperTableRow* paperRow(const std::string& primitive) {
  for (const auto& row : paperTableI()) {
    if (primitive == row.primitive) return &row;
  }
  return nullptr;
}

std::optional<std::size_t> indexOf(const BenchResult& result, const std::string& name) {
  const auto it = std::find(result.primitives.begin(), result.primitives.end(), name);
  if (it == result.primitives.end()) return std::nullopt;
  return static_cast<std::size_t>(it - result.primitives.begin());
}

void tableI(std::string& out, const BenchResult& result) {
  out += "## Table I: planning time\n\n"
         "Medians over the scenes (means in brackets). Time per evaluation: the mean of the "
         "individually timed evaluations of every candidate of a scene. Time to the first "
         "successful grasp: the planner's shuffled order, stopped at the first feasible grasp, one "
         "thread; a scene without one counts the time to evaluate every candidate. Both exclude "
         "the push database's pre-computation.\n\n"
         "| primitive | time per evaluation | paper | time to first grasp | paper | evaluations to first |\n"
         "|---|---:|---:|---:|---:|---:|\n";
  const auto all = allScenes(result);
  for (std::size_t p = 0; p < result.primitives.size(); ++p) {
    const PrimitiveStats s = primitiveStats(result, p, all);
    const PaperTableRow* paper = paperRow(s.primitive);
    out += fmt::format("| {} | {} ({}) | {} | {} ({}) | {} | {:g} |\n", s.primitive,
                       micro(s.medianTimePerEvaluationS), micro(s.meanTimePerEvaluationS),
                       paper ? fmt::format("{:g} s", paper->timePerEvaluationS) : "–",
                       milli(s.medianTimeToFirstS), milli(s.meanTimeToFirstS),
                       paper ? fmt::format("{:g} s", paper->timeToFirstS) : "–",
                       s.medianEvaluatedToFirst);
  }
  out += "\n";
}

void graspsFound(std::string& out, const BenchResult& result, std::size_t mostComplex) {
  const auto all = allScenes(result);
  const auto complex = mostComplexScenes(result, mostComplex);
  const auto noStatic = scenesWithoutStaticGrasp(result);
  out += fmt::format(
      "## Grasps found\n\n"
      "Scenes solved: at least one feasible grasp. Complexity as in the paper: 1 / the number of "
      "grasps static_grasp finds; {} of the {} scenes have none (complexity ∞).\n\n"
      "| primitive | scenes solved | grasps per scene, mean (median) | {} most complex: solved | "
      "mean grasps | no static grasp: solved | mean grasps |\n"
      "|---|---:|---:|---:|---:|---:|---:|\n",
      noStatic.size(), result.scenes.size(), complex.size());
  for (std::size_t p = 0; p < result.primitives.size(); ++p) {
    const PrimitiveStats a = primitiveStats(result, p, all);
    const PrimitiveStats c = primitiveStats(result, p, complex);
    const PrimitiveStats n = primitiveStats(result, p, noStatic);
    out += fmt::format("| {} | {} | {:.1f} ({:g}) | {} | {:.1f} | {} | {} |\n", a.primitive,
                       share(a.solved, a.scenes), a.meanGraspsFeasible, a.medianGraspsFeasible,
                       share(c.solved, c.scenes), c.meanGraspsFeasible, share(n.solved, n.scenes),
                       n.scenes > 0 ? fmt::format("{:.1f}", n.meanGraspsFeasible) : "–");
  }
  out += "\n";
}

// The paper's result: clutter_grasp ≥ push_grasp ≥ static_grasp in grasps found.
void ordering(std::string& out, const BenchResult& result, std::size_t mostComplex) {
  const auto clutter = indexOf(result, "clutter_grasp");
  const auto push = indexOf(result, "push_grasp");
  const auto stat = indexOf(result, "static_grasp");
  if (!clutter || !push || !stat) return;
  out += "## The paper's ordering: clutter_grasp ≥ push_grasp ≥ static_grasp\n\n";
  auto line = [&](const char* what, const std::vector<std::size_t>& scenes) {
    if (scenes.empty()) return;
    const double c = primitiveStats(result, *clutter, scenes).meanGraspsFeasible;
    const double p = primitiveStats(result, *push, scenes).meanGraspsFeasible;
    const double s = primitiveStats(result, *stat, scenes).meanGraspsFeasible;
    out += fmt::format("- {} ({} scenes): mean grasps {:.2f} ≥ {:.2f} ≥ {:.2f}: **{}**\n", what,
                       scenes.size(), c, p, s, c >= p && p >= s ? "holds" : "does not hold");
  };
  line("All scenes", allScenes(result));
  line(fmt::format("The {} most complex", std::min(mostComplex, result.scenes.size())).c_str(),
       mostComplexScenes(result, mostComplex));
  line("Scenes where static_grasp finds no grasp", scenesWithoutStaticGrasp(result));
  int pushOverClutter = 0;
  int staticOverPush = 0;
  for (std::size_t s = 0; s < result.scenes.size(); ++s) {
    pushOverClutter += result.run(s, *push).graspsFeasible > result.run(s, *clutter).graspsFeasible;
    staticOverPush += result.run(s, *stat).graspsFeasible > result.run(s, *push).graspsFeasible;
  }
  out += fmt::format("- Scene by scene: push_grasp finds more than clutter_grasp in {} scenes, "
                     "static_grasp more than push_grasp in {}.\n\n",
                     pushOverClutter, staticOverPush);
}

void rejections(std::string& out, const BenchResult& result) {
  out += "## Why candidates were rejected\n\nEvery candidate of every scene.\n\n"
         "| primitive | reason | candidates | share |\n|---|---|---:|---:|\n";
  for (std::size_t p = 0; p < result.primitives.size(); ++p) {
    std::map<std::string, int> counts;
    int total = 0;
    for (std::size_t s = 0; s < result.scenes.size(); ++s) {
      const BenchRun& run = result.run(s, p);
      total += run.graspsEvaluated;
      counts["(feasible)"] += run.graspsFeasible;
      for (const auto& [code, n] : run.rejections) counts[code] += n;
    }
    std::vector<std::pair<std::string, int>> sorted(counts.begin(), counts.end());
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    for (const auto& [code, n] : sorted) {
      out += fmt::format("| {} | {} | {} | {:.1f} % |\n", result.primitives[p], code, n,
                         total > 0 ? 100.0 * n / total : 0.0);
    }
  }
  out += "\n";
}

void fallbacks(std::string& out, const BenchResult& result) {
  out += fmt::format(
      "## Push predictions\n\nObject pushes predicted over every candidate ({}), and the share "
      "the push database left to the engine because its lookup was in doubt or out of range "
      "(docs/pushdb.md).\n\n| primitive | predictions | engine fallbacks | share |\n"
      "|---|---:|---:|---:|\n",
      result.pushModel);
  for (std::size_t p = 0; p < result.primitives.size(); ++p) {
    long predictions = 0;
    long fallbacks = 0;
    for (std::size_t s = 0; s < result.scenes.size(); ++s) {
      predictions += result.run(s, p).predictions;
      fallbacks += result.run(s, p).fallbacks;
    }
    out += fmt::format(
        "| {} | {} | {} | {:.2f} % |\n", result.primitives[p], predictions, fallbacks,
        predictions > 0 ? 100.0 * static_cast<double>(fallbacks) / static_cast<double>(predictions)
                        : 0.0);
  }
  out += "\n";
}

void differential(std::string& out, const BenchResult& result) {
  if (!result.differential) return;
  out += fmt::format(
      "## Differential check\n\nEvery candidate evaluated again with the quasi-static engine "
      "predicting every push, verdict against verdict (the predictions above: {}; "
      "docs/benchmarks.md, \"Prediction fidelity\").\n\n"
      "| primitive | feasible | of them rejected by the engine | feasible by the engine | of "
      "them missed |\n|---|---:|---:|---:|---:|\n",
      result.pushModel);
  for (std::size_t p = 0; p < result.primitives.size(); ++p) {
    long feasible = 0, wrong = 0, engine = 0, missed = 0;
    for (std::size_t s = 0; s < result.scenes.size(); ++s) {
      const BenchRun& run = result.run(s, p);
      if (!run.differential) continue;
      feasible += run.graspsFeasible;
      wrong += run.differential->acceptedWrongly;
      engine += run.differential->engineFeasible;
      missed += run.differential->missed;
    }
    auto share = [](long part, long whole) {
      return whole > 0 ? fmt::format("{:.2f} %",
                                     100.0 * static_cast<double>(part) / static_cast<double>(whole))
                       : std::string("–");
    };
    out += fmt::format("| {} | {} | {} ({}) | {} | {} ({}) |\n", result.primitives[p], feasible,
                       wrong, share(wrong, feasible), engine, missed, share(missed, engine));
  }
  out += "\n";
}

}  // namespace

std::string benchSummaryMarkdown(const BenchResult& result, const BenchSummaryContext& context) {
  const auto& g = result.generator;
  // Results built by hand may leave sceneCount 0: then the scenes are all of them.
  const std::size_t all =
      result.sceneCount > 0 ? static_cast<std::size_t>(result.sceneCount) : result.scenes.size();
  const std::string shard =
      result.shard.count > 1 ? fmt::format(" (shard {} of {}: scenes i with i mod {} = {} of {})",
                                           result.shard.index + 1, result.shard.count,
                                           result.shard.count, result.shard.index, all)
                             : std::string();
  std::string out = fmt::format(
      "# Benchmark: {} random scenes of {} objects{}{}\n\n"
      "- Command: `{}`\n- Machine: {}\n- Started: {}; clutterplan {}\n"
      "- Scenes: `generateScene` with seeds {}–{} (scene i: seed {} + i), area {:g} m × {:g} m; "
      "push predictions: {}; {} scene{} at a time\n\n",
      result.scenes.size(), g.objects, g.shelf ? " on a shelf" : "", shard, context.command,
      context.machine, context.startTime, context.version, g.seed, g.seed + all - 1, g.seed,
      g.areaX, g.areaY, result.pushModel, result.threads, result.threads == 1 ? "" : "s");
  tableI(out, result);
  graspsFound(out, result, context.mostComplex);
  ordering(out, result, context.mostComplex);
  rejections(out, result);
  fallbacks(out, result);
  differential(out, result);
  out += fmt::format(
      "## Cost\n\n"
      "| what | |\n|---|---:|\n"
      "| preparation: scenes and push predictions (includes the pre-computation) | {:.2f} s |\n"
      "| pre-computation of the push database | {} |\n"
      "| evaluation: every primitive on every scene, both passes | {:.2f} s |\n"
      "| whole command, wall time | {:.2f} s |\n"
      "| peak memory (resident, getrusage) | {:.0f} MiB |\n",
      result.preparationSeconds, context.precomputation.empty() ? "–" : context.precomputation,
      result.runSeconds, context.totalSeconds,
      static_cast<double>(context.peakResidentBytes) / (1u << 20));
  return out;
}

}  // namespace clutterplan
