#pragma once
// Grasps as the paper defines them (Section II-C): a linear push of the open hand along its
// approach direction, then closing the fingers. A candidate is an approach direction and a
// lateral offset; its evaluation says whether it is feasible and, if not, why.
#include <map>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

struct GraspCandidate {
  int index = 0;               // position in the primitive's candidate list
  double approachDeg = 0.0;    // approach direction in the world frame [deg]
  double lateralOffset = 0.0;  // hand offset along its +y from the target's COM [m]
};

/// Reason codes of rejected candidates (docs/primitives.md explains each).
namespace reason {
inline constexpr const char* kHandHitsObstacle = "hand_hits_obstacle";
inline constexpr const char* kPushedObjectCollides = "pushed_object_collides";
inline constexpr const char* kPushedOffSupport = "pushed_off_support";
inline constexpr const char* kTargetNotGraspable = "target_not_graspable";
inline constexpr const char* kHandBlocked = "hand_blocked";
inline constexpr const char* kTargetTooWide = "target_too_wide";
inline constexpr const char* kTargetNotHeld = "target_not_held";
inline constexpr const char* kTouchesOtherObject = "touches_other_object";
inline constexpr const char* kTargetMoves = "target_moves";
inline constexpr const char* kNoStartPose = "no_start_pose";
}  // namespace reason

/// One object's predicted motion under the grasp (nominal pose sample).
struct ObjectOutcome {
  std::string name;
  PressureDistribution pressure = PressureDistribution::kUniform;
  Pose2 initial;  // X_WO before the grasp
  Pose2 final;    // X_WO where the fingers close
  bool moved = false;
  std::vector<Pose2> path;  // X_WO along the push, every trajectory sample (empty if not moved)
};

struct CLUTTERPLAN_API CandidateEvaluation {
  GraspCandidate candidate;
  bool feasible = false;
  std::string reasonCode;  // empty when feasible
  std::string reason;      // a sentence, e.g. "pushed object 'can' hits 'left_wall' after 0.120 m"
  Pose2 X_WH_start;        // hand pose where the push starts
  double pushDistance = 0.0;             // hand travel until the fingers close [m]
  std::vector<ObjectOutcome> predicted;  // every object × pressure distribution, scene order
  int predictions = 0;                   // object pushes predicted by the model for this evaluation
  int fallbacks = 0;  // of them, answered by the engine instead of a lookup (push database)
  std::map<std::string, int> fallbackReasons;  // why (LazyPushResult::fallbackReason) → count
  /// Of them, answered with a bound over the table's rows (LazyPushResult::bounded).
  int bounded = 0;
  /// Bounded predictions that could not decide a check, so were made again without a bound (the
  /// engine answering); counted in `predictions` too.
  int refined = 0;

  /// The hand pose where the fingers close.
  Pose2 X_WH_close() const {
    return Pose2(X_WH_start.translation() + pushDistance * X_WH_start.xAxis(), X_WH_start.yaw());
  }
};

}  // namespace clutterplan
