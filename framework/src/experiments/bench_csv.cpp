#include "clutterplan/experiments/bench_csv.hpp"

#include <fmt/format.h>

#include <cmath>

namespace clutterplan {
namespace {

// Shortest text that reads back to the same double.
std::string number(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

const char* boolean(bool v) { return v ? "true" : "false"; }

}  // namespace

std::vector<std::string> benchCsvColumns(bool checked, bool differential) {
  std::vector<std::string> columns = {"scene",
                                      "complexity",
                                      "primitive",
                                      "grasps_evaluated",
                                      "grasps_feasible",
                                      "time_to_first_s",
                                      "time_per_evaluation_s",
                                      "seed",
                                      "static_grasps",
                                      "candidates",
                                      "evaluated_to_first",
                                      "found",
                                      "predictions",
                                      "engine_fallbacks"};
  if (checked) {
    columns.emplace_back("check_target_grasped");
    columns.emplace_back("check_agrees");
    columns.emplace_back("perturbed_draws");
    columns.emplace_back("perturbed_succeeded");
  }
  if (differential) {
    columns.emplace_back("engine_feasible");
    columns.emplace_back("accepted_wrongly");
    columns.emplace_back("missed");
  }
  return columns;
}

std::string benchRunsCsv(const BenchResult& result) {
  std::string out;
  const auto columns = benchCsvColumns(result.checked, result.differential);
  for (std::size_t i = 0; i < columns.size(); ++i) out += (i ? "," : "") + columns[i];
  out += "\n";
  for (std::size_t i = 0; i < result.runs.size(); ++i) {
    const BenchRun& run = result.runs[i];
    const BenchScene& scene = result.scenes.at(i / result.primitives.size());  // scene-major
    out += fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{}", run.scene, number(scene.complexity),
        run.primitive, run.graspsEvaluated, run.graspsFeasible, number(run.timeToFirstS),
        number(run.timePerEvaluationS), scene.seed,
        scene.staticGrasps >= 0 ? std::to_string(scene.staticGrasps) : "", run.candidates,
        run.evaluatedToFirst, boolean(run.found), run.predictions, run.fallbacks);
    if (result.checked) {
      out += run.check ? fmt::format(",{},{},{},{}", boolean(run.check->targetGrasped),
                                     boolean(run.check->agrees), run.check->perturbedDraws,
                                     run.check->perturbedSucceeded)
                       : std::string(",,,,");
    }
    if (result.differential) {
      out += run.differential
                 ? fmt::format(",{},{},{}", run.differential->engineFeasible,
                               run.differential->acceptedWrongly, run.differential->missed)
                 : std::string(",,,");
    }
    out += "\n";
  }
  return out;
}

}  // namespace clutterplan
