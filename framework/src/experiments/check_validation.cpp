#include "clutterplan/experiments/check_validation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "clutterplan/experiments/bench_statistics.hpp"

namespace clutterplan {
namespace {

struct ErrorSample {
  double positionMm;
  double yawDeg;  // NaN when the yaw is not checked (discs)
  bool target;
};

std::vector<ErrorSample> errorsOf(const BenchResult& result, std::size_t primitive) {
  std::vector<ErrorSample> out;
  for (std::size_t s = 0; s < result.scenes.size(); ++s) {
    const BenchRun& run = result.run(s, primitive);
    if (!run.check) continue;
    for (const auto& e : run.check->movedObjects) {
      out.push_back({e.positionError * 1e3,
                     e.yawChecked ? e.yawErrorDeg : std::numeric_limits<double>::quiet_NaN(), e.target});
    }
  }
  return out;
}

std::string distributionRow(const std::string& label, std::vector<double> values, const char* unit) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }), values.end());
  if (values.empty()) return "";  // e.g. static_grasp moves nothing
  return fmt::format("| {} | {} | {:.2f} {} | {:.2f} {} | {:.2f} {} | {:.2f} {} | {:.0f} % |\n", label,
                     values.size(), percentile(values, 50), unit, percentile(values, 90), unit,
                     percentile(values, 95), unit, *std::max_element(values.begin(), values.end()), unit,
                     100.0 * static_cast<double>(std::count_if(values.begin(), values.end(),
                                                               [](double v) { return v <= 5.0; })) /
                         static_cast<double>(values.size()));
}

std::string percent(int part, int whole) {
  return whole > 0 ? fmt::format("{:.1f} %", 100.0 * part / whole) : "–";
}

}  // namespace

std::string benchChecksCsv(const BenchResult& result) {
  std::string out = "scene,primitive,object,pressure,target,position_error,yaw_error_deg,yaw_checked\n";
  for (std::size_t s = 0; s < result.scenes.size(); ++s) {
    for (std::size_t p = 0; p < result.primitives.size(); ++p) {
      const BenchRun& run = result.run(s, p);
      if (!run.check) continue;
      for (const auto& e : run.check->movedObjects) {
        out += fmt::format("{},{},{},{},{},{:.6f},{:.4f},{}\n", result.scenes[s].name, run.primitive,
                           e.object, toString(e.pressure), e.target ? "true" : "false", e.positionError,
                           e.yawErrorDeg, e.yawChecked ? "true" : "false");
      }
    }
  }
  return out;
}

std::string checkValidationMarkdown(const BenchResult& result, const std::string& command) {
  std::string out = "# Cross-check of planned grasps\n\n";
  out += fmt::format(
      "`{}`: {} scenes; every plan (the first feasible grasp in the planner's random "
      "order) replayed under every pressure combination that matters (docs/validation.md).\n\n",
      command, result.scenes.size());
  bool perturbed = false;
  for (const auto& run : result.runs)
    perturbed = perturbed || (run.check && run.check->perturbedDraws > 0);
  out += perturbed
             ? "| primitive | plans | target grasped | agrees | with contacts | perturbed replays "
               "succeed |\n|---|---:|---:|---:|---:|---:|\n"
             : "| primitive | plans | target grasped | agrees | with contacts "
               "|\n|---|---:|---:|---:|---:|\n";
  for (std::size_t p = 0; p < result.primitives.size(); ++p) {
    int plans = 0, grasped = 0, agrees = 0, contacts = 0, draws = 0, succeeded = 0;
    for (std::size_t s = 0; s < result.scenes.size(); ++s) {
      const BenchRun& run = result.run(s, p);
      if (!run.check) continue;
      ++plans;
      grasped += run.check->targetGrasped ? 1 : 0;
      agrees += run.check->agrees ? 1 : 0;
      contacts += run.check->contacts > 0 ? 1 : 0;
      draws += run.check->perturbedDraws;
      succeeded += run.check->perturbedSucceeded;
    }
    out += fmt::format("| {} | {} | {} ({}) | {} ({}) | {} |", result.primitives[p], plans, grasped,
                       percent(grasped, plans), agrees, percent(agrees, plans), contacts);
    out += perturbed
               ? fmt::format(" {} of {} ({}) |\n", succeeded, draws, percent(succeeded, draws))
               : std::string("\n");
  }
  out += "\nPredicted vs simulated final pose of moved objects (each object × pressure distribution "
         "of each plan; a disc's yaw is not counted):\n\n";
  out += "| primitive, objects | count | median | p90 | p95 | max | share ≤ 5 mm or 5° |\n|---|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t p = 0; p < result.primitives.size(); ++p) {
    const auto errors = errorsOf(result, p);
    std::vector<double> position, yaw, otherPosition, otherYaw;
    for (const auto& e : errors) {
      position.push_back(e.positionMm);
      yaw.push_back(e.yawDeg);
      if (!e.target) {
        otherPosition.push_back(e.positionMm);
        otherYaw.push_back(e.yawDeg);
      }
    }
    const std::string& name = result.primitives[p];
    out += distributionRow(name + ", all moved: position", position, "mm");
    out += distributionRow(name + ", all moved: yaw", yaw, "deg");
    out += distributionRow(name + ", moved non-targets: position", otherPosition, "mm");
    out += distributionRow(name + ", moved non-targets: yaw", otherYaw, "deg");
  }
  return out;
}

}  // namespace clutterplan
