// The clutter_grasp action primitive. The evaluation itself is the framework's grasp evaluator
// (clutterplan/planning/grasp_evaluator.hpp); this plugin chooses what may move.
#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

constexpr const char* kName = "clutter_grasp";
constexpr const char* kDescription =
    "Grasp through clutter (Dogar et al., RSS 2012): push the target into the hand while shoving other objects aside, if every predicted motion stays collision-free.";

class ClutterGrasp final : public clutterplan::ActionPrimitive {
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
        clutterplan::graspPolicyFrom(context.parameters(), /*targetMayMove=*/true,
                                     /*othersMayMove=*/true));
  }
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(ClutterGrasp, kName, kDescription)
