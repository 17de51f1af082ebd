#include "clutterplan/experiments/ompl_benchmark_log.hpp"

#include <fmt/format.h>

#include <cmath>

#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

void requireWord(const std::string& text, const char* what) {
  if (text.empty() || text.find_first_of(" \t\n") != std::string::npos) {
    throw InvalidArgument(fmt::format("OMPL log: {} must be one word, got '{}'", what, text));
  }
}

void requireValue(const std::string& value) {
  if (value.find("; ") != std::string::npos || value.find('\n') != std::string::npos) {
    throw InvalidArgument(fmt::format("OMPL log: a value cannot hold '; ' or a line break: '{}'", value));
  }
}

// OMPL's reader maps "", "nan" and "inf" to NULL.
std::string real(double v) { return std::isfinite(v) ? fmt::format("{}", v) : ""; }
std::string boolean(bool v) { return v ? "1" : "0"; }

}  // namespace

std::string omplBenchmarkLog(const OmplLogExperiment& e) {
  requireWord(e.name, "the experiment name");
  requireWord(e.host, "the host name");
  std::string out;
  out += fmt::format("{} version {}\n", e.library, e.version);
  out += fmt::format("Experiment {}\n", e.name);
  out += fmt::format("{} experiment properties\n", e.properties.size());
  for (const auto& p : e.properties) {
    requireWord(p.property.name, "a property name");
    requireValue(p.value);
    out += fmt::format("{} {} = {}\n", p.property.name, p.property.type, p.value);
  }
  out += fmt::format("Running on {}\n", e.host);
  out += fmt::format("Starting at {}\n", e.startTime);
  out += fmt::format("<<<|\n{}{}|>>>\n", e.setup, e.setup.empty() || e.setup.back() == '\n' ? "" : "\n");
  out += fmt::format("<<<|\n{}{}|>>>\n", e.cpuInfo,
                     e.cpuInfo.empty() || e.cpuInfo.back() == '\n' ? "" : "\n");
  out += fmt::format("{} is the random seed\n", e.seed);
  out += fmt::format("{} seconds per run\n", e.timeLimitS);
  out += fmt::format("{} MB per run\n", e.memoryLimitMB);
  out += fmt::format("{} runs per planner\n", e.runsPerPlanner);
  out += fmt::format("{} seconds spent to collect the data\n", e.totalSeconds);
  out += fmt::format("{} enum type{}\n", e.enums.size(), e.enums.size() == 1 ? "" : "s");
  for (const auto& [name, values] : e.enums) {
    requireWord(name, "an enum name");
    out += name;
    for (const auto& v : values) out += "|" + v;
    out += "\n";
  }
  out += fmt::format("{} planners\n", e.planners.size());
  for (const auto& planner : e.planners) {
    requireWord(planner.name, "a planner name");
    out += planner.name + "\n";
    out += fmt::format("{} common properties\n", planner.common.size());
    for (const auto& [name, value] : planner.common) {
      requireValue(value);
      out += fmt::format("{} = {}\n", name, value);
    }
    out += fmt::format("{} properties for each run\n", e.runProperties.size());
    for (const auto& p : e.runProperties) {
      requireWord(p.name, "a run property name");
      out += fmt::format("{} {}\n", p.name, p.type);
    }
    out += fmt::format("{} runs\n", planner.runs.size());
    for (const auto& run : planner.runs) {
      if (run.size() != e.runProperties.size()) {
        throw InvalidArgument(fmt::format("OMPL log: planner '{}' has a run with {} values for {} "
                                          "properties", planner.name, run.size(), e.runProperties.size()));
      }
      for (const auto& value : run) {
        requireValue(value);
        out += value + "; ";
      }
      out += "\n";
    }
    out += ".\n";
  }
  return out;
}

OmplLogExperiment benchOmplExperiment(const BenchResult& result, const BenchLogContext& context) {
  OmplLogExperiment e;
  e.version = context.version;
  const auto& g = result.generator;
  e.name = fmt::format("clutterplan_bench_{}_objects_{}_scenes{}", g.objects, result.scenes.size(),
                       g.shelf ? "_shelf" : "");
  e.properties = {{{"scenes", "INTEGER"}, std::to_string(result.scenes.size())},
                  {{"objects", "INTEGER"}, std::to_string(g.objects)},
                  {{"area_x", "REAL"}, fmt::format("{}", g.areaX)},
                  {{"area_y", "REAL"}, fmt::format("{}", g.areaY)},
                  {{"shelf", "BOOLEAN"}, boolean(g.shelf)},
                  {{"threads", "INTEGER"}, std::to_string(result.threads)},
                  {{"push_model", "VARCHAR(32)"}, result.pushModel},
                  {{"preparation_time", "REAL"}, fmt::format("{}", result.preparationSeconds)}};
  e.host = context.host.empty() ? "UNKNOWN" : context.host;
  e.startTime = context.startTime;
  e.setup = context.setup;
  e.cpuInfo = context.cpuInfo;
  e.seed = g.seed;
  e.runsPerPlanner = static_cast<int>(result.scenes.size());
  e.totalSeconds = context.totalSeconds;
  e.enums = {{"status", {"grasp found", "no feasible grasp"}}};
  e.runProperties = {{"time", "REAL"},
                     {"solved", "BOOLEAN"},
                     {"status", "ENUM"},
                     {"time_per_evaluation", "REAL"},
                     {"grasps_evaluated", "INTEGER"},
                     {"grasps_feasible", "INTEGER"},
                     {"evaluated_to_first", "INTEGER"},
                     {"scene", "INTEGER"},
                     {"scene_seed", "INTEGER"},
                     {"complexity", "REAL"},
                     {"static_grasps", "INTEGER"}};
  if (result.checked) {
    e.runProperties.push_back({"check_target_grasped", "BOOLEAN"});
    e.runProperties.push_back({"check_agrees", "BOOLEAN"});
  }
  for (std::size_t p = 0; p < result.primitives.size(); ++p) {
    OmplLogPlanner planner;
    planner.name = result.primitives[p];
    planner.common = {{"candidates INTEGER", std::to_string(result.runs.empty() ? 0 : result.run(0, p).candidates)}};
    for (std::size_t s = 0; s < result.scenes.size(); ++s) {
      const BenchRun& run = result.run(s, p);
      const BenchScene& scene = result.scenes[s];
      std::vector<std::string> values = {
          real(run.timeToFirstS),           boolean(run.found),
          run.found ? "0" : "1",            real(run.timePerEvaluationS),
          std::to_string(run.graspsEvaluated), std::to_string(run.graspsFeasible),
          std::to_string(run.evaluatedToFirst), std::to_string(scene.index),
          std::to_string(scene.seed),       real(scene.complexity),
          scene.staticGrasps >= 0 ? std::to_string(scene.staticGrasps) : ""};
      if (result.checked) {
        values.push_back(run.check ? boolean(run.check->targetGrasped) : "");
        values.push_back(run.check ? boolean(run.check->agrees) : "");
      }
      planner.runs.push_back(std::move(values));
    }
    e.planners.push_back(std::move(planner));
  }
  return e;
}

}  // namespace clutterplan
