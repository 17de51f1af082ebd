// Determinism: for a fixed scene and seed, the chosen grasp and every predicted pose are the
// same, bit for bit, on 1 and 2 threads, and with push tables built in the run or loaded from
// disk. A digest of them is compared, not a tolerance.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>

#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/planner.hpp"
#include "clutterplan/pushdb/cached_push_model.hpp"
#include "task_primitives.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

// Every number that says what the plan is, printed exactly (%a: the double's bits).
std::string digest(const PlanResult& result) {
  std::string out;
  for (const auto& e : result.evaluations) {
    out +=
        fmt::format("{} {:a} {:a} {} {}|", e.action.candidate.index, e.action.candidate.approachDeg,
                    e.action.candidate.lateralOffset, e.feasible, e.reasonCode);
  }
  const auto* plan = result.plan();
  if (plan == nullptr) return out + "none";
  const PlannedAction& a = plan->action;
  out += fmt::format("start {:a} {:a} {:a} push {:a}|", a.X_WH_start.x(), a.X_WH_start.y(),
                     a.X_WH_start.yaw(), a.pushDistance);
  for (const auto& o : a.predicted) {
    out += fmt::format("{} {} {:a} {:a} {:a}|", o.name, toString(o.pressure), o.final.x(),
                       o.final.y(), o.final.yaw());
    for (const auto& X : o.path) out += fmt::format("{:a},{:a},{:a};", X.x(), X.y(), X.yaw());
  }
  return out;
}

std::string planWith(const Scene& scene, std::shared_ptr<const ObjectPushModel> model,
                     int threads) {
  const PolicyGraspPrimitive primitive(testing::kClutterGraspInfo);
  const PlanningContext context(scene, std::move(model));
  PlanRequest request;
  request.threads = threads;
  request.seed = scene.planner.seed;
  return digest(runPlanner(primitive, context, request));
}

TEST(Determinism, TheSamePlanOnOneAndTwoThreadsWithTablesBuiltOrLoaded) {
  Scene scene = loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / "shelf.yaml");
  scene.planner.uncertaintySamples = 3;  // samples too: their draws must not depend on threads
  for (auto& o : scene.objects) o.uncertainty = PoseUncertainty{0.002, 0.002, 0.02};
  const auto dir = testing::scratchDir("determinism_cache");
  std::string built;
  {
    PushDatabase database(dir);  // empty: every table is built here
    built = planWith(scene, std::make_shared<CachedPushModel>(scene, database), 1);
    EXPECT_EQ(planWith(scene, std::make_shared<CachedPushModel>(scene, database), 2), built);
  }
  PushDatabase reopened(dir);  // the same tables, read from disk
  EXPECT_EQ(planWith(scene, std::make_shared<CachedPushModel>(scene, reopened), 1), built);
  EXPECT_EQ(planWith(scene, std::make_shared<CachedPushModel>(scene, reopened), 2), built);
  EXPECT_NE(built.find("start "), std::string::npos) << "the shelf has a plan";
  // The engine alone, too.
  const auto direct = std::make_shared<DirectPushModel>();
  EXPECT_EQ(planWith(scene, direct, 2), planWith(scene, direct, 1));
}

}  // namespace
}  // namespace clutterplan
