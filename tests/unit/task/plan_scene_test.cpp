// planScene, the one planning pipeline the app and the task planner share: the primitive the
// request or the scene names, set up with the scene's parameter values; problems with either as
// diagnostics located where the scene wrote them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clutterplan/core/error.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/task/plan_scene.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

// A small open table: a box target with a can beside it.
std::string sceneYaml(const std::string& planner) {
  return R"(name: small
hand: pr2
physics:
  pressure: [center]
objects:
  - {name: box, shape: {type: box, size: [0.06, 0.06]}, pose: [0.30, 0.30, 0], target: true}
  - {name: can, shape: {type: circle, radius: 0.03}, pose: [0.38, 0.30, 0]}
planner:
  approach_deg: {from: 0, to: 330, step: 30}
  lateral_offset: {from: -0.02, to: 0.02, step: 0.02}
)" + planner;
}

Scene load(const std::string& yaml) {
  auto loaded = loadSceneString(yaml, "small.yaml");
  EXPECT_TRUE(loaded.scene.has_value()) << loaded.diagnostics.format();
  return *loaded.scene;
}

PluginRegistry graspRegistry() {
  PluginRegistry registry;
  registry.addPrimitive([] {
    return std::make_unique<PolicyGraspPrimitive>(PrimitiveInfo{
        "clutter_grasp", "test", {.movesTarget = true, .movesOthers = true, .graspsTarget = true}});
  });
  registry.addPrimitive([] {
    return std::make_unique<PolicyGraspPrimitive>(
        PrimitiveInfo{"static_grasp", "test", {.graspsTarget = true}});
  });
  return registry;
}

ScenePlanRequest engineRequest() {
  ScenePlanRequest request;
  request.evaluateAll = true;
  request.pushModel = [](const Scene&) { return std::make_shared<DirectPushModel>(); };
  return request;
}

TEST(PlanScene, PlansWithTheScenesPrimitiveAndItsParameterValues) {
  const auto registry = graspRegistry();
  const Scene scene = load(sceneYaml("  params:\n    clutter_grasp: {max_push_distance: 0.05}\n"));
  const ScenePlan plan = planScene(scene, "small.yaml", registry, engineRequest());
  ASSERT_EQ(plan.error, ScenePlanError::kNone) << plan.diagnostics.format();
  EXPECT_TRUE(plan.diagnostics.items().empty()) << plan.diagnostics.format();
  ASSERT_TRUE(plan.result);
  EXPECT_EQ(plan.result->primitive, "clutter_grasp");
  EXPECT_EQ(plan.result->candidates, 36);
  // The scene's 5 cm limit reached the primitive: every push is at most that long, and the
  // candidates it rules out say so.
  bool saysLimit = false;
  for (const auto& outcome : plan.result->evaluations) {
    if (outcome.feasible) EXPECT_LE(outcome.action.pushDistance, 0.05 + 1e-9);
    saysLimit |= outcome.reason.find("within 0.05 m") != std::string::npos;
  }
  EXPECT_TRUE(saysLimit);
  EXPECT_FALSE(plan.check);
}

TEST(PlanScene, TheRequestsPrimitiveAndSeedWin) {
  const auto registry = graspRegistry();
  const Scene scene = load(sceneYaml(""));
  auto request = engineRequest();
  request.primitive = "static_grasp";
  request.evaluateAll = false;
  request.seed = 7;
  const ScenePlan plan = planScene(scene, "small.yaml", registry, request);
  ASSERT_TRUE(plan.result) << plan.diagnostics.format();
  EXPECT_EQ(plan.result->primitive, "static_grasp");
  PlanningContext context(scene, std::make_shared<DirectPushModel>());
  const auto expected = shuffledCandidates(gridCandidates(scene), 7);
  ASSERT_FALSE(plan.result->evaluations.empty());
  EXPECT_EQ(plan.result->evaluations.front().action.candidate.index, expected.front().index);
}

TEST(PlanScene, AnUnknownPrimitiveIsInvalidInputListingTheAvailableOnes) {
  const auto registry = graspRegistry();
  auto request = engineRequest();
  request.primitive = "jump";
  bool modelMade = false;
  request.pushModel = [&modelMade](const Scene&) {
    modelMade = true;
    return std::make_shared<DirectPushModel>();
  };
  const ScenePlan plan = planScene(load(sceneYaml("")), "small.yaml", registry, request);
  EXPECT_EQ(plan.error, ScenePlanError::kUnknownPrimitive);
  EXPECT_FALSE(plan.result);
  EXPECT_FALSE(modelMade);  // nothing expensive before the request is known to be good
  EXPECT_THAT(plan.diagnostics.format(),
              HasSubstr("error: no primitive plugin named 'jump' (available: clutter_grasp, "
                        "static_grasp)"));
}

TEST(PlanScene, AParameterTheSceneGotWrongIsLocated) {
  const auto registry = graspRegistry();
  const Scene scene = load(sceneYaml("  params:\n    clutter_grasp: {max_push_distance: -1}\n"));
  const ScenePlan plan = planScene(scene, "small.yaml", registry, engineRequest());
  EXPECT_EQ(plan.error, ScenePlanError::kInvalidInput);
  EXPECT_THAT(plan.diagnostics.format(),
              HasSubstr("small.yaml:12:40: error: planner.params.clutter_grasp.max_push_distance"));
}

TEST(PlanScene, AnUnknownCheckerIsAUsageError) {
  const auto registry = graspRegistry();
  auto request = engineRequest();
  request.checker = "mujoco";
  const ScenePlan plan = planScene(load(sceneYaml("")), "small.yaml", registry, request);
  EXPECT_EQ(plan.error, ScenePlanError::kUnknownChecker);
  EXPECT_THAT(plan.diagnostics.format(), HasSubstr("no checker plugin named 'mujoco'"));
}

TEST(PlanScene, ValuesForAPluginThatIsNotLoadedWarnWhereTheyAreWritten) {
  const auto registry = graspRegistry();
  const Scene scene = load(sceneYaml("  params:\n    nobody: {speed: 3}\n"));
  const ScenePlan plan = planScene(scene, "small.yaml", registry, engineRequest());
  ASSERT_EQ(plan.error, ScenePlanError::kNone);
  ASSERT_EQ(plan.diagnostics.items().size(), 1u);
  const Diagnostic& warning = plan.diagnostics.items().front();
  EXPECT_EQ(warning.severity, Severity::kWarning);
  EXPECT_EQ(warning.format(),
            "small.yaml:12:21: warning: planner.params.nobody: no primitive or checker 'nobody' "
            "is loaded; its values are not checked");
}

// A primitive that does not grasp (a push, say) is no plan on its own.
class Sweep final : public ActionPrimitive {
 public:
  static constexpr PrimitiveInfo kInfo{
      "sweep", "Sweeps others aside.", {.movesOthers = true, .actsOn = ActsOn::kOtherObject}};
  Sweep() : ActionPrimitive(kInfo) {}
  ActionOutcome evaluate(const PlanningContext&, const ActionCandidate&,
                         const EvaluationRequest&) const override {
    return {};
  }
};

// Values each in range that do not fit together are the scene's error, not an internal one.
class Picky final : public ActionPrimitive {
 public:
  static constexpr PrimitiveInfo kInfo{"picky", "Needs low <= high.", {.graspsTarget = true}};
  Picky() : ActionPrimitive(kInfo) {}
  std::vector<ParameterDecl> parameters() const override {
    return {ParameterDecl::real("low", 0.1, 0.0, 1.0, "low [m]"),
            ParameterDecl::real("high", 0.2, 0.0, 1.0, "high [m]")};
  }
  ActionOutcome evaluate(const PlanningContext&, const ActionCandidate&,
                         const EvaluationRequest&) const override {
    return {};
  }

 protected:
  void configure(const ParameterSet& values) override {
    if (values.getDouble("low") > values.getDouble("high")) {
      throw InvalidArgument("low must not exceed high");
    }
  }
};

TEST(PlanScene, APrimitiveThatDoesNotGraspIsNotAPlanOnItsOwn) {
  auto registry = graspRegistry();
  registry.addPrimitive<Sweep>();
  auto request = engineRequest();
  request.primitive = "sweep";
  const ScenePlan plan = planScene(load(sceneYaml("")), "small.yaml", registry, request);
  EXPECT_EQ(plan.error, ScenePlanError::kInvalidInput);
  EXPECT_THAT(plan.diagnostics.format(),
              HasSubstr("error: primitive 'sweep' does not end with the target grasped"));
}

TEST(PlanScene, ParameterValuesThatDoNotFitTogetherAreTheScenesError) {
  auto registry = graspRegistry();
  registry.addPrimitive<Picky>();
  auto request = engineRequest();
  request.primitive = "picky";
  const Scene scene = load(sceneYaml("  params:\n    picky: {low: 0.5}\n"));
  const ScenePlan plan = planScene(scene, "small.yaml", registry, request);
  EXPECT_EQ(plan.error, ScenePlanError::kInvalidInput);
  EXPECT_EQ(plan.diagnostics.format(),
            "small.yaml:12:18: error: planner.params.picky: low must not exceed high\n");
}

TEST(PlanScene, ABudgetAlreadySpentPlansNothing) {
  const auto registry = graspRegistry();
  auto request = engineRequest();
  request.stop = TerminationCondition::after(0.0);
  const ScenePlan plan = planScene(load(sceneYaml("")), "small.yaml", registry, request);
  ASSERT_TRUE(plan.result);
  EXPECT_TRUE(plan.result->terminated);
  EXPECT_TRUE(plan.result->evaluations.empty());
}

}  // namespace
}  // namespace clutterplan
