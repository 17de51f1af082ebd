#pragma once
// A grasp primitive defined by what it lets move: the base of clutter_grasp, push_grasp and
// static_grasp (plugins/), and of any primitive that only changes that policy. Its capabilities
// say what may move (movesTarget, movesOthers); graspsTarget must be set.
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"

namespace clutterplan {

/// A grasp primitive that is evaluateGrasp() with a policy: its capabilities' movesTarget and
/// movesOthers say what may move, its parameters the rest.
class CLUTTERPLAN_API PolicyGraspPrimitive : public ActionPrimitive {
 public:
  /// Set up with graspParameters()' defaults. Throws InvalidArgument unless `info` declares a
  /// grasp of the target.
  explicit PolicyGraspPrimitive(const PrimitiveInfo& info);
  ~PolicyGraspPrimitive() override;

  /// graspParameters(): max_push_distance, bounded_lookups and the deprecated check_step.
  std::vector<ParameterDecl> parameters() const override;
  /// evaluateGrasp with this primitive's policy.
  ActionOutcome evaluate(const PlanningContext& context, const ActionCandidate& candidate,
                         const EvaluationRequest& request) const override;

  /// The policy evaluate() uses, from the values of the last setup().
  const GraspPolicy& policy() const { return policy_; }

 protected:
  void configure(const ParameterSet& values) override;

 private:
  GraspPolicy policy_;
};

}  // namespace clutterplan
