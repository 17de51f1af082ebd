// The primitive life cycle (setup, configure, capabilities) and the planner's termination
// condition: a budget stops the search between batches and drops evaluations it cut short.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>

#include "clutterplan/core/error.hpp"
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/planner.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

Scene openTable() {
  Scene scene;
  scene.name = "table";
  scene.physics.pressure = {PressureDistribution::kUniform};
  scene.objects.push_back({"box", Box(Vec2(0.06, 0.06)), Pose2(0.3, 0.3, 0.0), true, {}, {}});
  scene.objects.push_back({"can", Circle(0.03), Pose2(0.5, 0.5, 0.0), false, {}, {}});
  return scene;
}

// Rejects every candidate and counts its evaluations; once `stop` is true it returns
// budget_exhausted, as a long evaluation does.
class Counting final : public ActionPrimitive {
 public:
  static constexpr PrimitiveInfo kInfo{"counting", "Counts evaluations.", {.graspsTarget = true}};
  Counting() : ActionPrimitive(kInfo) {}
  std::vector<ParameterDecl> parameters() const override {
    return {ParameterDecl::real("margin", 0.01, 0.0, 1.0, "A margin [m].")};
  }
  ActionOutcome evaluate(const PlanningContext& /*context*/, const ActionCandidate& candidate,
                         const EvaluationRequest& request) const override {
    ++evaluations;
    ActionOutcome outcome;
    outcome.action.candidate = candidate;
    outcome.reasonCode = request.stop() ? reason::kBudgetExhausted : "counted";
    return outcome;
  }
  mutable std::atomic<int> evaluations{0};
  double margin = -1.0;

 protected:
  void configure(const ParameterSet& values) override { margin = values.getDouble("margin"); }
};

TEST(PrimitiveLifecycle, SetupCallsConfigureWithTheValuesAndKeepsThem) {
  Counting primitive;
  EXPECT_FALSE(primitive.isSetup());
  EXPECT_THROW(primitive.parameterValues(), InternalError);
  ParameterSet values(primitive.parameters());
  ASSERT_FALSE(values.set("margin", 0.25));
  primitive.setup(values);
  EXPECT_TRUE(primitive.isSetup());
  EXPECT_EQ(primitive.margin, 0.25);
  EXPECT_EQ(primitive.parameterValues().getDouble("margin"), 0.25);
  EXPECT_EQ(primitive.name(), "counting");
  EXPECT_TRUE(primitive.capabilities().graspsTarget);
  EXPECT_FALSE(primitive.capabilities().movesTarget);
}

TEST(PrimitiveLifecycle, SetupRefusesValuesOfOtherDeclarations) {
  Counting primitive;
  try {
    primitive.setup(ParameterSet(graspParameters()));
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("primitive 'counting'"));
  }
  EXPECT_FALSE(primitive.isSetup());
}

TEST(PrimitiveLifecycle, ThePlannerRefusesAPrimitiveThatWasNotSetUp) {
  const Scene scene = openTable();
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  Counting primitive;
  EXPECT_THROW(runPlanner(primitive, context, {}), InvalidArgument);
}

TEST(PrimitiveLifecycle, AGraspPrimitiveReadsItsPolicyFromCapabilitiesAndParameters) {
  PolicyGraspPrimitive grasp(
      {"g", "test", {.movesTarget = true, .movesOthers = false, .graspsTarget = true}});
  EXPECT_TRUE(grasp.isSetup());  // with the defaults
  EXPECT_TRUE(grasp.policy().targetMayMove);
  EXPECT_FALSE(grasp.policy().othersMayMove);
  EXPECT_EQ(grasp.policy().maxPushDistance, 0.5);
  ParameterSet values(grasp.parameters());
  ASSERT_FALSE(values.set("max_push_distance", 0.2));
  grasp.setup(values);
  EXPECT_EQ(grasp.policy().maxPushDistance, 0.2);
  EXPECT_THROW(PolicyGraspPrimitive({"push", "not a grasp", {.movesOthers = true}}),
               InvalidArgument);
}

TEST(PrimitiveLifecycle, EveryOutcomeCarriesThePrimitivesNameAndTheCandidatesObject) {
  const Scene scene = openTable();
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  Counting primitive;
  primitive.setup(ParameterSet(primitive.parameters()));
  PlanRequest request;
  request.evaluateAll = true;
  const PlanResult result = runPlanner(primitive, context, request);
  ASSERT_EQ(result.evaluations.size(), static_cast<std::size_t>(result.candidates));
  for (const auto& outcome : result.evaluations) {
    EXPECT_EQ(outcome.action.primitive, "counting");
    EXPECT_EQ(outcome.action.candidate.object, 0u);  // the target
  }
  EXPECT_FALSE(result.terminated);
}

TEST(Termination, BasicsAndSharedState) {
  const TerminationCondition never;
  EXPECT_FALSE(never());
  const TerminationCondition copy = never;
  copy.terminate();
  EXPECT_TRUE(never());  // copies share their state
  EXPECT_TRUE(TerminationCondition::after(0.0)());
  EXPECT_FALSE(TerminationCondition::after(3600.0)());
  EXPECT_FALSE(TerminationCondition::after(1e300)());  // capped, not overflowed
  EXPECT_THROW(TerminationCondition::after(-1.0), InvalidArgument);
  int calls = 0;
  const auto either = TerminationCondition::either(
      TerminationCondition(), TerminationCondition([&calls] { return ++calls >= 2; }));
  EXPECT_FALSE(either());
  EXPECT_TRUE(either());
  EXPECT_TRUE(either());  // stays true without asking again
  EXPECT_EQ(calls, 2);
}

TEST(Termination, StopsThePlannerBetweenBatchesAndDropsCutEvaluations) {
  const Scene scene = openTable();
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  Counting primitive;
  primitive.setup(ParameterSet(primitive.parameters()));
  // A budget of 10 evaluations, one thread: batches of 4, so the 11th (the third batch's third)
  // finds the budget spent, and it and the rest of its batch have no verdict.
  PlanRequest request;
  request.stop = TerminationCondition([&primitive] { return primitive.evaluations > 10; });
  const PlanResult result = runPlanner(primitive, context, request);
  EXPECT_TRUE(result.terminated);
  EXPECT_EQ(result.evaluations.size(), 10u);
  for (const auto& outcome : result.evaluations) EXPECT_EQ(outcome.reasonCode, "counted");
  EXPECT_EQ(result.rejections.at("counted"), 10);
  EXPECT_FALSE(result.rejections.contains(reason::kBudgetExhausted));

  // A condition true from the start evaluates nothing.
  Counting idle;
  idle.setup(ParameterSet(idle.parameters()));
  request.stop = TerminationCondition::after(0.0);
  const PlanResult none = runPlanner(idle, context, request);
  EXPECT_TRUE(none.terminated);
  EXPECT_TRUE(none.evaluations.empty());
  EXPECT_EQ(idle.evaluations, 0);
}

TEST(Termination, AGraspEvaluationStoppedBeforeItStartsSaysSo) {
  const Scene scene = openTable();
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  const PolicyGraspPrimitive grasp(
      {"g", "test", {.movesTarget = true, .movesOthers = true, .graspsTarget = true}});
  const auto candidates = grasp.candidates(context);
  ASSERT_FALSE(candidates.empty());
  const ActionOutcome stopped =
      grasp.evaluate(context, candidates.front(), {TerminationCondition::after(0.0)});
  EXPECT_FALSE(stopped.feasible);
  EXPECT_EQ(stopped.reasonCode, reason::kBudgetExhausted);
  const ActionOutcome done = grasp.evaluate(context, candidates.front(), {});
  EXPECT_NE(done.reasonCode, reason::kBudgetExhausted);
}

}  // namespace
}  // namespace clutterplan
