#pragma once
// The paper's grasp evaluation (Section II-C, steps 1–5, with the uncertainty of Section II-D),
// shared by the grasp primitives: a policy says what may move. clutter_grasp lets every object
// move, push_grasp only the target, static_grasp nothing.
#include <optional>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/action.hpp"
#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/parameters.hpp"
#include "clutterplan/planning/planning_context.hpp"

namespace clutterplan {

/// What a grasp evaluation (evaluateGrasp()) lets move, and how it checks the push.
struct GraspPolicy {
  bool targetMayMove = true;     ///< false: the target must be graspable where it stands
  bool othersMayMove = true;     ///< false: the hand may not touch any other object
  double maxPushDistance = 0.5;  ///< longest push, and longest back-up for the start pose [m]
  /// Stretch of hand travel checked at once with the region its footprints sweep (checks are
  /// continuous; this only sets how coarse the first pass is, and the spacing of reported paths)
  /// [m].
  double trajectoryStep = 5e-3;
  /// Where a lookup is in doubt about a pose only, decide first with a bound over the table's
  /// rows (PushOptions::allowBounded), and evaluate again with the engine answering those
  /// lookups only where the bound cannot decide (docs/primitives.md, "Bounded lookups").
  bool boundedLookups = true;
  /// Pushed objects keep at least this far from everything they did not start within it of
  /// [m]; evaluations take the larger of this and EvaluationRequest::pushClearance.
  double pushClearance = 0.0;
};

/// The region a bounded prediction allows (LazyPushResult::bounded): the hull of the outline
/// placed at each of `poses` (1 to kMaxBoundPoses + 1), grown by kBoundMargin and by the bulge
/// of the turn between their yaws.
CLUTTERPLAN_API void boundedFootprint(const ShapeOutline& outline, const Pose2* poses, int count,
                                      RoundedConvex& out);

/// The largest width along the hand's y a bounded prediction allows: the outline turned by any
/// yaw between the lowest and the highest of `poses` (1 to kMaxBoundPoses + 1, yaws compared with
/// the first's), widened by kBoundYawMargin either way. Translation leaves a width unchanged, so
/// this is tighter than the width of boundedFootprint() where the poses lie side by side.
CLUTTERPLAN_API double boundedWidthAlongY(const ShapeOutline& outline, const Pose2* poses,
                                          int count);

/// The parameters every grasp primitive declares: max_push_distance, the deprecated check_step
/// (ignored) and bounded_lookups.
CLUTTERPLAN_API std::vector<ParameterDecl> graspParameters();
/// The policy that values of graspParameters() give, with targetMayMove and othersMayMove as
/// passed.
CLUTTERPLAN_API GraspPolicy graspPolicyFrom(const ParameterSet& parameters, bool targetMayMove,
                                            bool othersMayMove);

/// A bounded prediction's hull is grown by this [m], besides the bulge of the turn between its
/// poses: the table's own lookup error where its rows agree is of this order (docs/pushdb.md).
inline constexpr double kBoundMargin = 2e-3;
/// ... and by this share of the largest distance between its poses: where rows part ways, the
/// engine's answer may lie beyond the farthest of them.
inline constexpr double kBoundSpreadGrowth = 0.5;
/// The yaws a bounded prediction allows are those between its poses' widened by this [rad]
/// either way (planning.BoundedLookups measures how often the engine's width falls within).
inline constexpr double kBoundYawMargin = 2.0 * kPi / 180.0;
/// Predicted footprints may overlap by less than this before it counts as a collision [m]; the
/// engine itself resolves contact to 0.1 mm.
inline constexpr double kPredictionOverlapTolerance = 1e-4;
/// Where the fingers close, the target's COM may lie this far past the fingertip line and still
/// count as graspable: the first graspable travel is found by interpolating between samples [m].
inline constexpr double kGraspRegionTolerance = 1e-4;
/// The target fits between the open fingers if its width across them where they close is at
/// most the opening less this margin [m] (docs/primitives.md, "Closing").
inline constexpr double kClosingFitMargin = 5e-3;
/// Coarse step of the back-up search for the start pose, refined by bisection [m].
inline constexpr double kBackupStep = 5e-3;

/// Step 1: the hand on the target at the candidate's approach and offset, backed up along −x
/// until no part overlaps any object (sample) or obstacle. nullopt if that takes more than
/// `maxBackup`.
CLUTTERPLAN_API std::optional<Pose2> graspStartPose(const PlanningContext& context,
                                                    const ActionCandidate& candidate,
                                                    double maxBackup);
/// The same on any object: its nominal pose in the context's state (sample 0).
CLUTTERPLAN_API std::optional<Pose2> startPoseOn(const PlanningContext& context, std::size_t object,
                                                 const ActionCandidate& candidate,
                                                 double maxBackup);

/// Steps 1–5 for every uncertainty sample and pressure distribution.
/// `request.stop` is checked before the evaluation and between its passes. With
/// `request.predictNextState`, every prediction is one the model stands by alone (as with
/// boundedLookups off), and a feasible outcome carries the state after the grasp: the target held,
/// each sample the hand moved at its pose where the fingers close under each distribution it
/// admits, committed to that distribution.
CLUTTERPLAN_API ActionOutcome evaluateGrasp(const PlanningContext& context,
                                            const ActionCandidate& candidate,
                                            const GraspPolicy& policy,
                                            const EvaluationRequest& request = {});

}  // namespace clutterplan
