// What the benchmark writes: runs.csv, the OMPL benchmark log (structure, and loading with
// OMPL's own ompl_benchmark_statistics when it is installed), summary.md and the two figures.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench_fixture.hpp"
#include "clutterplan/core/atomic_file.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/experiments/bench_csv.hpp"
#include "clutterplan/experiments/bench_figures.hpp"
#include "clutterplan/experiments/bench_summary.hpp"
#include "clutterplan/experiments/ompl_benchmark_log.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> cells(const std::string& line, char separator = ',') {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, separator)) out.push_back(cell);
  if (!line.empty() && line.back() == separator) out.emplace_back();
  return out;
}

TEST(BenchCsv, HasTheHeaderAndOneRowPerSceneAndPrimitive) {
  const BenchResult& r = testing::smallBench(1);
  const auto rows = lines(benchRunsCsv(r));
  ASSERT_EQ(rows.size(), 1 + r.scenes.size() * r.primitives.size());
  EXPECT_EQ(rows[0],
            "scene,complexity,primitive,grasps_evaluated,grasps_feasible,time_to_first_s,"
            "time_per_evaluation_s,seed,static_grasps,candidates,evaluated_to_first,found,"
            "predictions,engine_fallbacks");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto c = cells(rows[i]);
    ASSERT_EQ(c.size(), 14u) << rows[i];
    const BenchRun& run = r.runs[i - 1];
    EXPECT_EQ(c[0], std::to_string(run.scene));
    EXPECT_EQ(c[2], run.primitive);
    EXPECT_EQ(c[4], std::to_string(run.graspsFeasible));
    EXPECT_DOUBLE_EQ(std::stod(c[5]), run.timeToFirstS);  // round-trips
    EXPECT_EQ(c[12], std::to_string(run.predictions));
    EXPECT_EQ(c[13], std::to_string(run.fallbacks));
    EXPECT_LE(run.fallbacks, run.predictions);
    const BenchScene& scene = r.scenes[static_cast<std::size_t>(run.scene)];
    EXPECT_EQ(c[1], scene.staticGrasps == 0 ? "inf" : c[1]);
    if (scene.staticGrasps > 0) EXPECT_DOUBLE_EQ(std::stod(c[1]), 1.0 / scene.staticGrasps);
  }
}

TEST(BenchCsv, AppendsTheCheckColumnsOnlyWhenChecked) {
  BenchResult r = testing::smallBench(1);
  r.checked = true;
  r.runs[0].check = BenchCheckVerdict{true, false};
  r.runs[0].check->perturbedDraws = 10;
  r.runs[0].check->perturbedSucceeded = 9;
  const auto rows = lines(benchRunsCsv(r));
  EXPECT_TRUE(
      rows[0].ends_with(",engine_fallbacks,check_target_grasped,check_agrees,"
                        "perturbed_draws,perturbed_succeeded"));
  EXPECT_TRUE(rows[1].ends_with(",true,false,10,9")) << rows[1];
  EXPECT_TRUE(rows[2].ends_with(",,,,")) << rows[2];
  EXPECT_EQ(cells(rows[2]).size(), 18u);
}

// Reads the log the way OMPL's ompl_benchmark_statistics does and returns the runs per planner.
std::map<std::string, std::vector<std::vector<std::string>>> parseOmplLog(const std::string& text,
                                                                           std::size_t& propertyCount) {
  const auto l = lines(text);
  std::size_t i = 0;
  auto next = [&]() -> const std::string& {
    if (i >= l.size()) throw std::runtime_error("log ends early");
    return l[i++];
  };
  EXPECT_THAT(next(), HasSubstr(" version "));
  EXPECT_TRUE(next().starts_with("Experiment "));
  const int experimentProperties = std::stoi(next());
  for (int k = 0; k < experimentProperties; ++k) EXPECT_THAT(next(), HasSubstr(" = "));
  EXPECT_TRUE(next().starts_with("Running on "));
  EXPECT_TRUE(next().starts_with("Starting at "));
  for (int block = 0; block < 2; ++block) {
    EXPECT_EQ(next(), "<<<|");
    while (next() != "|>>>") {
    }
  }
  EXPECT_TRUE(next().ends_with(" is the random seed"));
  EXPECT_TRUE(next().ends_with(" seconds per run"));
  EXPECT_TRUE(next().ends_with(" MB per run"));
  EXPECT_TRUE(next().ends_with(" runs per planner"));
  EXPECT_TRUE(next().ends_with(" seconds spent to collect the data"));
  const int enums = std::stoi(next());
  for (int k = 0; k < enums; ++k) EXPECT_THAT(next(), HasSubstr("|"));
  const int planners = std::stoi(next());
  std::map<std::string, std::vector<std::vector<std::string>>> runs;
  for (int p = 0; p < planners; ++p) {
    const std::string name = next();
    const int common = std::stoi(next());
    for (int k = 0; k < common; ++k) next();
    propertyCount = static_cast<std::size_t>(std::stoi(next()));
    for (std::size_t k = 0; k < propertyCount; ++k) EXPECT_EQ(cells(next(), ' ').size(), 2u);
    const int count = std::stoi(next());
    for (int k = 0; k < count; ++k) {
      const std::string& row = next();
      EXPECT_TRUE(row.ends_with("; ")) << row;
      std::vector<std::string> values;
      std::size_t start = 0;
      for (auto at = row.find("; "); at != std::string::npos; at = row.find("; ", start)) {
        values.push_back(row.substr(start, at - start));
        start = at + 2;
      }
      runs[name].push_back(values);
    }
    EXPECT_EQ(next(), ".");
  }
  EXPECT_EQ(i, l.size());
  return runs;
}

TEST(OmplBenchmarkLog, HasOnePlannerPerPrimitiveAndOneRunPerScene) {
  const BenchResult& r = testing::smallBench(1);
  const std::string log = omplBenchmarkLog(benchOmplExperiment(r, {"0.1.0", "host", "2025-01-01T00:00:00Z", "cpu", "cmd", 1.5}));
  std::size_t properties = 0;
  const auto runs = parseOmplLog(log, properties);
  EXPECT_EQ(properties, 11u);
  ASSERT_EQ(runs.size(), 3u);
  for (std::size_t p = 0; p < r.primitives.size(); ++p) {
    const auto& planner = runs.at(r.primitives[p]);
    ASSERT_EQ(planner.size(), r.scenes.size());
    for (std::size_t s = 0; s < r.scenes.size(); ++s) {
      ASSERT_EQ(planner[s].size(), properties);
      EXPECT_EQ(planner[s][1], r.run(s, p).found ? "1" : "0");              // solved
      EXPECT_EQ(planner[s][5], std::to_string(r.run(s, p).graspsFeasible));  // grasps_feasible
    }
  }
  EXPECT_THAT(log, HasSubstr("Experiment clutterplan_bench_6_objects_3_scenes\n"));
  EXPECT_THAT(log, HasSubstr("\ntime REAL\nsolved BOOLEAN\n"));
}

TEST(OmplBenchmarkLog, RefusesWhatTheFormatCannotHold) {
  OmplLogExperiment e;
  e.name = "two words";
  e.host = "h";
  EXPECT_THROW(omplBenchmarkLog(e), InvalidArgument);
  e.name = "one";
  e.runProperties = {{"time", "REAL"}};
  e.planners = {{"p", {}, {{"1", "2"}}}};
  EXPECT_THROW(omplBenchmarkLog(e), InvalidArgument);
  e.planners = {{"p", {}, {{"a; b"}}}};
  EXPECT_THROW(omplBenchmarkLog(e), InvalidArgument);
}

// OMPL's own reader (Debian package ompl-demos) turns the log into an SQLite database.
TEST(OmplBenchmarkLog, LoadsWithOmplBenchmarkStatistics) {
  const auto tool = testing::runShell("command -v ompl_benchmark_statistics");
  const auto sqlite = testing::runShell("python3 -c 'import sqlite3' 2>&1");
  if (tool.exitCode != 0 || sqlite.exitCode != 0) GTEST_SKIP() << "ompl_benchmark_statistics is not installed";
  const BenchResult& r = testing::smallBench(1);
  const auto dir = testing::scratchDir("ompl_log");
  writeFileAtomically(dir / "bench.log",
                      omplBenchmarkLog(benchOmplExperiment(r, {"0.1.0", "host", "2025-01-01T00:00:00Z", "cpu", "cmd", 1.5})));
  const auto load = testing::runShell("cd '" + dir.string() + "' && ompl_benchmark_statistics bench.log -d bench.db 2>&1");
  ASSERT_EQ(load.exitCode, 0) << load.output;
  const auto query = testing::runShell(
      "python3 -c \"import sqlite3; c = sqlite3.connect('" + (dir / "bench.db").string() +
      "'); print(c.execute('SELECT COUNT(*), SUM(solved), SUM(grasps_feasible) FROM runs').fetchone())\"");
  ASSERT_EQ(query.exitCode, 0) << query.output;
  int solved = 0;
  int feasible = 0;
  for (const auto& run : r.runs) {
    solved += run.found;
    feasible += run.graspsFeasible;
  }
  EXPECT_EQ(query.output, fmt::format("({}, {}, {})\n", r.runs.size(), solved, feasible));
}

void expectWellFormedSvg(const std::string& svg, std::size_t series) {
  EXPECT_TRUE(svg.starts_with(R"(<?xml version="1.0" encoding="UTF-8"?>)"));
  EXPECT_TRUE(svg.ends_with("</svg>\n"));
  auto count = [&](const std::string& needle) {
    std::size_t n = 0;
    for (auto at = svg.find(needle); at != std::string::npos; at = svg.find(needle, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<g "), count("</g>"));
  EXPECT_EQ(count("<g id=\"series-"), series);
}

TEST(BenchFigures, DrawOneSeriesPerPrimitive) {
  const BenchResult& r = testing::smallBench(1);
  const std::string fig7 = graspsVsComplexitySvg(r, 60);
  expectWellFormedSvg(fig7, 3);
  EXPECT_THAT(fig7, HasSubstr(">clutter_grasp</text>"));
  EXPECT_THAT(fig7, HasSubstr("the 3 most complex of 3 scenes"));
  const std::string fig8 = timeToFirstSvg(r, 2);
  expectWellFormedSvg(fig8, 3);
  EXPECT_THAT(fig8, HasSubstr("the 2 most complex of 3 scenes"));
}

TEST(BenchSummary, ShowsTableIBesideThePaperAndTheCost) {
  const BenchResult& r = testing::smallBench(1);
  BenchSummaryContext context;
  context.command = "clutterplan bench --scenes 3";
  context.peakResidentBytes = 100u << 20;
  const std::string md = benchSummaryMarkdown(r, context);
  EXPECT_THAT(md, HasSubstr("`clutterplan bench --scenes 3`"));
  EXPECT_THAT(md, HasSubstr("| 0.14 s |"));
  EXPECT_THAT(md, HasSubstr("| 2.43 s |"));
  EXPECT_THAT(md, HasSubstr("| static_grasp |"));
  EXPECT_THAT(md, HasSubstr("clutter_grasp ≥ push_grasp ≥ static_grasp"));
  EXPECT_THAT(md, HasSubstr("| peak memory (resident, getrusage) | 100 MiB |"));
}

}  // namespace
}  // namespace clutterplan
