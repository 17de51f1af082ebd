// The app as a user runs it: exit codes, messages on stderr, files written.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <regex>

#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

// The app with `arguments`; output is stdout and stderr together.
testing::CommandResult run(const std::string& arguments) {
  return testing::runShell((testing::binaryDir() / "bin" / "clutterplan").string() + " " +
                           arguments + " 2>&1");
}

std::string scene(const std::string& name) {
  return (testing::sourceRoot() / "scenes" / name).string();
}

TEST(Cli, ValidateAcceptsTheShelf) {
  const auto r = run("validate " + scene("shelf.yaml"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("valid scene 'shelf': 3 objects (target 'juice'), 3 obstacles"));
}

TEST(Cli, ValidateReportsThreeLocatedErrorsAndExits3) {
  const auto dir = testing::scratchDir("cli_validate");
  const auto file = dir / "three_mistakes.yaml";
  std::ofstream(file) << "objects:\n"
                         "  - name: juice\n"
                         "    shape: {type: box, size: [0.06, 0.09]}\n"
                         "    pose: [0.2, 0.1]\n"
                         "    target: maybe\n"
                         "  - name: can\n"
                         "    shape: {type: circle, radius: 0}\n"
                         "    pose: [0.4, 0.1, 0]\n";
  const auto r = run("validate " + file.string());
  EXPECT_EQ(r.exitCode, 3);
  const std::string f = file.string();
  EXPECT_THAT(r.output, HasSubstr(f + ":4:11: error: objects[0].pose: expected 3 numbers, got 2"));
  EXPECT_THAT(r.output,
              HasSubstr(f + ":5:13: error: objects[0].target: expected true or false, got 'maybe'"));
  EXPECT_THAT(r.output, HasSubstr(f + ":7:35: error: objects[1].shape.radius: must be from 0.0005 "
                                      "to 0.5, got 0 (scene lengths are in metres)"));
  EXPECT_THAT(r.output, HasSubstr(f + ": 3 errors"));
}

TEST(Cli, RenderWritesAnSvg) {
  const auto dir = testing::scratchDir("cli_render");
  const auto out = dir / "shelf.svg";
  const auto r = run("render " + scene("shelf.yaml") + " --svg " + out.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(out);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, R"(<?xml version="1.0" encoding="UTF-8"?>)");
}

TEST(Cli, RenderOfAnInvalidSceneWritesNothing) {
  const auto dir = testing::scratchDir("cli_render_invalid");
  const auto bad = dir / "bad.yaml";
  std::ofstream(bad) << "objects: 3\n";
  const auto r = run("render " + bad.string() + " --svg " + (dir / "out.svg").string());
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_FALSE(std::filesystem::exists(dir / "out.svg"));
}

TEST(Cli, UsageErrorsExit2) {
  EXPECT_EQ(run("").exitCode, 2);
  EXPECT_EQ(run("validate").exitCode, 2);
  EXPECT_EQ(run("validate a.yaml --no-such-flag").exitCode, 2);
  EXPECT_EQ(run("frobnicate").exitCode, 2);
}

TEST(Cli, HelpAndVersionOnEveryLevel) {
  for (const std::string level : {"", "validate ", "render "}) {
    const auto help = run(level + "--help");
    EXPECT_EQ(help.exitCode, 0) << level;
    EXPECT_THAT(help.output, HasSubstr("--help")) << level;
    const auto version = run(level + "--version");
    EXPECT_EQ(version.exitCode, 0) << level;
    EXPECT_THAT(version.output, HasSubstr("clutterplan 0.")) << level;
  }
}

TEST(Cli, MissingFileExits3) {
  const auto r = run("validate /nonexistent/scene.yaml");
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_THAT(r.output, HasSubstr("/nonexistent/scene.yaml: error: no such file"));
}

}  // namespace
}  // namespace clutterplan

namespace clutterplan {
namespace {

TEST(CliSimulate, JsonHasTheDocumentedFields) {
  // -q: only the JSON (a cold push database logs what it builds on stderr).
  const auto r = run("-q simulate " + scene("pushes/box_off_centre.yaml") + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(
      r.output,
      ::testing::StartsWith(
          R"({"schema_version":1,"engine":"quasistatic","source":"pushdb","hand_travel":0.2,"objects":[)"));
  for (const char* key : {R"("initial_pose":[0.1,0.015,20.0])", R"("final_pose":)", R"("moved":true)",
                          R"("trajectory":[[0.0,0.1,0.015,20.0],[0.001,)", R"("graspable_at":)",
                          R"("collisions":[])", R"("pressure":"periphery")"}) {
    EXPECT_THAT(r.output, HasSubstr(key));
  }
}

TEST(CliSimulate, SummaryAndSvg) {
  const auto dir = testing::scratchDir("cli_simulate");
  const auto svg = dir / "push.svg";
  const auto r = run("simulate " + scene("pushes/shelf_grasp.yaml") + " --svg " + svg.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("push of"));
  EXPECT_TRUE(std::filesystem::exists(svg));
}

TEST(CliSimulate, InvalidPushFileExits3AndUnknownEngineExits2) {
  EXPECT_EQ(run("simulate " + scene("shelf.yaml")).exitCode, 3);  // a scene has no push section
  EXPECT_EQ(run("simulate " + scene("pushes/box_off_centre.yaml") + " --engine magic").exitCode, 2);
}

}  // namespace
}  // namespace clutterplan

namespace clutterplan {
namespace {

TEST(CliGenerate, WritesTheSameValidSceneForTheSameSeed) {
  const auto dir = testing::scratchDir("cli_generate");
  const auto a = dir / "a.yaml";
  const auto b = dir / "b.yaml";
  ASSERT_EQ(run("generate --objects 6 --area 0.4x0.5 --seed 7 --out " + a.string()).exitCode, 0);
  ASSERT_EQ(run("generate --objects 6 --area 0.4x0.5 --seed 7 --shelf --out " + b.string()).exitCode, 0);
  const auto validated = run("validate " + a.string());
  EXPECT_EQ(validated.exitCode, 0) << validated.output;
  EXPECT_THAT(validated.output, HasSubstr("6 objects"));
  EXPECT_THAT(run("validate " + b.string()).output, HasSubstr("3 obstacles"));
  const auto again = run("-q generate --seed 7");
  std::ifstream in(a);
  const std::string written((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(again.output, written);
  EXPECT_EQ(run("generate --area 0.4by0.5").exitCode, 2);
}

TEST(CliGenerate, UncertaintyComesWithSamples) {
  const auto uncertain = run("-q generate --seed 7 --uncertainty 0.005,0.005,3 2>&1");
  ASSERT_EQ(uncertain.exitCode, 0) << uncertain.output;
  EXPECT_THAT(uncertain.output, HasSubstr("uncertainty: [0.005, 0.005, 3"));
  EXPECT_THAT(uncertain.output, HasSubstr("uncertainty_samples: 10"));
  EXPECT_THAT(run("-q generate --seed 7 --uncertainty 0.005,0.005,3 --samples 4").output,
              HasSubstr("uncertainty_samples: 4"));
  const auto negative = run("generate --uncertainty 0.005,-1,3 2>&1");
  EXPECT_EQ(negative.exitCode, 2);
  EXPECT_THAT(negative.output, HasSubstr("'-1' is not a standard deviation (a number >= 0)"));
  EXPECT_EQ(run("generate --samples 4 2>&1").exitCode, 2);  // needs --uncertainty
}

}  // namespace
}  // namespace clutterplan

namespace clutterplan {
namespace {

// precompute over several scenes and folders builds each distinct table once; two shards into
// one cache build every table between them, and nothing is left to build after them.
TEST(Cli, PrecomputeShardsTheDistinctTablesOfSeveralScenes) {
  const auto dir = testing::scratchDir("cli_precompute_shards");
  std::filesystem::create_directories(dir / "scenes");
  std::filesystem::copy_file(scene("shelf.yaml"), dir / "scenes" / "shelf.yaml");
  std::filesystem::copy_file(scene("table_six.yaml"), dir / "scenes" / "table_six.yml");
  const std::string app = (testing::binaryDir() / "bin" / "clutterplan").string();
  // The folder and one of its scenes again: the shelf's tables are counted once.
  const std::string command = app + " precompute " + (dir / "scenes").string() + " " +
                              scene("shelf.yaml") + " --no-progress --cache " +
                              (dir / "cache").string();
  const auto first = testing::runShell(command + " --shard 1/2 2>&1");
  ASSERT_EQ(first.exitCode, 0) << first.output;
  const auto second = testing::runShell(command + " --shard 2/2 2>&1");
  ASSERT_EQ(second.exitCode, 0) << second.output;
  const auto whole = testing::runShell(command + " 2>&1");
  ASSERT_EQ(whole.exitCode, 0) << whole.output;
  // "precompute: 6 tables (6 built, 0 reused), ...": the count before `word`.
  const auto countOf = [](const std::string& output, const std::string& word) {
    std::smatch m;
    const std::regex count("\\((\\d+) built, (\\d+) reused\\)");
    if (!std::regex_search(output, m, count)) return -1;
    return std::stoi(m[word == "built" ? 1 : 2].str());
  };
  const int built = countOf(first.output, "built") + countOf(second.output, "built");
  EXPECT_GT(countOf(first.output, "built"), 0) << first.output;
  EXPECT_GT(countOf(second.output, "built"), 0) << second.output;
  EXPECT_EQ(countOf(whole.output, "built"), 0) << whole.output;
  EXPECT_EQ(countOf(whole.output, "reused"), built) << whole.output;
  EXPECT_THAT(whole.output,
              HasSubstr(fmt::format("precompute 3 scenes: {} distinct tables: cache", built)));
  EXPECT_THAT(first.output, HasSubstr("in shard 1 of 2"));
  EXPECT_EQ(testing::runShell(command + " --shard 3/2 2>&1").exitCode, 2);
  const auto bad = testing::runShell(app + " precompute " + (dir / "scenes").string() + " " +
                                     (dir / "missing.yaml").string() + " 2>&1");
  EXPECT_EQ(bad.exitCode, 3);
  EXPECT_THAT(bad.output, HasSubstr("missing.yaml: error: no such file"));
}

// Not on a terminal (here, a pipe), long work prints plain progress lines at a low rate: with
// the interval at 0 s, one per update; --no-progress prints none.
TEST(Cli, ProgressIsALineAtALowRateWhenStderrIsNotATerminal) {
  const auto dir = testing::scratchDir("cli_progress_lines");
  const std::string app = (testing::binaryDir() / "bin" / "clutterplan").string();
  const auto lines =
      testing::runShell("CLUTTERPLAN_PROGRESS_INTERVAL=0 " + app + " precompute " +
                        scene("shelf.yaml") + " --cache " + (dir / "a").string() + " 2>&1");
  EXPECT_EQ(lines.exitCode, 0) << lines.output;
  EXPECT_THAT(lines.output, HasSubstr("progress: "));
  EXPECT_EQ(lines.output.find('\r'), std::string::npos) << "no bar redrawn in place";
  const auto quiet = testing::runShell("CLUTTERPLAN_PROGRESS_INTERVAL=0 " + app + " precompute " +
                                       scene("shelf.yaml") + " --cache " + (dir / "b").string() +
                                       " --no-progress 2>&1");
  EXPECT_EQ(quiet.exitCode, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("progress: "), std::string::npos) << quiet.output;
  // At the default interval (10 s) a run this short prints none.
  const auto short_run = testing::runShell(app + " precompute " + scene("shelf.yaml") +
                                           " --cache " + (dir / "a").string() + " 2>&1");
  EXPECT_EQ(short_run.output.find("progress: "), std::string::npos) << short_run.output;
}

}  // namespace
}  // namespace clutterplan

namespace clutterplan {
namespace {

TEST(CliPlan, ATargetTooLongToHoldSaysSo) {
  // 0.16 m along y: pushed along its length its centre of mass stays 0.08 m ahead of the palm,
  // beyond the PR2's 0.05 m fingers, however far it goes.
  const auto dir = testing::scratchDir("cli_long_target");
  std::ofstream(dir / "long.yaml") << R"(name: long
objects:
  - {name: board, shape: {type: box, size: [0.06, 0.16]}, pose: [0.3, 0.3, 0], target: true}
planner:
  approach_deg: {from: 90, to: 90, step: 10}
  lateral_offset: {from: 0, to: 0, step: 0.01}
)";
  const auto r = run("plan " + (dir / "long.yaml").string() + " --all --json --no-cache");
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_THAT(r.output, HasSubstr("its centre of mass stays 0.080 m ahead of the palm, beyond "
                                  "the 0.050 m the fingers reach: too long to hold along this "
                                  "approach"));
}

TEST(CliPlan, AnUnknownPrimitiveOnTheCommandLineIsAUsageError) {
  const auto r = run("plan " + scene("shelf.yaml") + " --primitive cluter_grasp");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("no primitive plugin named 'cluter_grasp' (did you mean "
                                  "'clutter_grasp'? available: "));
}

TEST(CliPlan, NothingFoundPrintsNoTimeToTheFirst) {
  const auto r = run("plan " + scene("task_fig12b_no_room_behind.yaml"));
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_THAT(r.output, HasSubstr("0 feasible, "));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("to the first")));
}

}  // namespace
}  // namespace clutterplan
