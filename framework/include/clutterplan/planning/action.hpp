#pragma once
// Actions as planners see them. A candidate names what a primitive will try (for grasps, the
// paper's Section II-C: an approach direction and a lateral offset); a planned action is what the
// hand does and what the planner predicts of it, the one value type a planner returns, a plan file
// stores and a checker replays; an outcome says whether the action is feasible and, if not, why.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/planning/scene_state.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// What a primitive will try: for grasps an approach direction and a lateral offset (the
/// paper's Section II-C), for pushes also a distance; `object` says what it acts on.
struct ActionCandidate {
  int index = 0;               ///< position in the primitive's candidate list
  double approachDeg = 0.0;    ///< approach direction in the world frame [deg]
  double lateralOffset = 0.0;  ///< hand offset along its +y from the object's COM [m]
  std::size_t object = 0;      ///< the object acted on (scene index): the target, for grasps
  double distance = 0.0;       ///< hand travel, for actions that choose it (pushes) [m]
  /// Start this much farther back along the approach than the first collision-free pose (then
  /// at the first collision-free pose from there): the hand pushes through what lies between,
  /// from where it can be reached. A push's `distance` is counted from the object's contact, so
  /// the hand travels backOff more. 0 for the paper's start poses [m].
  double backOff = 0.0;
};

/// Reason codes of rejected candidates (docs/primitives.md explains each).
namespace reason {
/// The hand sweeps into an immovable obstacle.
inline constexpr const char* kHandHitsObstacle = "hand_hits_obstacle";
/// A pushed object's predicted footprint meets another object or an obstacle.
inline constexpr const char* kPushedObjectCollides = "pushed_object_collides";
/// A pushed object's centre of mass is predicted to pass an edge of the support.
inline constexpr const char* kPushedOffSupport = "pushed_off_support";
/// The target never ends between the fingers, or leaves them before they close.
inline constexpr const char* kTargetNotGraspable = "target_not_graspable";
/// Another object ends, or an obstacle stands, between the fingers where they close.
inline constexpr const char* kHandBlocked = "hand_blocked";
/// The target is wider across the fingers where they close than the opening allows.
inline constexpr const char* kTargetTooWide = "target_too_wide";
/// Closing the fingers does not hold the target.
inline constexpr const char* kTargetNotHeld = "target_not_held";
/// The hand touches an object other than the target, which the policy does not let move.
inline constexpr const char* kTouchesOtherObject = "touches_other_object";
/// The hand touches the target where it may not (static_grasp, push, pick_place).
inline constexpr const char* kTargetMoves = "target_moves";
/// Backing up from the object never frees the hand within the longest back-up.
inline constexpr const char* kNoStartPose = "no_start_pose";
/// A push misses its object, or the object does not move under some distribution.
inline constexpr const char* kObjectNotMoved = "object_not_moved";
/// No position of the place region takes every sample of the held object.
inline constexpr const char* kNoPlacePose = "no_place_pose";
/// The termination condition (TerminationCondition) stopped the evaluation before a verdict.
inline constexpr const char* kBudgetExhausted = "budget_exhausted";
}  // namespace reason

/// One object's predicted motion under an action (nominal pose sample).
struct ObjectOutcome {
  std::string name;  ///< the object's name in the scene
  /// The pressure distribution this prediction assumes.
  PressureDistribution pressure = PressureDistribution::kUniform;
  Pose2 initial;            ///< X_WO before the action
  Pose2 final;              ///< X_WO where the action ends (for grasps, where the fingers close)
  bool moved = false;       ///< whether `final` differs from `initial`
  std::vector<Pose2> path;  ///< X_WO along the push, every trajectory sample (empty if not moved)
};

/// What the hand does and what the planner predicts: a push of the open hand from X_WH_start
/// along its +x over pushDistance, then (for grasps) closing the fingers.
struct CLUTTERPLAN_API PlannedAction {
  std::string primitive;                 ///< the primitive that planned it (set by the planner)
  ActionCandidate candidate;             ///< the candidate it was planned from
  Pose2 X_WH_start;                      ///< hand pose where the push starts
  double pushDistance = 0.0;             ///< hand travel until the push ends [m]
  std::vector<ObjectOutcome> predicted;  ///< every object × pressure distribution, scene order
  /// For actions that lift the object they grasp (candidate.object) out of the plane: where the
  /// hand sets it down and opens, having carried it above the scene from X_WH_end() without
  /// turning it in the hand. `predicted` still ends where the fingers close.
  std::optional<Pose2> X_WH_place;

  /// The hand pose where the push ends (for grasps, where the fingers close).
  Pose2 X_WH_end() const { return X_WH_start.translated(pushDistance * X_WH_start.xAxis()); }
  /// Where an object held at X_WO when the fingers close is set down (X_WH_place given).
  Pose2 placedPose(const Pose2& X_WO_closed) const {
    return *X_WH_place * (X_WH_end().inverse() * X_WO_closed);
  }
};

/// How the push model answered the predictions of one evaluation (or of many, summed).
struct CLUTTERPLAN_API PredictionCounts {
  long predictions = 0;  ///< object pushes predicted by the model
  long fallbacks = 0;    ///< of them, answered by the engine instead of a lookup (push database)
  std::map<std::string, long> fallbackReasons;  ///< why (LazyPushResult::fallbackReason) → count
  /// Of them, answered with a bound over the table's rows (LazyPushResult::bounded).
  long bounded = 0;
  /// Bounded predictions that could not decide a check, so were made again without a bound (the
  /// engine answering); counted in `predictions` too.
  long refined = 0;

  /// Adds every count of `other`, fallback reasons included.
  PredictionCounts& operator+=(const PredictionCounts& other);
  /// fallbacks / predictions; 0 without predictions.
  double fallbackShare() const {
    return predictions > 0 ? static_cast<double>(fallbacks) / static_cast<double>(predictions)
                           : 0.0;
  }
};

/// A primitive's verdict on one candidate.
struct CLUTTERPLAN_API ActionOutcome {
  PlannedAction action;    ///< the action evaluated, with what the primitive predicts of it
  bool feasible = false;   ///< the action passes every check of the primitive
  std::string reasonCode;  ///< empty when feasible
  std::string reason;  ///< a sentence, e.g. "pushed object 'can' hits 'left_wall' after 0.120 m"
  /// Movable objects (scene indices, ascending, never the target) the rejection names as in the
  /// way: moved first, they might let the action through. Task planners move these. Empty when
  /// feasible or when nothing movable is to blame (an obstacle, the target itself).
  std::vector<std::size_t> blockers;
  PredictionCounts counts;  ///< how the push model answered this evaluation's predictions
  /// The scene after the action, under every pressure distribution and sample (scene_state.hpp):
  /// for a feasible outcome when EvaluationRequest::predictNextState asked for it.
  std::optional<SceneState> next;
};

}  // namespace clutterplan
