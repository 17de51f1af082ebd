// `clutterplan bench` as a user runs it: files written, exit codes, --check with the Box2D
// checker, the same counts and checks with 1 and 2 threads.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

testing::CommandResult bench(const std::string& arguments) {
  return testing::runShell((testing::binaryDir() / "bin" / "clutterplan").string() + " bench " +
                           arguments + " 2>&1");
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A CSV without the columns `dropped` (0-based).
std::string withoutColumns(const std::string& csv, std::initializer_list<int> dropped) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::istringstream cells(line);
    std::string cell;
    for (int i = 0; std::getline(cells, cell, ','); ++i) {
      if (std::find(dropped.begin(), dropped.end(), i) == dropped.end()) out += cell + ",";
    }
    out += "\n";
  }
  return out;
}

// runs.csv without the two timing columns (time_to_first_s, time_per_evaluation_s).
std::string countsOf(const std::string& csv) { return withoutColumns(csv, {5, 6}); }

TEST(BenchCli, WritesEveryOutputFile) {
  const auto dir = testing::scratchDir("cli_bench");
  const auto r = bench("--scenes 2 --seed 5 --no-progress --out " + dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* name :
       {"runs.csv", "summary.md", "bench.log", "grasps_vs_complexity.svg", "time_to_first.svg"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  }
  const std::string csv = read(dir / "runs.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 3);
  EXPECT_THAT(read(dir / "summary.md"),
              HasSubstr("clutterplan bench --scenes 2 --objects 6 --area 0.4x0.5 --seed 5"));
  EXPECT_THAT(r.output, HasSubstr("bench: 2 scenes x 3 primitives"));
  EXPECT_THAT(r.output, HasSubstr("clutter_grasp"));
  // No progress bar when stderr is not a terminal.
  EXPECT_EQ(r.output.find('\r'), std::string::npos);
}

TEST(BenchCli, CountsDoNotDependOnTheThreadCount) {
  const auto one = testing::scratchDir("cli_bench_one_thread");
  const auto two = testing::scratchDir("cli_bench_two_threads");
  ASSERT_EQ(bench("--scenes 3 --seed 20 --threads 1 --out " + one.string()).exitCode, 0);
  ASSERT_EQ(bench("--scenes 3 --seed 20 --threads 2 --out " + two.string()).exitCode, 0);
  EXPECT_EQ(countsOf(read(one / "runs.csv")), countsOf(read(two / "runs.csv")));
}

TEST(BenchCli, CheckReplaysEveryPlanInBox2d) {
  const auto dir = testing::scratchDir("cli_bench_check");
  const auto r =
      bench("--scenes 2 --primitives clutter_grasp --check --out " + (dir / "out").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string runs = read(dir / "out" / "runs.csv");
  EXPECT_THAT(runs, HasSubstr("check_target_grasped,check_agrees"));
  EXPECT_THAT(
      read(dir / "out" / "checks.csv"),
      ::testing::StartsWith(
          "scene,primitive,object,pressure,target,position_error,yaw_error_deg,yaw_checked\n"));
  EXPECT_THAT(read(dir / "out" / "validation.md"),
              HasSubstr("| primitive | plans | target grasped | agrees |"));
}

TEST(BenchCli, DifferentialComparesEveryVerdictWithTheEngine) {
  const auto dir = testing::scratchDir("cli_bench_differential");
  const auto r = bench(
      "--scenes 2 --primitives clutter_grasp,static_grasp --differential "
      "--no-progress --out " +
      (dir / "out").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::istringstream runs(read(dir / "out" / "runs.csv"));
  std::string header;
  std::getline(runs, header);
  EXPECT_TRUE(header.ends_with(",engine_fallbacks,engine_feasible,accepted_wrongly,missed"))
      << header;
  int rows = 0;
  for (std::string line; std::getline(runs, line); ++rows) {
    std::vector<std::string> cells;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 17u) << line;
    const int feasible = std::stoi(cells[4]);
    const int engineFeasible = std::stoi(cells[14]);
    const int wrong = std::stoi(cells[15]);
    const int missed = std::stoi(cells[16]);
    // The counts balance: what the run accepts, less its wrong ones, plus the missed ones, is
    // what the engine accepts.
    EXPECT_EQ(feasible - wrong + missed, engineFeasible) << line;
    if (cells[2] == "static_grasp") EXPECT_EQ(wrong + missed, 0) << line;  // no predictions
  }
  EXPECT_EQ(rows, 4);
  EXPECT_THAT(read(dir / "out" / "summary.md"), HasSubstr("## Differential check"));
  const auto refused = bench("--scaling --differential --out " + (dir / "x").string());
  EXPECT_EQ(refused.exitCode, 2) << refused.output;
}

TEST(BenchCli, ChecksDoNotDependOnTheThreadCount) {
  const auto one = testing::scratchDir("cli_bench_check_one_thread");
  const auto two = testing::scratchDir("cli_bench_check_two_threads");
  const std::string common =
      "--scenes 3 --seed 7 --primitives clutter_grasp --check --yaw-tolerance 5 ";
  ASSERT_EQ(bench(common + "--threads 1 --out " + one.string()).exitCode, 0);
  ASSERT_EQ(bench(common + "--threads 2 --out " + two.string()).exitCode, 0);
  const std::string checks = read(one / "checks.csv");
  EXPECT_GT(std::count(checks.begin(), checks.end(), '\n'), 1);  // some moved objects
  EXPECT_EQ(checks, read(two / "checks.csv"));
  EXPECT_THAT(read(one / "validation.md"), HasSubstr("--check --yaw-tolerance 5`"));
}

TEST(BenchCli, UnknownCheckerIsRefusedBeforeAnythingRuns) {
  const auto dir = testing::scratchDir("cli_bench_check_unknown");
  const auto r = bench("--scenes 1 --check --checker magic --out " + (dir / "out").string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.output, HasSubstr("no checker plugin named 'magic'"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(BenchCli, TaskComparesTheTaskPlannerWithASingleGraspOnDenseShelves) {
  const auto dir = testing::scratchDir("cli_bench_task");
  const auto r = bench("--task --task-cylinders 8 --task-scenes 2 --time-budget 5 --check --out " +
                       dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string csv = read(dir / "task.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // header and two shelves
  EXPECT_THAT(csv, HasSubstr("cylinders,seed,single_solved,single_time_s,single_reached,"));
  const std::string md = read(dir / "task.md");
  EXPECT_THAT(md, HasSubstr("`clutterplan bench --task --task-cylinders 8 --task-scenes 2 "
                            "--time-budget 5 --check`"));
  EXPECT_THAT(md, HasSubstr("agree in the replay"));
  EXPECT_THAT(md, HasSubstr("| clutter_grasp alone | of them reached |"));
  EXPECT_THAT(md, HasSubstr("| 8 | 2 |"));
  EXPECT_THAT(r.output, HasSubstr("8 cylinders: clutter_grasp alone"));
  EXPECT_EQ(bench("--task --scaling").exitCode, 2);
  EXPECT_EQ(bench("--task --differential").exitCode, 2);
}

// The task planner's threads change its timings, never its plans (docs/task-planner.md,
// "Budgets"): the shelves' rows are the same but for the time columns.
TEST(BenchCli, TaskThreadsChangeNoPlan) {
  const auto dir = testing::scratchDir("cli_bench_task_threads");
  const std::string common = "--task --task-cylinders 12 --task-scenes 3 --node-budget 40 ";
  const auto one = bench(common + "--out " + (dir / "one").string());
  ASSERT_EQ(one.exitCode, 0) << one.output;
  const auto two = bench(common + "--task-threads 2 --out " + (dir / "two").string());
  ASSERT_EQ(two.exitCode, 0) << two.output;
  const std::string csv = read(dir / "one" / "task.csv");
  EXPECT_THAT(csv, HasSubstr("single_time_s,single_reached,task_solved,actions,task_time_s,"
                             "first_plan_s,"));
  // Without single_time_s, task_time_s and first_plan_s.
  EXPECT_EQ(withoutColumns(csv, {3, 7, 8}),
            withoutColumns(read(dir / "two" / "task.csv"), {3, 7, 8}));
  EXPECT_THAT(read(dir / "two" / "task.md"), HasSubstr("--node-budget 40 --task-threads 2`"));
  EXPECT_EQ(bench("--task --task-threads 0").exitCode, 2);
}

// Sharding (docs/benchmarks.md, "Sharding"): four parts merged, in any order and named by
// directory or by file, give the single run's counts and checks.
TEST(BenchCli, FourShardsMergeToTheSingleRun) {
  const auto dir = testing::scratchDir("cli_bench_shards");
  const std::string common =
      "--scenes 6 --seed 30 --primitives clutter_grasp,static_grasp --check --no-progress ";
  const auto single = bench(common + "--out " + (dir / "single").string());
  ASSERT_EQ(single.exitCode, 0) << single.output;
  for (int k = 1; k <= 4; ++k) {
    const auto part = bench(common + fmt::format("--shard {}/4 --out ", k) +
                            (dir / fmt::format("part{}", k)).string());
    ASSERT_EQ(part.exitCode, 0) << part.output;
    ASSERT_TRUE(std::filesystem::exists(dir / fmt::format("part{}", k) / "bench-part.json"));
  }
  // Scenes 0 and 4 in part 1, 2 alone in part 3: a part's rows are its own scenes.
  EXPECT_EQ(countsOf(read(dir / "part3" / "runs.csv")).find("\n0,"), std::string::npos);
  EXPECT_THAT(read(dir / "part1" / "summary.md"), HasSubstr("(shard 1 of 4: scenes i with i mod "
                                                            "4 = 0 of 6)"));
  const std::string parts = (dir / "part3").string() + " " + (dir / "part1").string() + " " +
                            (dir / "part4" / "bench-part.json").string() + " " +
                            (dir / "part2").string();
  const auto merged = bench("--merge " + parts + " --out " + (dir / "merged").string());
  ASSERT_EQ(merged.exitCode, 0) << merged.output;
  EXPECT_THAT(merged.output, HasSubstr("bench: 6 scenes x 2 primitives"));
  EXPECT_EQ(countsOf(read(dir / "merged" / "runs.csv")),
            countsOf(read(dir / "single" / "runs.csv")));
  EXPECT_EQ(read(dir / "merged" / "checks.csv"), read(dir / "single" / "checks.csv"));
  const std::string summary = read(dir / "merged" / "summary.md");
  EXPECT_THAT(summary, HasSubstr("- Command: `clutterplan bench --scenes 6 --objects 6 --area "
                                 "0.4x0.5 --seed 30 --primitives clutter_grasp,static_grasp "
                                 "--threads 1 --check`"));
  EXPECT_THAT(summary, HasSubstr("seeds 30–35"));
  // Every line of summary.md but those with a time or the memory is the single run's, and
  // validation.md is the same text.
  auto withoutTimings = [](const std::string& text) {
    std::istringstream in(text);
    std::string out;
    for (std::string line; std::getline(in, line);) {
      bool timed = false;
      for (const char* unit : {"µs", " ms", " s |", "Started:", "MiB"}) {
        timed = timed || line.find(unit) != std::string::npos;
      }
      if (!timed) out += line + "\n";
    }
    return out;
  };
  EXPECT_EQ(withoutTimings(summary), withoutTimings(read(dir / "single" / "summary.md")));
  EXPECT_EQ(read(dir / "merged" / "validation.md"), read(dir / "single" / "validation.md"));

  // Parts that do not make one benchmark are refused, saying why (exit 3, invalid input).
  const auto missing =
      bench("--merge " + (dir / "part1").string() + " " + (dir / "part2").string() + " " +
            (dir / "part3").string() + " --out " + (dir / "x").string());
  EXPECT_EQ(missing.exitCode, 3);
  EXPECT_THAT(missing.output, HasSubstr("shard 4 of 4 is missing"));
  const auto twice =
      bench("--merge " + parts + " " + (dir / "part2").string() + " --out " + (dir / "x").string());
  EXPECT_EQ(twice.exitCode, 3);
  EXPECT_THAT(twice.output, HasSubstr("shard 2 of 4 is given twice"));
  ASSERT_EQ(bench("--scenes 6 --seed 31 --primitives clutter_grasp,static_grasp --check "
                  "--no-progress --shard 4/4 --out " +
                  (dir / "other").string())
                .exitCode,
            0);
  const auto foreign = bench("--merge " + (dir / "part1").string() + " " +
                             (dir / "part2").string() + " " + (dir / "part3").string() + " " +
                             (dir / "other").string() + " --out " + (dir / "x").string());
  EXPECT_EQ(foreign.exitCode, 3);
  EXPECT_THAT(foreign.output, HasSubstr("shard 4 of 4 belongs to another benchmark: another "
                                        "command"));
  const auto notAPart =
      bench("--merge " + (dir / "single").string() + " --out " + (dir / "x").string());
  EXPECT_EQ(notAPart.exitCode, 3);
  EXPECT_THAT(notAPart.output, HasSubstr("bench-part.json: cannot read: no such file"));
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));

  EXPECT_EQ(bench("--scenes 6 --shard 5/4").exitCode, 2);
  EXPECT_EQ(bench("--scenes 6 --shard 0/4").exitCode, 2);
  EXPECT_EQ(bench("--scenes 6 --shard two").exitCode, 2);
  EXPECT_EQ(bench("--merge " + parts + " --scenes 6").exitCode, 2);  // a merge runs nothing
  EXPECT_EQ(bench("--task --shard 1/2").exitCode, 2);
  const auto empty = bench("--scenes 2 --shard 3/4 --out " + (dir / "y").string());
  EXPECT_EQ(empty.exitCode, 3);
  EXPECT_THAT(empty.output, HasSubstr("shard 3 of 4 has no scene: the benchmark has 2"));
}

TEST(BenchCli, UnknownPrimitiveOrBadOptionsAreErrors) {
  const auto dir = testing::scratchDir("cli_bench_bad");
  // Primitives named on the command line: usage errors (exit 2), as for `plan --primitive`.
  EXPECT_EQ(bench("--scenes 1 --primitives clutter_grasp,nope --out " + dir.string()).exitCode, 2);
  const auto push = bench("--scenes 1 --primitives push --out " + dir.string());
  EXPECT_EQ(push.exitCode, 2);
  EXPECT_THAT(push.output,
              ::testing::HasSubstr("primitive 'push' does not end with the target grasped"));
  EXPECT_EQ(bench("--scenes 0").exitCode, 2);
  EXPECT_EQ(bench("--scaling --check").exitCode, 2);  // the study would ignore it
  EXPECT_EQ(bench("--scaling --objects 12").exitCode, 2);
  EXPECT_EQ(bench("--area 0.4by0.5").exitCode, 2);
}

}  // namespace
}  // namespace clutterplan
