// An action primitive in its own project: it declares one parameter and rejects every candidate
// whose lateral offset exceeds it, with a reason code and a sentence.
#include <cmath>
#include <string>
#include <vector>

#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

using namespace clutterplan;

class SampleReject final : public ActionPrimitive {
 public:
  // Name, description and what its actions do, written once (the plugin macro reads it too).
  static constexpr PrimitiveInfo kInfo{
      "sample_reject",
      "Accepts only candidates close to the target's centre (an out-of-tree example).",
      {.graspsTarget = true}};

  SampleReject() : ActionPrimitive(kInfo) {}

  std::vector<ParameterDecl> parameters() const override {
    return {
        ParameterDecl::real("max_offset", 0.01, 0.0, 0.2, "Largest accepted lateral offset [m].")};
  }

  ActionOutcome evaluate(const PlanningContext& /*context*/, const ActionCandidate& candidate,
                         const EvaluationRequest& /*request*/) const override {
    ActionOutcome outcome;
    outcome.action.candidate = candidate;
    outcome.feasible = std::abs(candidate.lateralOffset) <= maxOffset_;
    if (!outcome.feasible) {
      outcome.reasonCode = "offset_too_large";
      outcome.reason = "lateral offset " + std::to_string(candidate.lateralOffset) +
                       " m exceeds max_offset " + std::to_string(maxOffset_) + " m";
    }
    return outcome;
  }

 protected:
  // Read once per setup, not on every evaluation.
  void configure(const ParameterSet& values) override {
    maxOffset_ = values.getDouble("max_offset");
  }

 private:
  double maxOffset_ = 0.01;
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(SampleReject)
