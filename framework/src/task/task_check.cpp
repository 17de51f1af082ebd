#include "clutterplan/task/task_check.hpp"

#include <fmt/format.h>

#include <cmath>

#include "clutterplan/planning/hand_clearance.hpp"
#include "clutterplan/planning/planning_context.hpp"

namespace clutterplan {
namespace {

// Hand motions between the replayed pushes are checked every millimetre; the last kTouchingEnd
// of an approach into a start pose (which touches what it pushes) and the first of a back-out
// (which leaves it) are not.
constexpr double kMotionStep = 1e-3;

// What the hand touches moving straight from a to b (translation and the shorter turn), the
// first `skipStart` and last `skipEnd` metres left out; empty if nothing.
std::string touchedAlong(const PlanningContext& context, const Pose2& a, const Pose2& b,
                         double skipStart, double skipEnd) {
  const double length = (b.translation() - a.translation()).norm();
  const double turn = wrapAngle(b.yaw() - a.yaw());
  const int steps = std::max(1, static_cast<int>(std::ceil(length / kMotionStep)));
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    if (t * length < skipStart - 1e-12 || (1.0 - t) * length < skipEnd - 1e-12) continue;
    const Pose2 X(a.translation() + t * (b.translation() - a.translation()), a.yaw() + t * turn);
    const HandClearance c = handClearance(context, X, kMotionStep);
    if (c.distance <= 0.0) return c.nearest;
  }
  return {};
}

// The scene as the replay left it: every object at `poses`, without uncertainty (the replay is
// one world).
Scene replayedScene(const Scene& scene, const std::vector<Pose2>& poses) {
  Scene out = scene;
  for (std::size_t i = 0; i < out.objects.size(); ++i) out.objects[i].X_WO = poses[i];
  out.planner.uncertaintySamples = 0;
  return out;
}

// What the object a pick lifted, set down where the replay's hold puts it, or the open hand
// around it, touches; empty if nothing.
std::string setDownOnto(const Scene& scene, const std::shared_ptr<const ObjectPushModel>& model,
                        const PlannedAction& action) {
  const std::size_t held = action.candidate.object;
  const PlanningContext context(scene, model);
  const RoundedConvex placed = context.objectOutline(held).placed(scene.objects[held].X_WO);
  const HandClearance object = footprintClearance(context, placed, kMotionStep, held);
  if (object.distance <= 0.0) return object.nearest;
  const HandClearance hand = handClearance(context, *action.X_WH_place, kMotionStep, held);
  return hand.distance <= 0.0 ? hand.nearest : std::string();
}

TaskReplay replayPlan(const PlanChecker& checker, const ParameterSet& parameters,
                      const Scene& scene, const TaskPlan& plan,
                      const std::vector<PressureDistribution>& pressures,
                      const CheckTolerance& tolerance) {
  TaskReplay out;
  out.objectPressures = pressures;
  std::vector<Pose2> poses;
  for (const auto& o : scene.objects) poses.push_back(o.X_WO);
  const auto model = std::make_shared<DirectPushModel>();
  for (std::size_t s = 0; s < plan.steps.size(); ++s) {
    const TaskStep& step = plan.steps[s];
    const bool grasp = s + 1 == plan.steps.size();
    const Scene now = replayedScene(scene, poses);
    {
      const PlanningContext context(now, model);
      for (std::size_t w = 1; w < step.transit.size(); ++w) {
        const bool approach = w + 1 == step.transit.size();
        const std::string touched = touchedAlong(context, step.transit[w - 1], step.transit[w], 0.0,
                                                 approach ? kTouchingEnd : 0.0);
        if (!touched.empty()) {
          out.disagreements.push_back(
              fmt::format("step {}: the hand's transit touches '{}'", s + 1, touched));
          break;
        }
      }
    }
    // A pick is replayed as a grasp of the object it lifts.
    const bool picks = step.action.X_WH_place.has_value();
    const std::size_t held = step.action.candidate.object;
    Scene replayed = now;
    if (picks) {
      for (std::size_t i = 0; i < replayed.objects.size(); ++i)
        replayed.objects[i].target = i == held;
    }
    PressureCheck replay = checkActionUnder(checker, parameters, replayed, step.action, pressures,
                                            grasp || picks, tolerance);
    for (const auto& why : replay.disagreements) {
      out.disagreements.push_back(fmt::format("step {}: {}", s + 1, why));
    }
    for (std::size_t i = 0; i < poses.size(); ++i) poses[i] = replay.objects[i].simulatedFinal;
    if (picks) {
      poses[held] = step.action.placedPose(poses[held]);
      if (const std::string onto = setDownOnto(replayedScene(scene, poses), model, step.action);
          !onto.empty()) {
        out.disagreements.push_back(fmt::format("step {}: '{}' is set down on '{}'", s + 1,
                                                scene.objects[held].name, onto));
      }
    }
    if (grasp) out.targetGrasped = replay.targetGrasped;
    out.steps.push_back(std::move(replay));
    if (step.backOut > 0.0) {
      const Scene backing = replayedScene(scene, poses);  // outlives the context that holds it
      const PlanningContext after(backing, model);
      const std::string touched =
          touchedAlong(after, step.action.X_WH_end(), step.X_WH_after(), kTouchingEnd, 0.0);
      if (!touched.empty()) {
        out.disagreements.push_back(
            fmt::format("step {}: the hand touches '{}' backing out", s + 1, touched));
      }
    }
  }
  out.agrees = out.disagreements.empty();
  return out;
}

}  // namespace

bool TaskPlanCheck::agrees() const {
  for (const auto& r : replays) {
    if (!r.agrees) return false;
  }
  return !replays.empty();
}

TaskPlanCheck checkTaskPlan(const PlanChecker& checker, const ParameterSet& parameters,
                            const Scene& scene, const TaskPlan& plan,
                            const CheckTolerance& tolerance) {
  TaskPlanCheck out;
  out.engine = checker.name();
  out.tolerance = tolerance;
  std::vector<ObjectOutcome> predicted;  // what any step moves
  for (const auto& step : plan.steps) {
    predicted.insert(predicted.end(), step.action.predicted.begin(), step.action.predicted.end());
  }
  for (const auto& pressures : replayPressureCombinations(scene, predicted)) {
    out.replays.push_back(replayPlan(checker, parameters, scene, plan, pressures, tolerance));
  }
  return out;
}

}  // namespace clutterplan
