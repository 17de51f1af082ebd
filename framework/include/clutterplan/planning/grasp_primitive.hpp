#pragma once
// A grasp primitive defined by what it lets move: the base of clutter_grasp, push_grasp and
// static_grasp (plugins/), and of any primitive that only changes that policy.
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"

namespace clutterplan {

class CLUTTERPLAN_API PolicyGraspPrimitive : public ActionPrimitive {
 public:
  PolicyGraspPrimitive(std::string name, std::string description, bool targetMayMove,
                       bool othersMayMove);
  ~PolicyGraspPrimitive() override;

  std::string name() const override { return name_; }
  std::string description() const override { return description_; }
  /// graspParameters(): max_push_distance, bounded_lookups and the deprecated check_step.
  std::vector<ParameterDecl> parameters() const override;
  /// evaluateGrasp with this primitive's policy and the context's parameter values.
  CandidateEvaluation evaluate(const PlanningContext& context,
                               const GraspCandidate& candidate) const override;

 private:
  std::string name_;
  std::string description_;
  bool targetMayMove_;
  bool othersMayMove_;
};

}  // namespace clutterplan
