#pragma once
// The task planner: sequences action primitives until the target can be grasped. A best-first
// search over predicted scene states, ordered by the number of actions and then hand travel,
// that moves only the objects blocking the target's grasps (docs/task-planner.md argues the
// choice). It knows no primitive by name: primitives whose capabilities say they grasp the target
// end a plan; the others reconfigure the scene before it. Between actions the hand moves along
// planned transits (transit.hpp).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/scene_state.hpp"
#include "clutterplan/planning/termination.hpp"
#include "clutterplan/scene/scene.hpp"
#include "clutterplan/scene/task_defaults.hpp"

namespace clutterplan {

/// What planTask() is to plan: its budgets, the hand's rest pose, and how widely to search.
struct TaskRequest {
  int maxActions = 3;         ///< actions in a plan, the final grasp included (≥ 1)
  double timeBudgetS = 10.0;  ///< wall clock [s]; the best plan so far when it runs out
  /// Scene states expanded at most: with it (not the wall clock) cutting the search, the plan
  /// depends only on the scene and the seed, not on the machine or the thread count.
  long nodeBudget = 200;
  int threads = 1;         ///< worker threads for evaluating candidates (PlanRequest::threads)
  std::uint64_t seed = 1;  ///< orders the candidates and seeds the transits
  Pose2 X_WH_rest;         ///< where the hand starts (defaultRestPose)
  double transitClearance = 0.005;  ///< transits keep this far from everything [m]
  /// Objects an action pushes keep this far from everything they did not start within it of
  /// (EvaluationRequest::pushClearance), in every action but a grasp of the initial state: the
  /// next action then starts from a state a prediction's error does not change into contact [m].
  double pushClearance = 0.001;
  /// RRTConnect iterations per transit (TransitRequest::maxIterations): most transits in clutter
  /// take tens; one that fails costs all of them.
  int transitIterations = 500;
  /// Per state: blockers moved, at most (those of the lane with the fewest objects first,
  /// docs/task-planner.md "The search").
  int blockersPerState = 2;
  /// Per blocking object and primitive: feasible actions kept as successors, at most (at least 3
  /// in the initial state, whose first action everything after it builds on).
  int actionsPerBlocker = 1;
  /// Per blocking object and primitive, after the initial state: candidates evaluated at most
  /// (away from the target first, then in the seed's order).
  int candidatesPerBlocker = 50;
  /// Per state: feasible grasps tried (for a transit, then the least travel), at most.
  int graspsPerState = 3;
  /// After the first plan, the states left are tried for fewer actions or less hand travel (within
  /// the budgets, and expanding at most as many states again as the first plan took).
  bool refineTravel = true;
  TerminationCondition stop;  ///< cuts the search short, as the time budget does
};

/// The replay (checkTaskPlan) lets the hand touch what it pushes only within this far of an
/// action's start, at the end of the transit's straight approach, and of a push's end, at the
/// start of its back-out [m]. The planner's approach overlaps nothing before it either.
inline constexpr double kTouchingEnd = 3e-3;

/// One step of a task plan: move the hand along `transit`, perform the action, and (after a
/// push) back out along the approach by `backOut`, or (after a pick) carry the object above the
/// scene along `carry`.
struct CLUTTERPLAN_API TaskStep {
  PlannedAction action;  ///< primitive, candidate (object acted on), start pose, push, predictions
  /// X_WH waypoints from where the hand was (the rest pose, or where the previous step left it)
  /// to action.X_WH_start; the last equals it.
  std::vector<Pose2> transit;
  double backOut = 0.0;  ///< [m] along the hand's −x after the push; 0 for the final grasp
  /// For an action that places the object it picked (action.X_WH_place): the hand's way above
  /// the scene after lifting it at action.X_WH_end(): over the place pose (where it lowers, sets
  /// the object down, opens and lifts), then over the rest pose, where it lowers again. Empty
  /// otherwise.
  std::vector<Pose2> carry;
  /// Where the hand is when the step ends.
  Pose2 X_WH_after() const;
  /// Transit, push, back-out and carry [m].
  double travel() const;
};

/// What one object reports of the search, when no plan was found.
struct CLUTTERPLAN_API BlockerReport {
  std::size_t object = 0;  ///< index into scene.objects
  int graspsBlocked = 0;   ///< target grasps of the initial state it is in the way of
  /// Per primitive, actions on it evaluated, feasible, and transits that could not be planned.
  struct Tried {
    int evaluated = 0;  ///< actions evaluated
    int feasible = 0;   ///< of them, feasible
    int noTransit = 0;  ///< feasible ones the hand could not reach or back out of
    std::map<std::string, int> rejections;  ///< reason code → count
    std::string example;                    ///< the sentence of the most common rejection
  };
  std::map<std::string, Tried> tried;  ///< primitive name → what was tried with it
};

/// Why planTask() found no plan: the grasps of the initial state, the objects blocking them and
/// what was tried on each.
struct CLUTTERPLAN_API TaskExplanation {
  int graspCandidates = 0;                     ///< the grasp primitives' candidates in the scene
  std::map<std::string, int> graspRejections;  ///< reason code → count, initial state
  std::vector<BlockerReport> blockers;         ///< most blocking first
  /// The sequence that came closest (its state leaves the fewest grasps blocked by objects),
  /// empty if no action was feasible.
  std::vector<TaskStep> bestPartial;
  int bestPartialBlocked = 0;  ///< grasps still blocked by objects after it
  std::string summary;         ///< one sentence
};

/// A sequence of actions that ends with the target grasped.
struct CLUTTERPLAN_API TaskPlan {
  std::vector<TaskStep> steps;  ///< the last one grasps the target
  SceneState predicted;         ///< after the last step (the target held)
  double handTravel = 0.0;      ///< [m]
};

/// What planTask() returns: the plan (or why there is none) and what the search cost.
struct CLUTTERPLAN_API TaskResult {
  std::optional<TaskPlan> plan;   ///< the best plan found; nullopt if none was
  TaskExplanation explanation;    ///< filled when there is no plan
  long nodesExpanded = 0;         ///< scene states expanded
  long evaluations = 0;           ///< candidate evaluations over every primitive
  double planningTimeS = 0.0;     ///< wall clock of the whole search [s]
  double timeToFirstPlanS = 0.0;  ///< until the first plan was found (0 without one)
  long nodesToFirstPlan = 0;      ///< states expanded until then
  bool terminated = false;        ///< a budget (time, nodes, the stop condition) cut the search
  PredictionCounts counts;        ///< how the push model answered every prediction of the search
};

/// The request the scene's `planner.task` describes: its max_actions, time_budget_s, rest_pose
/// (else defaultRestPose), transit_clearance and push_clearance, with the scene's seed; the other
/// fields keep their defaults.
CLUTTERPLAN_API TaskRequest taskRequestFor(const Scene& scene);

/// Plans with `primitives` (set up; at least one grasps the target).
CLUTTERPLAN_API TaskResult
planTask(const Scene& scene, const std::vector<std::shared_ptr<const ActionPrimitive>>& primitives,
         std::shared_ptr<const ObjectPushModel> model, const TaskRequest& request);

}  // namespace clutterplan
