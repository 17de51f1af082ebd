#include "clutterplan/planning/perturbation_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <random>

#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/core/seed.hpp"

namespace clutterplan {
namespace {

// True if two objects, or an object and an obstacle, overlap at the drawn poses.
bool overlapping(const Scene& scene, const std::vector<Pose2>& X_WO) {
  std::vector<RoundedConvex> regions;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    regions.push_back(RoundedConvex::fromShape(scene.objects[i].shape, X_WO[i]));
  }
  for (std::size_t i = 0; i < regions.size(); ++i) {
    for (std::size_t j = i + 1; j < regions.size(); ++j) {
      if (overlapsDeeperThan(regions[i], regions[j], 0.0)) return true;
    }
    for (const auto& obstacle : scene.obstacles) {
      if (overlapsDeeperThan(regions[i], RoundedConvex::fromShape(obstacle.shape, obstacle.X_WO),
                             0.0)) {
        return true;
      }
    }
  }
  return false;
}

// Why the replay of a perturbed world fails; empty when it succeeds.
std::string failureOf(const Scene& world, const std::vector<bool>& planMoves,
                      const ReplayResult& replay) {
  if (!replay.targetGrasped.value_or(false)) return "the target is not between the fingers";
  for (const auto& c : replay.contacts) {
    const auto b = std::find_if(world.objects.begin(), world.objects.end(),
                                [&](const SceneObject& o) { return o.name == c.b; });
    if (b == world.objects.end()) return fmt::format("'{}' touched obstacle '{}'", c.a, c.b);
    const auto a = std::find_if(world.objects.begin(), world.objects.end(),
                                [&](const SceneObject& o) { return o.name == c.a; });
    if (a == world.objects.end()) continue;
    if (planMoves[static_cast<std::size_t>(a - world.objects.begin())] &&
        planMoves[static_cast<std::size_t>(b - world.objects.begin())]) {
      return fmt::format("'{}' and '{}', both pushed by the plan, touched", c.a, c.b);
    }
  }
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    // The target is judged by the grasp alone: the hand is meant to touch it.
    if (planMoves[i] || world.objects[i].target) continue;
    const Pose2& start = world.objects[i].X_WO;
    const Pose2& end = replay.trajectories_W.at(i).back().X_H0O;
    const double moved = (end.translation() - start.translation()).norm();
    const double turned = std::abs(wrapAngle(end.yaw() - start.yaw()));
    if (moved > kReplayMovedTolerance || turned > kReplayMovedTolerance) {
      return fmt::format("'{}', which the plan leaves alone, moved {:.1f} mm and {:.1f} deg",
                         world.objects[i].name, moved * 1e3, radToDeg(turned));
    }
  }
  return {};
}

}  // namespace

int PerturbationCheck::succeeded() const {
  return static_cast<int>(std::count_if(replays.begin(), replays.end(),
                                        [](const PerturbedReplay& r) { return r.success; }));
}

PerturbationCheck checkUnderPerturbation(const PlanChecker& checker, const ParameterSet& parameters,
                                         const Scene& scene, const PlannedAction& grasp,
                                         const PerturbationOptions& options) {
  if (options.draws < 1 || options.maxRedraws < 0) {
    throw InvalidArgument(
        fmt::format("perturbed replays need at least one draw, got {}", options.draws));
  }
  const bool uncertain =
      std::any_of(scene.objects.begin(), scene.objects.end(),
                  [](const SceneObject& o) { return o.uncertainty.has_value(); });
  if (!uncertain) {
    throw InvalidArgument(
        "no object states an `uncertainty`, so there are no true poses to draw from");
  }
  if (scene.physics.pressure.empty())
    throw InvalidArgument("the scene lists no pressure distribution");
  std::vector<bool> planMoves(scene.objects.size(), false);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    planMoves[i] = std::any_of(
        grasp.predicted.begin(), grasp.predicted.end(),
        [&](const ObjectOutcome& o) { return o.name == scene.objects[i].name && o.moved; });
  }
  PerturbationCheck out;
  out.options = options;
  for (int k = 0; k < options.draws; ++k) {
    std::mt19937_64 rng(mixSeed(options.seed, static_cast<std::uint64_t>(k)));
    std::normal_distribution<double> normal(0.0, 1.0);
    PerturbedReplay replay;
    for (;; ++replay.redraws) {
      if (replay.redraws > options.maxRedraws) {
        throw InvalidArgument(fmt::format(
            "draw {} of the true poses still overlaps after {} redraws: the stated uncertainty "
            "leaves the objects no room",
            k + 1, options.maxRedraws));
      }
      replay.X_WO.clear();
      for (const auto& object : scene.objects) {
        Pose2 X = object.X_WO;
        if (object.uncertainty) {
          const double dx = object.uncertainty->sigmaX * normal(rng);
          const double dy = object.uncertainty->sigmaY * normal(rng);
          const double dyaw = object.uncertainty->sigmaYaw * normal(rng);
          X = Pose2(X.x() + dx, X.y() + dy, wrapAngle(X.yaw() + dyaw));
        }
        replay.X_WO.push_back(X);
      }
      if (!overlapping(scene, replay.X_WO)) break;
    }
    const auto n = scene.physics.pressure.size();
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      replay.pressures.push_back(scene.physics.pressure[static_cast<std::size_t>(rng() % n)]);
    }
    Scene world = scene;
    for (std::size_t i = 0; i < world.objects.size(); ++i) world.objects[i].X_WO = replay.X_WO[i];
    ReplayRequest request;
    request.X_WH0 = grasp.X_WH_start;
    request.distance = grasp.pushDistance;
    request.pressure = replay.pressures.front();
    request.objectPressures = replay.pressures;
    request.closeFingers = true;
    replay.failure = failureOf(world, planMoves, checker.replay(world, parameters, request));
    replay.success = replay.failure.empty();
    out.replays.push_back(std::move(replay));
  }
  return out;
}

}  // namespace clutterplan
