// Scene states: the initial one is the scene's samples; a sample committed to one pressure
// distribution is predicted under that one only; a grasp's predicted next state holds every
// outcome, each committed to the distribution that produced it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "clutterplan/core/error.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

constexpr GraspPolicy kClutter{true, true, 0.5, 5e-3};

Scene bundled(const std::string& name) {
  return loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / name);
}

// table_six with two samples per object.
Scene uncertainTable() {
  Scene scene = bundled("table_six.yaml");
  scene.planner.uncertaintySamples = 2;
  for (auto& object : scene.objects) object.uncertainty = PoseUncertainty{0.001, 0.001, 0.01};
  return scene;
}

SceneState committedTo(const Scene& scene, PressureDistribution pressure) {
  SceneState state = SceneState::initial(scene);
  for (auto& samples : state.objects) {
    for (auto& sample : samples) sample.pressure = pressure;
  }
  return state;
}

TEST(SceneState, TheInitialStateIsTheNominalPoseThenTheDraws) {
  const Scene scene = uncertainTable();
  const SceneState state = SceneState::initial(scene);
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  ASSERT_EQ(state.objects.size(), scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    ASSERT_EQ(state.objects[i].size(), 3u);
    EXPECT_EQ(state.objects[i][0].X_WO.x(), scene.objects[i].X_WO.x());
    EXPECT_NE(state.objects[i][1].X_WO.x(), scene.objects[i].X_WO.x());
    ASSERT_EQ(context.samplesOf(i).size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_FALSE(state.objects[i][k].pressure);
      EXPECT_EQ(context.samplesOf(i)[k].y(), state.objects[i][k].X_WO.y());
      EXPECT_TRUE(context.admits(i, k, PressureDistribution::kPeriphery));
    }
  }
  EXPECT_FALSE(state.targetHeld);
}

TEST(SceneState, AStateThatDoesNotFitTheSceneIsRefused) {
  const Scene scene = bundled("table_six.yaml");
  const auto model = std::make_shared<DirectPushModel>();
  auto refused = [&](SceneState state, const std::string& why) {
    try {
      PlanningContext context(scene, std::move(state), model);
      ADD_FAILURE() << "expected InvalidArgument: " << why;
    } catch (const InvalidArgument& e) {
      EXPECT_THAT(e.what(), HasSubstr(why));
    }
  };
  SceneState fewer = SceneState::initial(scene);
  fewer.objects.pop_back();
  refused(fewer, "the state has 5 objects, the scene 6");
  SceneState empty = SceneState::initial(scene);
  empty.objects[1].clear();
  refused(empty, "object 'can' has no pose sample");
  SceneState nan = SceneState::initial(scene);
  nan.objects[2][0].X_WO = Pose2(std::nan(""), 0.0, 0.0);
  refused(nan, "object 'bottle' has a pose sample that is not finite");
  SceneState uniform = SceneState::initial(scene);
  uniform.objects[0][0].pressure = PressureDistribution::kUniform;
  refused(uniform,
          "committed to pressure uniform, which the scene's physics.pressure does not list");
}

// Every sample committed to `center` is exactly the scene whose only distribution is center:
// the same verdicts, sentences, push distances, predictions and prediction counts.
TEST(SceneState, EverySampleCommittedToOneDistributionIsTheSceneWithOnlyThatOne) {
  const Scene both = uncertainTable();
  Scene centerOnly = both;
  centerOnly.physics.pressure = {PressureDistribution::kCenter};
  const auto model = std::make_shared<DirectPushModel>();
  const PlanningContext committed(both, committedTo(both, PressureDistribution::kCenter), model);
  const PlanningContext reference(centerOnly, model);
  const PlanningContext open(both, model);
  int feasible = 0;
  int differsFromOpen = 0;
  for (const auto& candidate : gridCandidates(both)) {
    SCOPED_TRACE(candidate.index);
    const ActionOutcome a = evaluateGrasp(committed, candidate, kClutter);
    const ActionOutcome b = evaluateGrasp(reference, candidate, kClutter);
    EXPECT_EQ(a.feasible, b.feasible);
    EXPECT_EQ(a.reason, b.reason);
    EXPECT_EQ(a.action.pushDistance, b.action.pushDistance);
    EXPECT_EQ(a.counts.predictions, b.counts.predictions);
    ASSERT_EQ(a.action.predicted.size(), b.action.predicted.size());
    for (std::size_t j = 0; j < a.action.predicted.size(); ++j) {
      EXPECT_EQ(a.action.predicted[j].pressure, PressureDistribution::kCenter);
      EXPECT_EQ(a.action.predicted[j].final.x(), b.action.predicted[j].final.x());
      EXPECT_EQ(a.action.predicted[j].final.yaw(), b.action.predicted[j].final.yaw());
    }
    feasible += a.feasible ? 1 : 0;
    differsFromOpen += a.feasible != evaluateGrasp(open, candidate, kClutter).feasible ? 1 : 0;
  }
  EXPECT_GT(feasible, 0);
  // Committing to one distribution removes hypotheses, so it can only accept more: the test
  // would be empty if no candidate told the two apart.
  EXPECT_GT(differsFromOpen, 0);
}

TEST(SceneState, AGraspPredictsTheNextStateWithEveryOutcomeCommittedToItsDistribution) {
  const Scene scene = bundled("shelf.yaml");  // the paper's Fig. 5 grasp pushes the can
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  const ActionCandidate fig5{0, 80.0, -0.02, scene.targetIndex()};
  const ActionOutcome without = evaluateGrasp(context, fig5, kClutter);
  ASSERT_TRUE(without.feasible) << without.reason;
  EXPECT_FALSE(without.next);
  EvaluationRequest request;
  request.predictNextState = true;
  const ActionOutcome with = evaluateGrasp(context, fig5, kClutter, request);
  ASSERT_TRUE(with.feasible) << with.reason;
  ASSERT_TRUE(with.next);
  const SceneState& next = *with.next;
  EXPECT_TRUE(next.targetHeld);
  ASSERT_EQ(next.objects.size(), scene.objects.size());
  const auto& pressures = scene.physics.pressure;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    SCOPED_TRACE(scene.objects[i].name);
    bool moved = false;
    for (const auto& o : with.action.predicted) moved |= o.name == scene.objects[i].name && o.moved;
    if (!moved) {  // a sample the hand leaves alone stays as it was
      ASSERT_EQ(next.objects[i].size(), 1u);
      EXPECT_FALSE(next.objects[i][0].pressure);
      EXPECT_EQ(next.objects[i][0].X_WO.x(), scene.objects[i].X_WO.x());
      continue;
    }
    // One outcome per distribution, committed to it, where the prediction puts it.
    ASSERT_EQ(next.objects[i].size(), pressures.size());
    for (std::size_t p = 0; p < pressures.size(); ++p) {
      EXPECT_EQ(next.objects[i][p].pressure, pressures[p]);
      for (const auto& o : with.action.predicted) {
        if (o.name != scene.objects[i].name || o.pressure != pressures[p]) continue;
        EXPECT_NEAR(next.objects[i][p].X_WO.x(), o.final.x(), 1e-12);
        EXPECT_NEAR(next.objects[i][p].X_WO.y(), o.final.y(), 1e-12);
      }
    }
  }

  // Planning from it: each committed outcome is the object's nominal pose under its own
  // distribution, and every outcome is predicted under that one only.
  const PlanningContext after(scene, next, std::make_shared<DirectPushModel>());
  const std::size_t can = static_cast<std::size_t>(scene.findObject("can") - &scene.objects[0]);
  ASSERT_EQ(after.samplesOf(can).size(), pressures.size());
  EXPECT_TRUE(after.admits(can, 0, pressures[0]));
  EXPECT_FALSE(after.admits(can, 0, pressures[1]));
  for (const auto& candidate : gridCandidates(scene)) {
    const ActionOutcome e = evaluateGrasp(after, candidate, kClutter);
    if (!e.feasible) continue;
    for (const auto& o : e.action.predicted) {
      if (o.name != "can") continue;
      const std::size_t p = o.pressure == pressures[0] ? 0 : 1;
      EXPECT_EQ(o.initial.x(), next.objects[can][p].X_WO.x());
    }
    break;
  }
}

}  // namespace
}  // namespace clutterplan
