#include "clutterplan/planning/grasp_primitive.hpp"

namespace clutterplan {

PolicyGraspPrimitive::PolicyGraspPrimitive(std::string name, std::string description,
                                           bool targetMayMove, bool othersMayMove)
    : name_(std::move(name)),
      description_(std::move(description)),
      targetMayMove_(targetMayMove),
      othersMayMove_(othersMayMove) {}

PolicyGraspPrimitive::~PolicyGraspPrimitive() = default;

std::vector<ParameterDecl> PolicyGraspPrimitive::parameters() const { return graspParameters(); }

CandidateEvaluation PolicyGraspPrimitive::evaluate(const PlanningContext& context,
                                                   const GraspCandidate& candidate) const {
  return evaluateGrasp(context, candidate,
                       graspPolicyFrom(context.parameters(), targetMayMove_, othersMayMove_));
}

}  // namespace clutterplan
