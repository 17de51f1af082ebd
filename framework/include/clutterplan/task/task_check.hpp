#pragma once
// Cross-checking a whole task plan: its steps replayed one after the other by a checker (Box2D),
// each from where the replay of the steps before it left the objects, under every combination of
// the objects' pressure distributions that matters (each object keeps one for the whole plan).
// Every step's replay is compared with the planner's prediction for it (checkActionUnder); the
// hand's transits and back-outs, along which nothing moves, are checked geometrically against
// the replayed poses: a transit that touches an object or an obstacle disagrees (Box2D makes no
// contacts between the kinematic hand and static obstacles, so it could not tell).
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/grasp_check.hpp"
#include "clutterplan/task/task_planner.hpp"

namespace clutterplan {

/// The whole plan replayed under one combination of distributions.
struct CLUTTERPLAN_API TaskReplay {
  std::vector<PressureDistribution> objectPressures;  ///< per object, scene order
  std::vector<PressureCheck> steps;                   ///< one replay per step, in order
  /// Why it disagrees, each sentence naming its step ("step 2: the hand's transit touches 'can'",
  /// "step 3: 'can' is set down on 'mug'").
  std::vector<std::string> disagreements;
  bool targetGrasped = false;  ///< by the last step
  bool agrees = false;         ///< no disagreements
};

/// A task plan's cross-check: its replays under every combination of distributions that matters.
struct CLUTTERPLAN_API TaskPlanCheck {
  std::string engine;               ///< the checker's name
  CheckTolerance tolerance;         ///< what counted as agreeing with a prediction
  std::vector<TaskReplay> replays;  ///< one per combination of the objects' distributions
  bool agrees() const;              ///< in every replay (false without replays)
};

/// Replays `plan` on `scene` with `checker` (set up with `parameters`) under every combination
/// of pressure distributions that matters, and compares each step with its prediction.
CLUTTERPLAN_API TaskPlanCheck checkTaskPlan(const PlanChecker& checker,
                                            const ParameterSet& parameters, const Scene& scene,
                                            const TaskPlan& plan,
                                            const CheckTolerance& tolerance = {});

}  // namespace clutterplan
