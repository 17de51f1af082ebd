// `check`, `plan --check` and `simulate --engine box2d` as a user runs them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

testing::CommandResult app(const std::string& arguments, bool withStderr = true) {
  return testing::runShell((testing::binaryDir() / "bin" / "clutterplan").string() + " " +
                           arguments + (withStderr ? " 2>&1" : " 2>/dev/null"));
}

std::string sceneFile(const std::string& name) { return (testing::sourceRoot() / "scenes" / name).string(); }

TEST(CliCheck, ShelfPlanFileChecksAsAGraspThatAgrees) {
  const auto dir = testing::scratchDir("cli_check");
  const std::string plan = (dir / "plan.yaml").string();
  ASSERT_EQ(app("-q plan " + sceneFile("shelf.yaml") + " --out " + plan).exitCode, 0);
  const auto text = app("check " + plan);
  EXPECT_EQ(text.exitCode, 0) << text.output;
  EXPECT_THAT(text.output, HasSubstr("box2d replay: target grasped, agrees with the plan (tolerance 10 mm, 10 deg)"));
  const auto json = app("check " + plan + " --json", false);
  ASSERT_EQ(json.exitCode, 0);
  const auto j = nlohmann::json::parse(json.output);
  EXPECT_EQ(j["engine"], "box2d");
  EXPECT_EQ(j["target_grasped"], true);
  EXPECT_EQ(j["agrees"], true);
  EXPECT_TRUE(j["contacts"].is_array());
  ASSERT_EQ(j["pressures"].size(), 2u);  // the shelf lists center and periphery
  EXPECT_EQ(j["pressures"][0]["pressure"], "center");
  ASSERT_EQ(j["objects"].size(), 6u);    // 3 objects × 2 pressure distributions
  for (const auto& o : j["objects"]) {
    for (const char* key : {"name", "predicted_final", "simulated_final", "position_error", "yaw_error_deg"}) {
      EXPECT_TRUE(o.contains(key)) << key;
    }
    EXPECT_LT(o["position_error"].get<double>(), 0.005);
  }
}

TEST(CliCheck, DisagreementExits5) {
  // Plan the Fig. 5 grasp in the shelf, then put a bowl where the can goes.
  const auto dir = testing::scratchDir("cli_check_disagree");
  const std::string plan = (dir / "plan.yaml").string();
  ASSERT_EQ(app("-q plan " + sceneFile("shelf.yaml") + " --out " + plan).exitCode, 0);
  std::ifstream in(plan);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The planned grasp pushes the bottle toward +y and −x; a box right there blocks it.
  const std::string obstacles = "obstacles:\n";
  const auto at = text.find(obstacles);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + obstacles.size(),
              "  - name: block\n    shape: {type: box, size: [0.03, 0.03]}\n    pose: [0.08, 0.175, 0]\n");
  const std::string blocked = (dir / "blocked.yaml").string();
  std::ofstream(blocked) << text;
  const auto r = app("check " + blocked);
  EXPECT_EQ(r.exitCode, 5) << r.output;
  EXPECT_THAT(r.output, HasSubstr("DISAGREES"));
  EXPECT_THAT(r.output, HasSubstr("'bottle' touched 'block'"));
}

TEST(CliCheck, PlanCheckJsonNestsTheReport) {
  const auto r = app("-q plan " + sceneFile("shelf.yaml") + " --check --json", false);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["status"], "found");
  EXPECT_EQ(j["check"]["engine"], "box2d");
  EXPECT_EQ(j["check"]["agrees"], true);
}

TEST(CliCheck, UnknownCheckerIsAUsageErrorAndABadPlanFileExits3) {
  const auto r = app("check " + sceneFile("shelf.yaml"));
  EXPECT_EQ(r.exitCode, 3) << r.output;  // a scene without a plan section
  EXPECT_THAT(r.output, HasSubstr("plan"));
  const auto dir = testing::scratchDir("cli_check_unknown");
  const std::string plan = (dir / "plan.yaml").string();
  ASSERT_EQ(app("-q plan " + sceneFile("shelf.yaml") + " --out " + plan).exitCode, 0);
  const auto unknown = app("check " + plan + " --checker magic");
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_THAT(unknown.output, HasSubstr("no checker plugin named 'magic' (available: box2d)"));
}

TEST(CliCheck, SimulateWithBox2dUsesTheSameSchemaAndReportsContacts) {
  const auto r = app("-q simulate " + sceneFile("pushes/box_off_centre.yaml") + " --engine box2d --json", false);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["engine"], "box2d");
  for (const char* key : {"hand_travel", "objects", "graspable_at", "collisions"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["objects"][0]["initial_pose"], nlohmann::json::parse("[0.1,0.015,20.0]"));
  EXPECT_EQ(j["objects"][0]["moved"], true);
  EXPECT_GT(j["objects"][0]["trajectory"].size(), 100u);
}

TEST(CliCheck, PerturbReplaysOnDrawsOfTheTruePoses) {
  const auto dir = testing::scratchDir("cli_check_perturb");
  const std::string uncertain = (dir / "uncertain.yaml").string();
  const std::string plan = (dir / "plan.yaml").string();
  ASSERT_EQ(app("-q generate --seed 3 --uncertainty 0.005,0.005,3 --out " + uncertain).exitCode, 0);
  ASSERT_EQ(app("-q plan " + uncertain + " --out " + plan).exitCode, 0);
  const auto text = app("check " + plan + " --perturb 3 --perturb-seed 7");
  EXPECT_EQ(text.exitCode, 0) << text.output;  // the nominal replay decides the exit code
  EXPECT_THAT(text.output, HasSubstr("of 3 succeed (true poses drawn from the scene's "
                                     "uncertainty, seed 7)"));
  const auto json = app("check " + plan + " --perturb 3 --perturb-seed 7 --json", false);
  ASSERT_EQ(json.exitCode, 0);
  const auto j = nlohmann::json::parse(json.output);
  EXPECT_EQ(j["perturbed"]["draws"], 3);
  EXPECT_EQ(j["perturbed"]["seed"], 7);
  ASSERT_EQ(j["perturbed"]["replays"].size(), 3u);
  const auto& first = j["perturbed"]["replays"][0];
  EXPECT_EQ(first["poses"].size(), 6u);  // the generator's six objects
  EXPECT_EQ(first["pressures"].size(), 6u);
  // The same seed draws the same poses; another seed others.
  const auto again = nlohmann::json::parse(
      app("check " + plan + " --perturb 3 --perturb-seed 7 --json", false).output);
  EXPECT_EQ(again["perturbed"], j["perturbed"]);
  const auto other = nlohmann::json::parse(
      app("check " + plan + " --perturb 3 --perturb-seed 8 --json", false).output);
  EXPECT_NE(other["perturbed"]["replays"][0]["poses"], first["poses"]);

  // A scene without uncertainty has no true poses to draw.
  const std::string plain = (dir / "plain.yaml").string();
  ASSERT_EQ(app("-q generate --seed 3 --out " + (dir / "scene.yaml").string()).exitCode, 0);
  ASSERT_EQ(app("-q plan " + (dir / "scene.yaml").string() + " --out " + plain).exitCode, 0);
  const auto refused = app("check " + plain + " --perturb 3");
  EXPECT_EQ(refused.exitCode, 3) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("no object of the scene states one"));
}

}  // namespace
}  // namespace clutterplan
