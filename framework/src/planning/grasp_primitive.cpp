#include "clutterplan/planning/grasp_primitive.hpp"

#include "clutterplan/core/error.hpp"

namespace clutterplan {

PolicyGraspPrimitive::PolicyGraspPrimitive(const PrimitiveInfo& info) : ActionPrimitive(info) {
  if (!info.capabilities.graspsTarget || info.capabilities.actsOn != ActsOn::kTarget) {
    throw InvalidArgument("a grasp primitive's capabilities must say it grasps the target");
  }
  setup(ParameterSet(graspParameters()));  // ready with the defaults
}

PolicyGraspPrimitive::~PolicyGraspPrimitive() = default;

std::vector<ParameterDecl> PolicyGraspPrimitive::parameters() const {
  auto declared = graspParameters();
  if (!capabilities().movesTarget) {  // nothing pushes the target: the value bounds the approach
    for (auto& p : declared) {
      if (p.name == "max_push_distance") {
        p.description =
            "longest back-up to a start pose: the hand starts at most this far behind where it "
            "closes (the target does not move) [m]";
      }
    }
  }
  return declared;
}

void PolicyGraspPrimitive::configure(const ParameterSet& values) {
  policy_ = graspPolicyFrom(values, capabilities().movesTarget, capabilities().movesOthers);
}

ActionOutcome PolicyGraspPrimitive::evaluate(const PlanningContext& context,
                                             const ActionCandidate& candidate,
                                             const EvaluationRequest& request) const {
  return evaluateGrasp(context, candidate, policy_, request);
}

}  // namespace clutterplan
