// Regression guard for optimisations of the grasp evaluator (docs/benchmarks.md): the verdict
// counts of clutter_grasp over every candidate of the shelf scenes, recorded before the hot path
// was reworked, with the engine and with the push database; and the push database's lazily read
// trajectories against the whole ones, with and without a graspable travel asked for.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"
#include "clutterplan/pushdb/cached_push_model.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

using Counts = std::map<std::string, int>;  // reason code ("feasible" for feasible) → candidates

Counts clutterVerdicts(const Scene& scene, std::shared_ptr<const ObjectPushModel> model) {
  const PlanningContext context(scene, std::move(model));
  const GraspPolicy policy = graspPolicyFrom(ParameterSet(graspParameters()), true, true);
  Counts counts;
  for (const auto& candidate : gridCandidates(scene)) {
    const ActionOutcome e = evaluateGrasp(context, candidate, policy);
    ++counts[e.feasible ? std::string("feasible") : e.reasonCode];
  }
  return counts;
}

Scene scene(const std::string& file) {
  return loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / file);
}

TEST(GraspVerdictRegression, EngineCountsOnTheShelfScenesAreUnchanged) {
  const auto direct = std::make_shared<DirectPushModel>();
  EXPECT_EQ(clutterVerdicts(scene("shelf.yaml"), direct), (Counts{{"feasible", 13},
                                                                  {"hand_hits_obstacle", 7},
                                                                  {"pushed_object_collides", 16},
                                                                  {"target_not_graspable", 133}}));
  EXPECT_EQ(clutterVerdicts(scene("shelf_fig6_object.yaml"), direct),
            (Counts{{"feasible", 6},
                    {"hand_hits_obstacle", 7},
                    {"pushed_object_collides", 23},
                    {"target_not_graspable", 133}}));
  EXPECT_EQ(clutterVerdicts(scene("shelf_fig6_wall.yaml"), direct),
            (Counts{{"feasible", 4},
                    {"hand_hits_obstacle", 13},
                    {"pushed_object_collides", 18},
                    {"target_not_graspable", 134}}));
}

TEST(GraspVerdictRegression, PushDatabaseCountsOnTheShelfScenesAreUnchanged) {
  PushDatabase database(defaultPushCacheDir());
  const Scene shelf = scene("shelf.yaml");
  // Since the lookup is consistent and doubtful lookups are bounded or go to the engine, the
  // push database gives the engine's feasible grasps. One candidate (140°, +2 cm) is rejected
  // for another reason: every table row says the juice never becomes graspable under the
  // periphery distribution, which bounded lookups trust, where the engine finds it graspable
  // and the hand then hits the left wall.
  EXPECT_EQ(clutterVerdicts(shelf, std::make_shared<CachedPushModel>(shelf, database)),
            (Counts{{"feasible", 13},
                    {"hand_hits_obstacle", 6},
                    {"pushed_object_collides", 16},
                    {"target_not_graspable", 134}}));
  const Scene wall = scene("shelf_fig6_wall.yaml");
  EXPECT_EQ(clutterVerdicts(wall, std::make_shared<CachedPushModel>(wall, database)),
            (Counts{{"feasible", 4},
                    {"hand_hits_obstacle", 13},
                    {"pushed_object_collides", 18},
                    {"target_not_graspable", 134}}));
}

TEST(GraspVerdictRegression, LazyTrajectoriesEqualWholeOnes) {
  PushDatabase database(defaultPushCacheDir());
  const Scene shelf = scene("shelf.yaml");
  const CachedPushModel model(shelf, database);
  for (std::size_t object = 0; object < shelf.objects.size(); ++object) {
    for (const Pose2& X_H0O : {Pose2(0.08, 0.0, 0.0), Pose2(0.1, 0.02, 0.3),
                               Pose2(0.07, -0.03, -1.0), Pose2(0.2, 0.3, 0.0)}) {
      for (const double distance : {1e-6, 0.0375, 0.1234, 0.3}) {
        for (const bool stop : {false, true}) {
          PushOptions options;
          options.distance = distance;
          options.stopWhenGraspable = stop;
          const PushResult whole =
              model.predict(shelf, object, PressureDistribution::kCenter, X_H0O, options);
          const LazyPushResult lazy =
              model.predictLazy(shelf, object, PressureDistribution::kCenter, X_H0O, options);
          ASSERT_EQ(lazy.size(), whole.trajectory.size());
          EXPECT_EQ(lazy.moved, whole.moved);
          EXPECT_EQ(lazy.graspableTravel, whole.graspableTravel);
          for (std::size_t i = 0; i < lazy.size(); ++i) {
            // Bit for bit: the evaluator's verdicts must not depend on which it uses.
            EXPECT_EQ(lazy.travel(i), whole.trajectory[i].travel);
            EXPECT_EQ(lazy.pose(i).x(), whole.trajectory[i].X_H0O.x());
            EXPECT_EQ(lazy.pose(i).y(), whole.trajectory[i].X_H0O.y());
            EXPECT_EQ(lazy.pose(i).yaw(), whole.trajectory[i].X_H0O.yaw());
          }
        }
      }
    }
  }
}

// A push that does not stop where the object becomes graspable, asked for no graspable travel
// (PushOptions::findGraspableTravel, as the grasp evaluator asks for the pushes to d): the same
// trajectory bit for bit, and no graspable travel where a lookup answers. A push that stops there
// finds it regardless.
TEST(GraspVerdictRegression, APushAskedForNoGraspableTravelIsTheSameTrajectory) {
  PushDatabase database(defaultPushCacheDir());
  const Scene shelf = scene("shelf.yaml");
  const CachedPushModel model(shelf, database);
  int lookedUp = 0;
  int leftOut = 0;
  for (std::size_t object = 0; object < shelf.objects.size(); ++object) {
    for (const Pose2& X_H0O : {Pose2(0.08, 0.0, 0.0), Pose2(0.1, 0.02, 0.3),
                               Pose2(0.07, -0.03, -1.0), Pose2(0.09, 0.01, 2.0)}) {
      for (const double distance : {0.0375, 0.1234, 0.3}) {
        for (const bool stop : {false, true}) {
          PushOptions asked;
          asked.distance = distance;
          asked.stopWhenGraspable = stop;
          PushOptions notAsked = asked;
          notAsked.findGraspableTravel = false;
          const LazyPushResult with =
              model.predictLazy(shelf, object, PressureDistribution::kCenter, X_H0O, asked);
          const LazyPushResult without =
              model.predictLazy(shelf, object, PressureDistribution::kCenter, X_H0O, notAsked);
          ASSERT_EQ(without.size(), with.size());
          EXPECT_EQ(without.moved, with.moved);
          EXPECT_EQ(without.fallbackReason == nullptr, with.fallbackReason == nullptr);
          for (std::size_t i = 0; i < with.size(); ++i) {
            EXPECT_EQ(without.travel(i), with.travel(i));
            EXPECT_EQ(without.pose(i).x(), with.pose(i).x());
            EXPECT_EQ(without.pose(i).y(), with.pose(i).y());
            EXPECT_EQ(without.pose(i).yaw(), with.pose(i).yaw());
          }
          if (stop || with.fallbackReason != nullptr) {
            EXPECT_EQ(without.graspableTravel, with.graspableTravel);
          } else {
            ++lookedUp;
            EXPECT_FALSE(without.graspableTravel.has_value());
            leftOut += with.graspableTravel.has_value();
          }
        }
      }
    }
  }
  EXPECT_GT(lookedUp, 20);
  EXPECT_GT(leftOut, 5);  // the search it spares finds a travel in these
}

}  // namespace
}  // namespace clutterplan
