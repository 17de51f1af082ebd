// `clutterplan plan --task` as a user runs it: a plan of several actions, the JSON a program
// reads, exit 4 with the explanation when there is none, and options that do not fit refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

testing::CommandResult run(const std::string& arguments, const char* streams = " 2>&1") {
  return testing::runShell((testing::binaryDir() / "bin" / "clutterplan").string() + " " +
                           arguments + streams);
}

std::string scene(const std::string& name) {
  return (testing::sourceRoot() / "scenes" / name).string();
}

TEST(CliTask, Fig12aIsAPushThenAGrasp) {
  const auto r = run("plan --task --no-cache " + scene("task_fig12a_touching.yaml"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("task plan in 'task_fig12a_touching': 2 actions"));
  EXPECT_THAT(r.output, HasSubstr("1. push '"));
  EXPECT_THAT(r.output, HasSubstr("2. clutter_grasp 'juice'"));
}

TEST(CliTask, JsonHasTheDocumentedFields) {
  const auto r = run("plan --task --json --no-cache " + scene("task_fig12b_no_room_behind.yaml"),
                     " 2>/dev/null");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line";
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["schema_version"], 2);
  EXPECT_EQ(json["status"], "found");
  EXPECT_EQ(json["uncertainty_samples"], 10);  // the scene's planner.uncertainty_samples
  EXPECT_EQ(json["mode"], "task");
  ASSERT_EQ(json["steps"].size(), 2u);
  const auto& push = json["steps"][0];
  EXPECT_EQ(push["primitive"], "push");
  EXPECT_EQ(push["object"], "cereal");
  EXPECT_GE(push["transit"].size(), 2u);
  EXPECT_EQ(push["transit"].back(), push["start_pose"]);
  EXPECT_GT(push["push_distance"].get<double>(), 0.0);
  EXPECT_EQ(json["steps"][1]["primitive"], "clutter_grasp");
  EXPECT_EQ(json["steps"][1]["object"], "juice");
  // The second transit starts where the push left the hand after backing out.
  EXPECT_EQ(json["steps"][1]["transit"][0].size(), 3u);
  // Every object under both pressure distributions.
  EXPECT_EQ(json["predicted_final"].size(), 4u);
  for (const char* key : {"planning_time_s", "nodes_expanded", "evaluations", "hand_travel"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_TRUE(json["explanation"].is_null());
}

TEST(CliTask, NoPlanExits4WithTheExplanation) {
  const auto r = run("plan --task --no-cache " + scene("task_no_plan.yaml"));
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_THAT(r.output, HasSubstr("no plan within 3 actions"));
  EXPECT_THAT(r.output, HasSubstr("'can' blocks"));
  EXPECT_THAT(r.output, HasSubstr("push: "));
  const auto j = run("plan --task --json --no-cache " + scene("task_no_plan.yaml"), " 2>/dev/null");
  EXPECT_EQ(j.exitCode, 4);
  const auto json = nlohmann::json::parse(j.output);
  EXPECT_EQ(json["status"], "none");
  EXPECT_EQ(json["explanation"]["blockers"][0]["object"], "can");
  EXPECT_EQ(json["explanation"]["blockers"][0]["tried"]["push"]["feasible"], 0);
}

TEST(CliTask, SvgNumbersTheStepsWithTheirTransits) {
  const auto dir = testing::scratchDir("task_cli_svg");
  const std::string svg = (dir / "plan.svg").string();
  const auto r =
      run("plan --task --no-cache --svg " + svg + " " + scene("task_fig12a_touching.yaml"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto text = testing::runShell("cat " + svg).output;
  EXPECT_THAT(text, HasSubstr("<g id=\"step_1\">"));
  EXPECT_THAT(text, HasSubstr("<g id=\"step_2\">"));
  EXPECT_THAT(text, HasSubstr("stroke-dasharray=\"6 3\""));  // the transits
  EXPECT_THAT(text, HasSubstr("2 actions, hand travel"));
}

TEST(CliTask, CheckReplaysTheWholePlanInBox2d) {
  const auto r = run("plan --task --check --no-cache " + scene("task_fig12a_touching.yaml"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("replays of the whole plan agree"));
  const auto j = run("plan --task --check --json --no-cache " + scene("task_fig12a_touching.yaml"),
                     " 2>/dev/null");
  const auto json = nlohmann::json::parse(j.output);
  EXPECT_EQ(json["check"]["engine"], "box2d");
  EXPECT_EQ(json["check"]["agrees"], true);
  EXPECT_GE(json["check"]["replays"].size(), 2u);
}

TEST(CliTask, MaxActionsOverridesTheScene) {
  const auto r =
      run("plan --task --max-actions 1 --no-cache " + scene("task_fig12a_touching.yaml"));
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_THAT(r.output, HasSubstr("within 1 action"));
}

TEST(CliTask, OptionsThatDoNotFitAreUsageErrors) {
  auto r = run("plan --task --all " + scene("shelf.yaml"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--all does not work with --task yet"));
  r = run("plan --max-actions 2 " + scene("shelf.yaml"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("need --task"));
}

TEST(CliTask, OutWritesATaskPlanFileThatCheckReplays) {
  const auto dir = testing::scratchDir("task_cli_out");
  const std::string file = (dir / "plan.yaml").string();
  const auto r = run("plan --task --no-cache --out " + file + " " + scene("task_pick_place.yaml"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("1. pick_place 'can'"));
  EXPECT_THAT(r.output, HasSubstr("set down with the hand at"));
  const auto text = testing::runShell("cat " + file).output;
  EXPECT_THAT(text, HasSubstr("task_plan:\n  version: 1\n"));
  EXPECT_THAT(text, HasSubstr("{command: move_above, pose: ["));
  const auto c = run("check " + file);
  EXPECT_EQ(c.exitCode, 0) << c.output;
  EXPECT_THAT(c.output, HasSubstr("replays of the whole plan agree"));
  const auto j = run("check --json " + file, " 2>/dev/null");
  ASSERT_EQ(j.exitCode, 0) << j.output;
  const auto json = nlohmann::json::parse(j.output);
  EXPECT_EQ(json["mode"], "task");
  EXPECT_EQ(json["agrees"], true);
  // Perturbed replays are for single grasps.
  EXPECT_EQ(run("check --perturb 3 " + file).exitCode, 2);
  // A broken file: located errors, exit 3.
  testing::runShell("sed 's/version: 1/version: 7/; s/command: lift/command: hop/' " + file +
                    " > " + (dir / "broken.yaml").string());
  const auto b = run("check " + (dir / "broken.yaml").string());
  EXPECT_EQ(b.exitCode, 3) << b.output;
  EXPECT_THAT(b.output,
              HasSubstr("task_plan.version: version 7 is not one this clutterplan reads"));
  EXPECT_THAT(b.output, HasSubstr("unknown command 'hop'"));
}

TEST(CliTask, JsonGivesAPickItsPlaceAndTheHandsTrajectory) {
  const auto r =
      run("plan --task --json --no-cache " + scene("task_pick_place.yaml"), " 2>/dev/null");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  const auto& pick = json["steps"][0];
  EXPECT_EQ(pick["primitive"], "pick_place");
  EXPECT_EQ(pick["place_pose"].size(), 3u);
  EXPECT_EQ(pick["carry"].size(), 2u);
  std::vector<std::string> commands;
  for (const auto& c : json["trajectory"]) commands.push_back(c["command"]);
  EXPECT_THAT(commands, ::testing::IsSupersetOf({"move", "push", "close", "lift", "move_above",
                                                 "place", "open", "lower"}));
  EXPECT_EQ(commands.back(), "lift");  // the target held
}

TEST(CliTask, APrimitiveListWithoutAGraspIsTheScenesError) {
  const std::string dir = testing::scratchDir("task_cli_no_grasp").string();
  const std::string file = dir + "/s.yaml";
  testing::runShell("sed 's/primitives: \\[clutter_grasp, push\\]/primitives: [push]/' " +
                    scene("task_fig12a_touching.yaml") + " > " + file);
  const auto r = run("plan --task --no-cache " + file);
  EXPECT_EQ(r.exitCode, 3) << r.output;
  // Located at the list, as every scene error is.
  EXPECT_THAT(r.output, HasSubstr(file + ":34:17: error: planner.task.primitives: none of the "
                                         "primitives ends with the target grasped"));
  // A name no plugin has: located at the name, with the registry's guess.
  testing::runShell(
      "sed 's/primitives: \\[clutter_grasp, push\\]/primitives: [clutter_grasp, "
      "pusj]/' " +
      scene("task_fig12a_touching.yaml") + " > " + file);
  const auto unknown = run("plan --task --no-cache " + file);
  EXPECT_EQ(unknown.exitCode, 3) << unknown.output;
  EXPECT_THAT(unknown.output, HasSubstr(file + ":34:33: error: planner.task.primitives[1]: "));
  EXPECT_THAT(unknown.output, HasSubstr("'pusj'"));
}

}  // namespace
}  // namespace clutterplan
