#pragma once
// A push of one object other than the target, for task planners that must move obstacles before
// the target can be grasped: the open hand starts against the object (backed up until free, as a
// grasp's start pose) and travels a chosen distance along its approach, pushing the object with
// the palm or a finger's outer side. Its validity rules are clutter_grasp's: the hand may not hit
// an obstacle, no pushed object may hit another object or an obstacle (every sample, every
// pressure distribution it admits), and the hand may not touch the target.
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"

namespace clutterplan {

/// How a push evaluation (evaluatePush()) finds its start pose and checks the push.
struct PushPolicy {
  double maxBackup = 0.5;        ///< longest back-up to a start pose [m]
  double trajectoryStep = 5e-3;  ///< as GraspPolicy::trajectoryStep [m]
  bool boundedLookups = true;    ///< as GraspPolicy::boundedLookups
};

/// The parameters the push primitive declares: the distances its candidates push
/// (min_distance to max_distance in distance_step), max_backup and bounded_lookups.
CLUTTERPLAN_API std::vector<ParameterDecl> pushParameters();
/// The policy those parameters give (trajectoryStep keeps its default).
CLUTTERPLAN_API PushPolicy pushPolicyFrom(const ParameterSet& parameters);
/// The push distances the parameters give, shortest first.
CLUTTERPLAN_API std::vector<double> pushDistancesFrom(const ParameterSet& parameters);

/// Every object other than the target × approach direction × lateral offset (the scene's planner
/// grids, the offset from that object's centre) × distance; object-major, then as gridCandidates.
CLUTTERPLAN_API std::vector<ActionCandidate> pushCandidates(const Scene& scene,
                                                            const std::vector<double>& distances);

/// Evaluates pushing candidate.object over candidate.distance. Rejections: no_start_pose,
/// hand_hits_obstacle, target_moves (the hand touches the target), object_not_moved (the hand
/// misses the object, or it does not move under some distribution), pushed_object_collides,
/// pushed_off_support. A feasible push's `predicted` are the objects' poses where it ends; with
/// request.predictNextState, its `next` is the state after it (the target not held).
CLUTTERPLAN_API ActionOutcome evaluatePush(const PlanningContext& context,
                                           const ActionCandidate& candidate,
                                           const PushPolicy& policy,
                                           const EvaluationRequest& request = {});

/// The push primitive's behaviour (the `push` plugin is this with its PrimitiveInfo): candidates
/// from pushCandidates over the parameters' distances, evaluated with evaluatePush. Set up with
/// pushParameters()' defaults. Throws InvalidArgument unless `info` acts on other objects.
class CLUTTERPLAN_API PushPrimitive : public ActionPrimitive {
 public:
  /// Checks `info` and sets up with the defaults, as the class says.
  explicit PushPrimitive(const PrimitiveInfo& info);
  ~PushPrimitive() override;

  std::vector<ParameterDecl> parameters() const override;
  std::vector<ActionCandidate> candidates(const PlanningContext& context) const override;
  ActionOutcome evaluate(const PlanningContext& context, const ActionCandidate& candidate,
                         const EvaluationRequest& request) const override;

 protected:
  void configure(const ParameterSet& values) override;

 private:
  PushPolicy policy_;
  std::vector<double> distances_;
};

}  // namespace clutterplan
