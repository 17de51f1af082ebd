// An action primitive in its own project: it declares one parameter and rejects every candidate
// whose lateral offset exceeds it, with a reason code and a sentence.
#include <cmath>
#include <string>
#include <vector>

#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

class SampleReject final : public clutterplan::ActionPrimitive {
 public:
  std::string name() const override { return "sample_reject"; }
  std::string description() const override {
    return "Accepts only candidates close to the target's centre (an out-of-tree example).";
  }
  std::vector<clutterplan::ParameterDecl> parameters() const override {
    return {clutterplan::ParameterDecl::real("max_offset", 0.01, 0.0, 0.2,
                                             "Largest accepted lateral offset [m].")};
  }
  clutterplan::CandidateEvaluation evaluate(
      const clutterplan::PlanningContext& context,
      const clutterplan::GraspCandidate& candidate) const override {
    clutterplan::CandidateEvaluation evaluation;
    evaluation.candidate = candidate;
    const double maxOffset = context.parameters().getDouble("max_offset");
    evaluation.feasible = std::abs(candidate.lateralOffset) <= maxOffset;
    if (!evaluation.feasible) {
      evaluation.reasonCode = "offset_too_large";
      evaluation.reason = "lateral offset " + std::to_string(candidate.lateralOffset) +
                          " m exceeds max_offset " + std::to_string(maxOffset) + " m";
    }
    return evaluation;
  }
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(SampleReject, "sample_reject",
                             "Accepts only candidates close to the target's centre (an "
                             "out-of-tree example).")
