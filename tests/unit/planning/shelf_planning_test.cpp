// The paper's shelf (Fig. 1, 5, 6) planned with the three grasp policies, using the engine
// directly (the push database gives the same predictions faster; see the pushdb tests).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"
#include "clutterplan/planning/planner.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

class PolicyPrimitive final : public ActionPrimitive {
 public:
  PolicyPrimitive(std::string name, bool targetMayMove, bool othersMayMove)
      : name_(std::move(name)), target_(targetMayMove), others_(othersMayMove) {}
  std::string name() const override { return name_; }
  std::string description() const override { return "test policy"; }
  std::vector<ParameterDecl> parameters() const override { return graspParameters(); }
  CandidateEvaluation evaluate(const PlanningContext& context,
                               const GraspCandidate& candidate) const override {
    return evaluateGrasp(context, candidate, graspPolicyFrom(context.parameters(), target_, others_));
  }

 private:
  std::string name_;
  bool target_;
  bool others_;
};

Scene shelf(const std::string& file) {
  return loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / file);
}

PlanResult planWith(const Scene& scene, const PolicyPrimitive& primitive, bool all) {
  PlanningContext context(scene, ParameterSet(primitive.parameters()),
                          std::make_shared<DirectPushModel>());
  PlanRequest request;
  request.evaluateAll = all;
  request.seed = scene.planner.seed;
  return runPlanner(primitive, context, request);
}

const PolicyPrimitive kClutter("clutter_grasp", true, true);
const PolicyPrimitive kPush("push_grasp", true, false);
const PolicyPrimitive kStatic("static_grasp", false, false);

TEST(ShelfPlanning, ClutterGraspMovesObstaclesWhereStaticGraspFindsNothing) {
  const Scene scene = shelf("shelf.yaml");
  const auto clutter = planWith(scene, kClutter, true);
  const auto stat = planWith(scene, kStatic, true);
  const auto push = planWith(scene, kPush, true);
  EXPECT_EQ(stat.feasibleCount, 0);
  EXPECT_GT(clutter.feasibleCount, 0);
  EXPECT_GE(clutter.feasibleCount, push.feasibleCount);
  EXPECT_GE(push.feasibleCount, stat.feasibleCount);
  // At least one feasible clutter grasp moves an object other than the target.
  bool movesObstacle = false;
  for (const auto& e : clutter.evaluations) {
    if (!e.feasible) continue;
    for (const auto& o : e.predicted) movesObstacle |= o.moved && o.name != "juice";
  }
  EXPECT_TRUE(movesObstacle);
  std::string counts;
  for (const auto& [code, n] : clutter.rejections) counts += code + "=" + std::to_string(n) + " ";
  RecordProperty("clutter_rejections", counts);
}

}  // namespace
}  // namespace clutterplan
