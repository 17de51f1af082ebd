#pragma once
// Cross-checking a planned grasp: replay it (push, then close the fingers) with a checker under
// every combination of the objects' pressure distributions that matters, and compare each
// object's simulated pose at the end of the push with the planner's prediction under its own
// distribution. docs/validation.md defines the verdict.
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/planning/action.hpp"
#include "clutterplan/planning/plan_checker.hpp"

namespace clutterplan {

/// How close a simulated final pose must be to the predicted one for the plan to agree.
struct CheckTolerance {
  double position = 0.01;  ///< [m]
  double yawDeg = 10.0;    ///< [deg]
};

/// One object's simulated pose compared with the planner's prediction, in one replay.
struct ObjectCheck {
  std::string name;  ///< the object's name in the scene
  PressureDistribution pressure = PressureDistribution::kUniform;  ///< the one it was replayed with
  Pose2 predictedFinal;  ///< X_WO the planner predicted where the fingers close
  Pose2 simulatedFinal;  ///< X_WO the checker simulated at the end of the push
  double positionError = 0.0;  ///< [m]
  double yawErrorDeg = 0.0;    ///< |wrapped yaw difference| [deg]
  bool predictedMoved = false;  ///< the planner predicts that it moves (under `pressure`)
  bool simulatedMoved = false;  ///< the replay moved it by more than kReplayMovedTolerance
  bool yawChecked = true;  ///< false for discs: a disc's yaw does not change its footprint
};

/// One replay under one combination of the objects' pressure distributions.
struct CLUTTERPLAN_API PressureCheck {
  /// The distribution every object rests with; where they differ (mixed()), the target's.
  PressureDistribution pressure = PressureDistribution::kUniform;
  std::vector<PressureDistribution> objectPressures;  ///< per object, scene order
  bool mixed() const;          ///< the objects do not all rest with the same distribution
  bool targetGrasped = false;  ///< the fingers closed and hold the target (false for a push)
  /// Grasped, no object–object or object–obstacle contact, every object within tolerance (a
  /// disc's yaw excepted).
  bool agrees = false;
  std::vector<ReplayContact> contacts;  ///< the replay's object–object and object–obstacle ones
  std::vector<ObjectCheck> objects;   ///< scene order
  std::vector<std::string> disagreements;  ///< why `agrees` is false, one sentence each
  int steps = 0;                           ///< simulation steps the replay took
};

/// The cross-check of one planned grasp (checkGrasp()): its replays and their verdicts.
struct CLUTTERPLAN_API GraspCheck {
  std::string engine;        ///< the checker's name()
  CheckTolerance tolerance;  ///< what the replays were compared with
  /// One replay per combination replayPressureCombinations() gives: the scene's distributions
  /// shared by every object first (physics.pressure order), then the mixed ones.
  std::vector<PressureCheck> pressures;

  bool targetGrasped() const;  ///< in every replay
  bool agrees() const;         ///< in every replay
};

/// Objects whose simulated pose changed by more than this count as moved [m, rad].
inline constexpr double kReplayMovedTolerance = 1e-4;

/// Most replays of one grasp over mixed pressure combinations before only pairs are mixed.
inline constexpr std::size_t kMaxPressureCombinations = 16;

/// The combinations of per-object pressure distributions worth replaying for `predicted`: each
/// of the scene's distributions for every object; then, over the objects the plan moves under
/// some distribution (only they can meet one another as predicted), every assignment of
/// distributions when there are at most kMaxPressureCombinations of them, else every mixed
/// assignment of each pair of them (the others at the first one's). Objects the plan leaves
/// alone take the first moved object's distribution: one that is touched disagrees anyway.
CLUTTERPLAN_API std::vector<std::vector<PressureDistribution>> replayPressureCombinations(
    const Scene& scene, const std::vector<ObjectOutcome>& predicted);

/// Replays `action` once, under `pressures` (one per object, scene order), and compares as
/// checkGrasp does. A grasp closes the fingers and must hold the target; a push (grasp false)
/// does neither. For task plans, which replay their actions one after the other.
CLUTTERPLAN_API PressureCheck checkActionUnder(const PlanChecker& checker,
                                               const ParameterSet& parameters, const Scene& scene,
                                               const PlannedAction& action,
                                               const std::vector<PressureDistribution>& pressures,
                                               bool grasp, const CheckTolerance& tolerance = {});

/// Replays `grasp` under each combination of replayPressureCombinations() and compares.
CLUTTERPLAN_API GraspCheck checkGrasp(const PlanChecker& checker, const ParameterSet& parameters,
                                      const Scene& scene, const PlannedAction& grasp,
                                      const CheckTolerance& tolerance = {});

/// A push replayed by a checker, in the quasi-static engine's output form (`simulate --engine`):
/// one entry per object × pressure distribution, with `collisions` holding the contacts that
/// actually happened.
CLUTTERPLAN_API ScenePushPrediction replayScenePush(const PlanChecker& checker,
                                                    const ParameterSet& parameters,
                                                    const Scene& scene,
                                                    const ScenePushRequest& request);

}  // namespace clutterplan
