#pragma once
// A pick-and-place of one object other than the target, for task planners that must clear the
// way before the target can be grasped: the hand grasps the object through clutter as
// clutter_grasp grasps a target (approach, push it into the hand, close, every pushed object
// collision-free; the hand may not touch the target), lifts it out of the plane, carries it above
// the scene without turning it in the hand, and sets it down at the nearest free pose of the
// scene's place region (placeRegionOf, scene/task_defaults.hpp). docs/primitives.md, "pick_place".
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"

namespace clutterplan {

/// The rules of a pick-and-place (evaluatePickPlace()): the pick's grasp policy and the place's
/// search grid and clearance.
struct PickPlacePolicy {
  GraspPolicy grasp;              ///< the pick: clutter_grasp's rules, aimed at the object
  double placeStep = 0.02;        ///< place positions are tried on this grid over the region [m]
  double placeClearance = 0.005;  ///< set-down footprints and the open hand keep this free [m]
};

/// The parameters the pick_place primitive declares: max_push_distance (as clutter_grasp's),
/// place_step and place_clearance. No bounded_lookups: the pick never uses bounded lookups.
CLUTTERPLAN_API std::vector<ParameterDecl> pickPlaceParameters();
/// The policy those parameters give: the pick may move every object, without bounded lookups.
CLUTTERPLAN_API PickPlacePolicy pickPlacePolicyFrom(const ParameterSet& parameters);

/// Every object other than the target × approach direction × lateral offset (the scene's planner
/// grids, the offset from that object's centre); object-major, then as gridCandidates.
CLUTTERPLAN_API std::vector<ActionCandidate> pickCandidates(const Scene& scene);

/// Evaluates picking candidate.object up and setting it down in the place region. The pick's
/// rejections are a grasp's (no_start_pose, hand_hits_obstacle, pushed_object_collides,
/// target_not_graspable, target_too_wide, target_not_held, hand_blocked, ...; "the target" in
/// them is the object picked), and target_moves where the hand touches the scene's target; then
/// no_place_pose where no position of the region takes every sample of the held object with the
/// open hand around it. A feasible outcome's X_WH_place says where the hand sets it down; its
/// `next` (with request.predictNextState) has the object's samples there. The pick is always
/// evaluated from predictions the model stands by alone: where it is set down rests on them.
CLUTTERPLAN_API ActionOutcome evaluatePickPlace(const PlanningContext& context,
                                                const ActionCandidate& candidate,
                                                const PickPlacePolicy& policy,
                                                const EvaluationRequest& request = {});

/// The pick_place primitive's behaviour (the `pick_place` plugin is this with its
/// PrimitiveInfo). Set up with pickPlaceParameters()' defaults. Throws InvalidArgument unless
/// `info` acts on other objects and places them.
class CLUTTERPLAN_API PickPlacePrimitive : public ActionPrimitive {
 public:
  /// Checks `info` and sets up with the defaults, as the class says.
  explicit PickPlacePrimitive(const PrimitiveInfo& info);
  ~PickPlacePrimitive() override;

  std::vector<ParameterDecl> parameters() const override;
  std::vector<ActionCandidate> candidates(const PlanningContext& context) const override;
  ActionOutcome evaluate(const PlanningContext& context, const ActionCandidate& candidate,
                         const EvaluationRequest& request) const override;

 protected:
  void configure(const ParameterSet& values) override;

 private:
  PickPlacePolicy policy_;
};

}  // namespace clutterplan
