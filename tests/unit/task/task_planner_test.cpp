// The task planner on the bundled task scenes: the paper's Fig. 12 situations get short
// sequences, a scene a single grasp solves gets that grasp, a transit goes around what is in its
// way, and a scene with no plan is explained. Plans depend on the seed, not on the thread count.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "clutterplan/core/error.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/hand_clearance.hpp"
#include "clutterplan/planning/push_evaluator.hpp"
#include "clutterplan/scene/scene_generator.hpp"
#include "clutterplan/task/task_json.hpp"
#include "clutterplan/task/task_planner.hpp"
#include "clutterplan/task/transit.hpp"
#include "task_primitives.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

using testing::graspAndPush;
using testing::kPushInfo;

Scene bundled(const std::string& name) {
  auto loaded = loadSceneFile(testing::sourceRoot() / "scenes" / name);
  EXPECT_TRUE(loaded.scene.has_value()) << loaded.diagnostics.format();
  return *loaded.scene;
}

TaskRequest requestFor(const Scene& scene) {
  TaskRequest request = taskRequestFor(scene);
  request.timeBudgetS = 600.0;  // the node budget cuts, so results do not depend on the machine
  return request;
}

TaskResult plan(const Scene& scene, const TaskRequest& request) {
  return planTask(scene, graspAndPush(), std::make_shared<DirectPushModel>(), request);
}

// The hand keeps `clearance` along every segment of the transit (checked every millimetre).
void expectClearTransit(const PlanningContext& context, const std::vector<Pose2>& transit,
                        double clearance) {
  ASSERT_GE(transit.size(), 2u);
  // The last segment is the straight approach, which may end touching the target.
  for (std::size_t i = 1; i + 1 < transit.size(); ++i) {
    const Pose2& a = transit[i - 1];
    const Pose2& b = transit[i];
    const double length = (b.translation() - a.translation()).norm();
    const int steps = std::max(1, static_cast<int>(length / 0.001));
    for (int s = 0; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      const Pose2 X(a.translation() + t * (b.translation() - a.translation()),
                    a.yaw() + t * wrapAngle(b.yaw() - a.yaw()));
      EXPECT_GE(handClearance(context, X, clearance).distance, clearance * 0.999)
          << "segment " << i << " at t = " << t;
    }
  }
}

// handKeepsClearance answers what handClearance's distance says, over hand poses all over a
// dense shelf (most within the clearance of something, many clear).
TEST(TaskPlanner, KeepingClearanceIsWhatTheClearanceSays) {
  DenseShelfOptions shelf;
  shelf.cylinders = 20;
  const Scene scene = generateDenseShelf(shelf);
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-0.1, 0.7);
  std::uniform_real_distribution<double> y(-0.2, 0.7);
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  int clear = 0;
  for (int i = 0; i < 4000; ++i) {
    const Pose2 X_WH(x(rng), y(rng), yaw(rng));
    for (const double clearance : {0.0, 0.005, 0.02}) {
      const bool keeps = handClearance(context, X_WH, clearance).distance >= clearance;
      ASSERT_EQ(handKeepsClearance(context, X_WH, clearance), keeps)
          << "hand at " << X_WH.x() << ", " << X_WH.y() << ", " << X_WH.yaw() << ", clearance "
          << clearance;
      clear += keeps;
    }
  }
  EXPECT_GT(clear, 1000);
  EXPECT_LT(clear, 11000);
}

TEST(TaskPlanner, ASceneOneGraspSolvesGetsThatGrasp) {
  const Scene scene = bundled("shelf.yaml");
  const TaskResult result = plan(scene, requestFor(scene));
  ASSERT_TRUE(result.plan.has_value()) << result.explanation.summary;
  ASSERT_EQ(result.plan->steps.size(), 1u);
  const TaskStep& grasp = result.plan->steps[0];
  EXPECT_EQ(grasp.action.primitive, "clutter_grasp");
  EXPECT_EQ(grasp.action.candidate.object, scene.targetIndex());
  EXPECT_TRUE(result.plan->predicted.targetHeld);
  EXPECT_EQ(result.nodesExpanded, 1);
  // The transit starts at the rest pose and ends at the grasp's start.
  EXPECT_LT((grasp.transit.front().translation() - defaultRestPose(scene).translation()).norm(),
            1e-12);
  EXPECT_LT((grasp.transit.back().translation() - grasp.action.X_WH_start.translation()).norm(),
            1e-12);
}

// The smallest gap the actions of `plan` leave between what they push and an obstacle or
// another object that were at least `clearance` apart before (each object under each of its
// distributions; a pushed object along its path where the other stands still, where both move
// where they end; the object a pick lifts left out). The grasp of a one-step plan is left out.
double closestNewGap(const Scene& scene, const TaskPlan& plan, double clearance) {
  double closest = std::numeric_limits<double>::infinity();
  auto footprint = [&](const ObjectOutcome& o, const Pose2& X_WO) {
    return RoundedConvex::fromShape(scene.findObject(o.name)->shape, X_WO);
  };
  for (std::size_t i = 0; i < plan.steps.size() && plan.steps.size() > 1; ++i) {
    const PlannedAction& action = plan.steps[i].action;
    const std::string lifted =
        action.X_WH_place ? scene.objects[action.candidate.object].name : std::string();
    for (const ObjectOutcome& a : action.predicted) {
      if (!a.moved || a.name == lifted) continue;
      auto consider = [&](const RoundedConvex& before, const std::vector<RoundedConvex>& after,
                          bool alongThePath) {
        if (separation(footprint(a, a.initial), before) < clearance) return;
        for (const RoundedConvex& other : after) {
          closest = std::min(closest, separation(footprint(a, a.final), other));
          if (!alongThePath) continue;
          for (const Pose2& X_WO : a.path) {
            closest = std::min(closest, separation(footprint(a, X_WO), other));
          }
        }
      };
      for (const Obstacle& obstacle : scene.obstacles) {
        const RoundedConvex region = RoundedConvex::fromShape(obstacle.shape, obstacle.X_WO);
        consider(region, {region}, true);
      }
      for (const ObjectOutcome& b : action.predicted) {
        if (b.name == a.name || b.name == lifted) continue;
        consider(footprint(b, b.initial), {footprint(b, b.final)}, !b.moved);
      }
    }
  }
  return closest;
}

// Every action a later one builds on leaves what it pushed the push clearance from everything
// it did not start that close to (on these shelves, without it, plans leave gaps of 0.4 mm; with
// it, the closest is 1.08 mm: with one compiler, as plans differ with the last bits of their
// numbers).
TEST(TaskPlanner, ActionsThatLaterOnesBuildOnLeaveThePushClearance) {
  double closest = std::numeric_limits<double>::infinity();
  int plans = 0;
  for (std::uint64_t seed : {3u, 17u}) {
    DenseShelfOptions shelf;
    shelf.cylinders = 15;
    shelf.seed = seed;
    const Scene scene = generateDenseShelf(shelf);
    TaskRequest request = requestFor(scene);
    request.maxActions = 6;
    ASSERT_EQ(request.pushClearance, 0.001);
    const TaskResult result = plan(scene, request);
    if (!result.plan || result.plan->steps.size() < 2) continue;
    ++plans;
    closest = std::min(closest, closestNewGap(scene, *result.plan, 0.001));
  }
  EXPECT_GE(plans, 1);
  EXPECT_GE(closest, 0.001 - kPredictionOverlapTolerance - 1e-9);
}

TEST(TaskPlanner, Fig12aTouchingObjectsArePushedApartFirst) {
  const Scene scene = bundled("task_fig12a_touching.yaml");
  const TaskResult result = plan(scene, requestFor(scene));
  ASSERT_TRUE(result.plan.has_value()) << result.explanation.summary;
  const auto& steps = result.plan->steps;
  ASSERT_GE(steps.size(), 2u);
  ASSERT_LE(steps.size(), 3u);
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
    EXPECT_EQ(steps[i].action.primitive, "push");
    EXPECT_NE(steps[i].action.candidate.object, scene.targetIndex());
    EXPECT_GT(steps[i].backOut, 0.0);
  }
  EXPECT_EQ(steps.back().action.primitive, "clutter_grasp");
  // Without the push the hand cannot reach any grasp: one action is not enough.
  TaskRequest one = requestFor(scene);
  one.maxActions = 1;
  const TaskResult none = plan(scene, one);
  EXPECT_FALSE(none.plan.has_value());
  EXPECT_THAT(none.explanation.summary, HasSubstr("within 1 action"));
}

TEST(TaskPlanner, Fig12bTheObjectBehindTheTargetIsMovedFirst) {
  const Scene scene = bundled("task_fig12b_no_room_behind.yaml");
  const TaskResult result = plan(scene, requestFor(scene));
  ASSERT_TRUE(result.plan.has_value()) << result.explanation.summary;
  const auto& steps = result.plan->steps;
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].action.primitive, "push");
  EXPECT_EQ(scene.objects[steps[0].action.candidate.object].name, "cereal");
  EXPECT_EQ(steps[1].action.primitive, "clutter_grasp");
  // Each transit keeps its clearance in the state it moves through.
  const PlanningContext before(scene, std::make_shared<DirectPushModel>());
  expectClearTransit(before, steps[0].transit, 0.005);
}

TEST(TaskPlanner, ATransitGoesAroundWhatIsInItsWay) {
  const Scene scene = bundled("task_transit_around.yaml");
  const TaskResult result = plan(scene, requestFor(scene));
  ASSERT_TRUE(result.plan.has_value()) << result.explanation.summary;
  ASSERT_EQ(result.plan->steps.size(), 1u);
  const auto& transit = result.plan->steps[0].transit;
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  // The straight way is blocked by the divider; the transit is not.
  const WorldRect bounds = transitBounds(context, {transit.front()});
  bool blocked = false;
  for (int s = 0; s <= 100; ++s) {
    const double t = s / 100.0;
    const Pose2 X(transit.front().translation() + t * (transit[transit.size() - 2].translation() -
                                                       transit.front().translation()),
                  0.0);
    blocked = blocked || !handIsClear(context, X, 0.005, bounds);
  }
  EXPECT_TRUE(blocked);
  EXPECT_GT(transit.size(), 3u);
  expectClearTransit(context, transit, 0.005);
}

TEST(TaskPlanner, NoPlanIsExplainedByWhatBlocksAndWhatWasTried) {
  const Scene scene = bundled("task_no_plan.yaml");
  const TaskResult result = plan(scene, requestFor(scene));
  ASSERT_FALSE(result.plan.has_value());
  EXPECT_FALSE(result.terminated);
  const TaskExplanation& e = result.explanation;
  ASSERT_FALSE(e.blockers.empty());
  EXPECT_EQ(scene.objects[e.blockers[0].object].name, "can");
  EXPECT_GT(e.blockers[0].graspsBlocked, 0);
  const auto& tried = e.blockers[0].tried.at("push");
  EXPECT_GT(tried.evaluated, 0);
  EXPECT_EQ(tried.feasible, 0);
  EXPECT_FALSE(tried.example.empty());
  EXPECT_THAT(e.summary, HasSubstr("'can'"));
  EXPECT_GT(e.graspRejections.at("pushed_object_collides"), 0);
}

// Everything but the timing, as the JSON has it.
std::string withoutTimes(const Scene& scene, const TaskResult& result) {
  std::string json = taskResultToJson(scene, result);
  for (const char* key : {"\"planning_time_s\":", "\"time_to_first_plan_s\":"}) {
    const auto at = json.find(key);
    json.erase(at, json.find(',', at) - at);
  }
  return json;
}

TEST(TaskPlanner, APickClearsWhatNoPushCan) {
  const Scene scene = bundled("task_pick_place.yaml");
  // With pushes alone there is no plan (task_no_plan.yaml is the same corridor).
  EXPECT_FALSE(plan(scene, requestFor(scene)).plan.has_value());
  const TaskRequest request = requestFor(scene);
  const TaskResult result = planTask(scene, testing::graspPushAndPickPlace(),
                                     std::make_shared<DirectPushModel>(), request);
  ASSERT_TRUE(result.plan.has_value()) << result.explanation.summary;
  ASSERT_EQ(result.plan->steps.size(), 2u);
  const TaskStep& pick = result.plan->steps[0];
  EXPECT_EQ(pick.action.primitive, "pick_place");
  EXPECT_EQ(scene.objects[pick.action.candidate.object].name, "can");
  ASSERT_TRUE(pick.action.X_WH_place);
  // Carried over the place pose, then back over the rest pose, where the next transit starts.
  ASSERT_EQ(pick.carry.size(), 2u);
  EXPECT_EQ(pick.carry.back().translation(), request.X_WH_rest.translation());
  EXPECT_EQ(result.plan->steps[1].transit.front().translation(), request.X_WH_rest.translation());
  // The carry counts as hand travel.
  EXPECT_GT(pick.travel(),
            (pick.action.X_WH_place->translation() - pick.action.X_WH_end().translation()).norm());
  // Every sample of the can rests in the place region after the plan.
  const WorldRect region = placeRegionOf(scene);
  for (const auto& sample : result.plan->predicted.objects[pick.action.candidate.object]) {
    EXPECT_TRUE(region.contains(sample.X_WO.translation()));
  }
  EXPECT_EQ(result.plan->steps[1].action.primitive, "clutter_grasp");
}

// A 20-cylinder shelf whose target only a lane from the open front reaches: the hand cannot pass
// between the cylinders, so those in the lane are lifted out, from the outside in, before the
// grasp. The estimate of what is still in the way leads the search down that lane; breadth first
// (every state of one action before any of two, as the search went before) the first plan takes
// 153 states.
TEST(TaskPlanner, ALaneIsClearedFromTheOutsideIn) {
  DenseShelfOptions shelf;
  shelf.cylinders = 20;
  shelf.seed = 3;
  const Scene scene = generateDenseShelf(shelf);
  TaskRequest request = requestFor(scene);
  request.maxActions = 6;
  const TaskResult result = planTask(scene, testing::graspPushAndPickPlace(),
                                     std::make_shared<DirectPushModel>(), request);
  ASSERT_TRUE(result.plan.has_value()) << result.explanation.summary;
  const auto& steps = result.plan->steps;
  EXPECT_GE(steps.size(), 4u);
  EXPECT_LE(result.nodesToFirstPlan, 100);
  EXPECT_EQ(steps.back().action.primitive, "clutter_grasp");
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
    EXPECT_NE(steps[i].action.candidate.object, scene.targetIndex()) << "step " << i + 1;
  }
}

TEST(TaskPlanner, PlansDependOnTheSeedNotOnTheThreadCount) {
  const Scene scene = bundled("task_fig12a_touching.yaml");
  TaskRequest one = requestFor(scene);
  TaskRequest two = one;
  two.threads = 2;
  const TaskResult a = plan(scene, one);
  const TaskResult b = plan(scene, two);
  ASSERT_TRUE(a.plan.has_value());
  EXPECT_EQ(withoutTimes(scene, a), withoutTimes(scene, b));
  EXPECT_EQ(a.nodesExpanded, b.nodesExpanded);
}

TEST(TaskPlanner, ABudgetCutsTheSearchAndSaysSo) {
  const Scene scene = bundled("task_fig12a_touching.yaml");
  TaskRequest request = requestFor(scene);
  request.nodeBudget = 1;
  const TaskResult result = plan(scene, request);
  EXPECT_FALSE(result.plan.has_value());
  EXPECT_TRUE(result.terminated);
  EXPECT_EQ(result.nodesExpanded, 1);
  EXPECT_THAT(result.explanation.summary, HasSubstr("budget"));

  request.nodeBudget = 200;
  request.stop = TerminationCondition([] { return true; });
  const TaskResult stopped = plan(scene, request);
  EXPECT_TRUE(stopped.terminated);
  EXPECT_EQ(stopped.nodesExpanded, 0);
}

TEST(TaskPlanner, NeedsAPrimitiveThatGraspsTheTarget) {
  const Scene scene = bundled("shelf.yaml");
  EXPECT_THROW(planTask(scene, {std::make_shared<PushPrimitive>(kPushInfo)},
                        std::make_shared<DirectPushModel>(), requestFor(scene)),
               InvalidArgument);
}

TEST(TaskPlanner, TheDefaultRestPoseFacesTheApproachFromOutsideTheScene) {
  const Scene shelf = bundled("shelf.yaml");  // approaches 30–150°: the robot is at −y
  const Pose2 rest = defaultRestPose(shelf);
  EXPECT_NEAR(rest.yawDegrees(), 90.0, 1e-9);
  for (const auto& o : shelf.objects) EXPECT_LT(rest.y(), o.X_WO.y() - 0.25);
  const Scene table = bundled("table_six.yaml");  // every direction: from −x, facing +x
  EXPECT_NEAR(defaultRestPose(table).yawDegrees(), 0.0, 1e-9);
}

TEST(Transit, TheStraightMotionWhenItIsClearAndTheSameMotionForTheSameSeed) {
  const Scene scene = bundled("task_transit_around.yaml");
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  TransitRequest request;
  request.X_WH_from = Pose2(-0.3, 0.0, 0.0);
  request.X_WH_to = Pose2(-0.2, 0.1, 0.5);
  request.bounds = transitBounds(context, {request.X_WH_from});
  const Transit straight = planTransit(context, request);
  ASSERT_TRUE(straight.found) << straight.failure;
  EXPECT_EQ(straight.waypoints.size(), 2u);
  EXPECT_NEAR(straight.length(), std::hypot(0.1, 0.1), 1e-12);

  request.X_WH_to = Pose2(0.19, 0.0, 0.0);  // behind the divider
  const Transit a = planTransit(context, request);
  const Transit b = planTransit(context, request);
  ASSERT_TRUE(a.found) << a.failure;
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) {
    EXPECT_EQ(a.waypoints[i].translation(), b.waypoints[i].translation());
  }
  EXPECT_GT(a.length(), 0.5);  // round the divider's end, not through it
}

TEST(Transit, AnEndInCollisionIsAFailureThatSaysWhatItTouches) {
  const Scene scene = bundled("task_transit_around.yaml");
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  TransitRequest request;
  request.X_WH_from = Pose2(-0.3, 0.0, 0.0);
  request.X_WH_to = Pose2(0.10, 0.0, 0.0);  // on the divider
  request.bounds = transitBounds(context, {request.X_WH_from});
  const Transit t = planTransit(context, request);
  EXPECT_FALSE(t.found);
  EXPECT_THAT(t.failure, HasSubstr("goal"));
  EXPECT_THAT(t.failure, HasSubstr("'divider'"));
}

}  // namespace
}  // namespace clutterplan
