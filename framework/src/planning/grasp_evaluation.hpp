#pragma once
// One pass of the paper's grasp evaluation (Section II-C, steps 2 to 5, for every uncertainty
// sample and pressure distribution), a step per member function so that each reads as the paper
// states it. Private to the planning layer: evaluateGrasp (grasp_evaluator.cpp) finds the start
// pose (step 1) and runs one or two passes. The steps live in three files: the target's
// (grasp_target_steps.cpp: step 2 and the closing checks), the sweep's (grasp_sweep_steps.cpp:
// steps 3 and 4a–4c), and the rest (grasp_evaluation.cpp: the order of the steps, 4d and 5).
#include <array>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "clutterplan/mechanics/hand_contacts.hpp"
#include "clutterplan/mechanics/push_simulator.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"
#include "world_track.hpp"

namespace clutterplan::detail {

using Regions = std::array<RoundedConvex, kMaxHandParts>;

/// The hand's parts at X_WH, from the context's outlines (no allocation). Returns how many.
int handRegions(const PlanningContext& context, const Pose2& X_WH, Regions& out);

inline Pose2 advanced(const Pose2& X_WH0, double s) { return X_WH0.translated(s * X_WH0.xAxis()); }

/// ", sample N" for an uncertainty sample, nothing for the nominal pose.
std::string sampleSuffix(std::size_t sample);

/// Hand travel in [0, d] at which a part's sweep first overlaps `other` (bisection).
double firstTouch(const RoundedConvex& part, const Vec2& direction, double d,
                  const RoundedConvex& other, double tolerance);

/// The model's prediction (sample by sample where the model can), counted in `counts`.
LazyPushResult predictPush(const PlanningContext& context, PredictionCounts& counts,
                           std::size_t object, PressureDistribution pressure, const Pose2& X_H0O,
                           const PushOptions& options);

/// True if the COM at X_HO (in the hand frame where the fingers close) is held by them.
inline bool inGraspRegion(const GraspRegion& region, const Pose2& X_HO) {
  return X_HO.x() < region.fingertipX + kGraspRegionTolerance &&
         std::abs(X_HO.y()) < region.halfOpening;
}

/// Width of a footprint at X_HO across the fingers (its extent along the hand's y).
double widthAcrossFingers(const ShapeOutline& outline, const Pose2& X_HO);

/// One object sample the hand moves, with its trajectory under each pressure distribution
/// (scene.physics.pressure order).
/// (scene.physics.pressure order). A distribution the sample was not committed to
/// (SceneState) is not admitted: it has a trajectory that stays at the start, is not moved, and
/// no check reads it.
struct MovingSample {
  std::size_t object;
  std::size_t sample;
  std::vector<WorldTrack> trajectories;
  std::vector<bool> moved;
  std::vector<bool> admitted;
};

/// `e` rejected with a reason code and sentence.
ActionOutcome rejected(ActionOutcome e, const char* code, std::string sentence);
/// `e` stopped by the planner's termination condition (reason::kBudgetExhausted).
ActionOutcome budgetExhausted(ActionOutcome e);

/// A trajectory that stays at X_H0O: the place of a distribution a sample does not admit.
LazyPushResult standingStill(const Pose2& X_H0O);

/// How the lookups of one pass answer.
struct PassLookups {
  bool bounded = false;  // lookups in doubt about a pose may answer with a bound
  /// The target's graspable travels, which set d, are the engine's wherever a lookup doubts
  /// them (the second pass); the other predictions may still be bounded.
  bool exactTravels = false;
  /// The first pass's target predictions up to where they become graspable that the engine
  /// answered (sample k, pressure p at k·P + p; sized on first use), for the second pass to
  /// reuse: a lookup is cheaper made again than kept.
  std::vector<std::optional<LazyPushResult>>* travels = nullptr;
};

/// What one pass evaluates: a grasp (d where the target becomes graspable, then the fingers
/// close), a push of candidate.object over candidate.distance (steps 3, 4a–4c and 5 of a
/// grasp; the hand may not touch the target, and must move the object), or a pick-up: a grasp
/// of candidate.object (the held object) in which the hand may not touch the scene's target.
enum class ActionKind { kGrasp, kPush, kPickUp };

/// Steps 2 to 5 from the start pose (step 1). With lookups.bounded, lookups in doubt about a
/// pose answer with a bound; where a check fails on a bounded prediction, that prediction is made
/// again without one (the engine answers) and the check repeated. A target made again may fail
/// where the fingers close only because d came from bounds: then redo() is true, and the caller
/// evaluates again with lookups.exactTravels (so the verdict is the one the engine's d gives).
class GraspEvaluation {
 public:
  /// `held`: the object the fingers close on (a pick-up's), default the scene's target.
  GraspEvaluation(ActionKind kind, const PlanningContext& context, const GraspPolicy& policy,
                  const GraspRegion& graspRegion, const PassLookups& lookups, bool predictNextState,
                  std::optional<std::size_t> held = std::nullopt);

  /// The verdict for the candidate and start pose `e` holds.
  ActionOutcome run(ActionOutcome e);
  bool redo() const { return redo_; }

 private:
  // Each step returns true once the evaluation has its verdict (in e_; redo_ may be set).

  // Step 2: d, the hand travel at which the target is graspable for every sample and pressure
  // (grasp_target_steps.cpp).
  bool pushDistanceToGrasp();       // a target the hand may push
  bool distanceToStandingTarget();  // one it may not
  // The target where the fingers close at d: between them, narrow enough, held.
  bool closeOn(LazyPushResult& result, std::size_t k, std::size_t p, bool refined);
  // A target that stands still fits between the fingers and is held where it stands.
  bool standingTargetNotHeld();

  // Steps 3 and 4a: what the hand sweeps through; the other objects' samples it touches
  // (grasp_sweep_steps.cpp).
  bool handSweep(std::vector<std::pair<std::size_t, std::size_t>>& touched);
  // Step 4b: every touched sample's predicted trajectories.
  void predictTouched(const std::vector<std::pair<std::size_t, std::size_t>>& touched);
  // Step 4c: no predicted footprint meets another object or an obstacle along the push.
  bool pushedObjectsCollide();
  // A bounded prediction that met something, made again without a bound.
  bool refine(std::size_t m, std::size_t p);

  // A push moves the object it is aimed at, under every distribution it admits.
  bool objectNotMoved();
  // Step 4d: nothing but the target ends between the fingers (grasp_evaluation.cpp).
  bool somethingBetweenFingers();
  // Step 5: the nominal predictions of a feasible grasp, and (when asked for) the next state.
  void reportPredictions();
  void predictNextState();

  bool reject(const char* code, std::string sentence);
  /// As reject(), naming the objects in the way (ActionOutcome::blockers; the target is left out).
  bool reject(const char* code, std::string sentence, std::initializer_list<std::size_t> blockers);
  static PushOptions exactly(PushOptions options) {
    options.allowBounded = false;
    return options;
  }
  const Pose2& sampleOf(std::size_t object, std::size_t sample) const {
    return context_.samplesOf(object)[sample];
  }
  // The moving sample (object, sample), or nullptr if the hand does not move it.
  const MovingSample* findMoving(std::size_t object, std::size_t sample) const;
  bool admits(std::size_t object, std::size_t sample, std::size_t p) const {
    return context_.admits(object, sample, pressures_[p]);
  }

  const ActionKind kind_;
  const PlanningContext& context_;
  const Scene& scene_;
  const std::vector<PressureDistribution>& pressures_;
  // The object the fingers close on ("the target" of the steps): the scene's target, or the
  // object a pick-up lifts. sceneTarget_ is the scene's target either way.
  const std::size_t targetIndex_;
  const SceneObject& target_;
  const std::size_t sceneTarget_;
  const GraspPolicy& policy_;
  const GraspRegion graspRegion_;
  const PassLookups& lookups_;
  const double fitWidth_;  // the target must be at most this wide across the open fingers
  const bool predictNextState_;

  ActionOutcome e_;
  bool redo_ = false;
  Pose2 X_WH0_;
  Pose2 X_H0W_;
  double d_ = 0.0;
  bool dFromBounds_ = false;          // d, the longest graspable travel, came from a bound alone
  PushOptions toD_;                   // the target's predictions to d (set once d is known)
  PushOptions touchedToD_;            // the touched objects' predictions to d (step 4b)
  std::vector<MovingSample> moving_;  // the target's samples first, when it may move
  std::vector<int> ids_;              // broad-phase answers (reused)
};

/// Steps 1 to 5 (evaluateGrasp) with the fingers closing on `held`: the scene's target for a
/// grasp (kind kGrasp), another object for a pick-up (kPickUp).
ActionOutcome evaluateGraspOf(const PlanningContext& context, const ActionCandidate& candidate,
                              const GraspPolicy& policy, const EvaluationRequest& request,
                              ActionKind kind, std::size_t held);

}  // namespace clutterplan::detail
