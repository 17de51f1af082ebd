// A minimal primitive for the plugin tests: it rejects every candidate, and says why.
#include <string>
#include <vector>

#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

using namespace clutterplan;

class RejectAll final : public ActionPrimitive {
 public:
  static constexpr PrimitiveInfo kInfo{
      "reject_all", "Rejects every candidate (plugin tests).", {.graspsTarget = true}};
  RejectAll() : ActionPrimitive(kInfo) {}
  std::vector<ParameterDecl> parameters() const override {
    return {ParameterDecl::real("clearance", 0.01, 0.0, 0.1, "Extra clearance [m]."),
            ParameterDecl::integer("attempts", 3, 1, std::nullopt, "Tries per candidate."),
            ParameterDecl::boolean("verbose", false, "Explain more.")};
  }
  ActionOutcome evaluate(const PlanningContext& /*context*/, const ActionCandidate& candidate,
                         const EvaluationRequest& /*request*/) const override {
    ActionOutcome evaluation;
    evaluation.action.candidate = candidate;
    evaluation.feasible = false;
    evaluation.reasonCode = "rejected_by_test";
    evaluation.reason = "candidate " + std::to_string(candidate.index) +
                        " rejected: the reject_all test primitive accepts nothing";
    return evaluation;
  }
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(RejectAll)
