// Perturbed replays (docs/validation.md, "Perturbed replays"): the true poses are drawn from the
// scene's stated uncertainty, overlapping draws are redrawn, and a replay succeeds only if the
// target is grasped and nothing the plan does not intend happens.
#include <gtest/gtest.h>

#include <functional>

#include "box2d_checker.hpp"
#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/planning/perturbation_check.hpp"

namespace clutterplan::box2d {
namespace {

// A checker whose replay a test scripts from the drawn world.
class ScriptedChecker final : public PlanChecker {
 public:
  std::function<void(const Scene&, ReplayResult&)> script;
  std::string name() const override { return "scripted"; }
  std::string description() const override { return "test"; }
  ReplayResult replay(const Scene& scene, const ParameterSet&,
                      const ReplayRequest&) const override {
    ReplayResult r;
    for (const auto& o : scene.objects) r.trajectories_W.push_back({{0.0, o.X_WO}});
    r.targetGrasped = true;
    if (script) script(scene, r);
    worlds.push_back(scene);
    return r;
  }
  mutable std::vector<Scene> worlds;
};

Scene threeObjects(double sigma) {
  Scene scene;
  scene.hand = Hand::pr2();
  scene.physics.pressure = {PressureDistribution::kCenter, PressureDistribution::kPeriphery};
  const PoseUncertainty u{sigma, sigma, degToRad(3.0)};
  scene.objects.push_back(
      {"target", Box(Vec2(0.05, 0.05)), Pose2(0.3, 0.3, 0.0), true, u, std::nullopt});
  scene.objects.push_back({"pushed", Circle(0.03), Pose2(0.4, 0.3, 0.0), false, u, std::nullopt});
  scene.objects.push_back(
      {"exact", Circle(0.03), Pose2(0.3, 0.45, 0.0), false, std::nullopt, std::nullopt});
  scene.obstacles.push_back({"wall", Box(Vec2(0.02, 0.5)), Pose2(0.6, 0.3, 0.0)});
  return scene;
}

PlannedAction pushing(const std::string& name) {
  PlannedAction grasp;
  ObjectOutcome o;
  o.name = name;
  o.moved = true;
  grasp.predicted.push_back(o);
  return grasp;
}

TEST(PerturbedReplays, DrawsFollowTheStatedUncertaintyAndAreSeeded) {
  const Scene scene = threeObjects(0.005);
  ScriptedChecker checker;
  PerturbationOptions options;
  options.draws = 200;
  options.seed = 11;
  const auto check = checkUnderPerturbation(checker, ParameterSet(checker.parameters()), scene,
                                            pushing("pushed"), options);
  ASSERT_EQ(check.replays.size(), 200u);
  EXPECT_EQ(check.succeeded(), 200);
  double sum = 0.0, sumSq = 0.0;
  bool mixed = false;
  for (const auto& r : check.replays) {
    const double dx = r.X_WO[0].x() - 0.3;
    sum += dx;
    sumSq += dx * dx;
    EXPECT_EQ(r.X_WO[2].translation(), Vec2(0.3, 0.45));  // no uncertainty stated: exact
    mixed = mixed || r.pressures[0] != r.pressures[1];
  }
  EXPECT_NEAR(sum / 200, 0.0, 0.0015);
  EXPECT_NEAR(std::sqrt(sumSq / 200), 0.005, 0.001);
  EXPECT_TRUE(mixed);  // each object's distribution is drawn on its own
  // The checker replays the drawn world.
  EXPECT_EQ(checker.worlds[5].objects[0].X_WO.x(), check.replays[5].X_WO[0].x());

  options.draws = 3;
  const auto again = checkUnderPerturbation(checker, ParameterSet(checker.parameters()), scene,
                                            pushing("pushed"), options);
  EXPECT_EQ(again.replays[2].X_WO[1].x(), check.replays[2].X_WO[1].x());
  options.seed = 12;
  const auto other = checkUnderPerturbation(checker, ParameterSet(checker.parameters()), scene,
                                            pushing("pushed"), options);
  EXPECT_NE(other.replays[2].X_WO[1].x(), check.replays[2].X_WO[1].x());
}

TEST(PerturbedReplays, OverlappingDrawsAreRedrawnAndHopelessOnesRefused) {
  Scene scene = threeObjects(0.01);
  scene.objects[1].X_WO = Pose2(0.3 + 0.0551, 0.3, 0.0);  // 0.1 mm from the target
  ScriptedChecker checker;
  PerturbationOptions options;
  options.draws = 50;
  const auto check = checkUnderPerturbation(checker, ParameterSet(checker.parameters()), scene,
                                            pushing("pushed"), options);
  int redraws = 0;
  for (const auto& r : check.replays) {
    redraws += r.redraws;
    const auto a = RoundedConvex::fromShape(scene.objects[0].shape, r.X_WO[0]);
    const auto b = RoundedConvex::fromShape(scene.objects[1].shape, r.X_WO[1]);
    EXPECT_FALSE(overlapsDeeperThan(a, b, 0.0));
  }
  EXPECT_GT(redraws, 5);
  // Two objects on top of each other: no draw separates them.
  scene.objects[1].X_WO = scene.objects[0].X_WO;
  scene.objects[1].uncertainty = PoseUncertainty{1e-4, 1e-4, 0.0};
  scene.objects[0].uncertainty = PoseUncertainty{1e-4, 1e-4, 0.0};
  EXPECT_THROW(checkUnderPerturbation(checker, ParameterSet(checker.parameters()), scene,
                                      pushing("pushed"), options),
               InvalidArgument);
  for (auto& o : scene.objects) o.uncertainty.reset();
  EXPECT_THROW(checkUnderPerturbation(checker, ParameterSet(checker.parameters()), scene,
                                      pushing("pushed"), options),
               InvalidArgument);
}

TEST(PerturbedReplays, SuccessNeedsTheGraspAndNothingUnintended) {
  const Scene scene = threeObjects(0.002);
  PerturbationOptions options;
  options.draws = 1;
  auto failureWith = [&](std::function<void(const Scene&, ReplayResult&)> script) {
    ScriptedChecker checker;
    checker.script = std::move(script);
    return checkUnderPerturbation(checker, ParameterSet(checker.parameters()), scene,
                                  pushing("pushed"), options)
        .replays[0]
        .failure;
  };
  EXPECT_EQ(failureWith(nullptr), "");
  EXPECT_EQ(failureWith([](const Scene&, ReplayResult& r) { r.targetGrasped = false; }),
            "the target is not between the fingers");
  EXPECT_EQ(failureWith([](const Scene&, ReplayResult& r) {
              r.contacts.push_back({"pushed", "wall", 0.1, false});
            }),
            "'pushed' touched obstacle 'wall'");
  // The plan moves "pushed" only: touching an object the plan leaves alone fails only if that
  // one moves (here it does not), and the target is judged by the grasp alone.
  EXPECT_EQ(failureWith([](const Scene&, ReplayResult& r) {
              r.contacts.push_back({"target", "pushed", 0.1, false});
            }),
            "");
  // An object the plan leaves alone that moves, however it was moved.
  const std::string moved = failureWith([](const Scene& world, ReplayResult& r) {
    r.trajectories_W[2].push_back({0.1, world.objects[2].X_WO * Pose2(0.004, 0.0, 0.0)});
  });
  EXPECT_EQ(moved, "'exact', which the plan leaves alone, moved 4.0 mm and 0.0 deg");
  EXPECT_EQ(failureWith([](const Scene& world, ReplayResult& r) {
              r.trajectories_W[0].push_back({0.1, world.objects[0].X_WO * Pose2(0.004, 0.0, 0.0)});
            }),
            "");
  // Two objects the plan moves, touching.
  ScriptedChecker checker;
  checker.script = [](const Scene&, ReplayResult& r) {
    r.contacts.push_back({"target", "pushed", 0.1, true});
  };
  PlannedAction both = pushing("pushed");
  both.predicted.push_back(both.predicted.front());
  both.predicted.back().name = "target";
  const auto check =
      checkUnderPerturbation(checker, ParameterSet(checker.parameters()), scene, both, options);
  EXPECT_EQ(check.replays[0].failure, "'target' and 'pushed', both pushed by the plan, touched");
  EXPECT_EQ(check.succeeded(), 0);
}

TEST(PerturbedReplays, ALoneTargetIsGraspedInBox2dWhereverItIsDrawn) {
  Scene scene;
  scene.hand = Hand::pr2();
  scene.physics.pressure = {PressureDistribution::kCenter, PressureDistribution::kPeriphery};
  scene.objects.push_back({"target", Circle(0.03), Pose2(0.3, 0.0, 0.0), true,
                           PoseUncertainty{0.005, 0.005, degToRad(3.0)}, std::nullopt});
  // The palm 12 cm behind the can, pushing 10 cm: the fingers close around it.
  PlannedAction grasp;
  grasp.X_WH_start = Pose2(0.18, 0.0, 0.0);
  grasp.pushDistance = 0.1;
  ObjectOutcome target;
  target.name = "target";
  target.moved = true;
  grasp.predicted.push_back(target);
  Box2dChecker checker;
  PerturbationOptions options;
  options.draws = 5;
  const auto check =
      checkUnderPerturbation(checker, ParameterSet(checker.parameters()), scene, grasp, options);
  EXPECT_EQ(check.succeeded(), 5) << check.replays[0].failure;
}

}  // namespace
}  // namespace clutterplan::box2d
