// The static_grasp action primitive. The evaluation itself is the framework's grasp evaluator
// (clutterplan/planning/grasp_evaluator.hpp); this plugin chooses what may move.
#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

constexpr const char* kName = "static_grasp";
constexpr const char* kDescription =
    "Static baseline: close the hand on the target where it stands, touching nothing before the fingers close.";

class StaticGrasp final : public clutterplan::ActionPrimitive {
 public:
  std::string name() const override { return kName; }
  std::string description() const override { return kDescription; }
  std::vector<clutterplan::ParameterDecl> parameters() const override {
    return clutterplan::graspParameters();
  }
  clutterplan::CandidateEvaluation evaluate(const clutterplan::PlanningContext& context,
                                            const clutterplan::GraspCandidate& candidate) const override {
    return clutterplan::evaluateGrasp(
        context, candidate,
        clutterplan::graspPolicyFrom(context.parameters(), /*targetMayMove=*/false,
                                     /*othersMayMove=*/false));
  }
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(StaticGrasp, kName, kDescription)
