// The push action primitive: move one object other than the target along a straight line, so
// that a grasp becomes possible afterwards (push_evaluator.hpp). It acts on other objects and
// never grasps: task planners sequence it before a grasp.
#include "clutterplan/planning/plugin_abi.hpp"
#include "clutterplan/planning/push_evaluator.hpp"

namespace {

using namespace clutterplan;

class Push final : public ActionPrimitive {
 public:
  static constexpr PrimitiveInfo kInfo{
      "push",
      "Push one object other than the target along a straight line with the palm or a finger's "
      "outer side, if no pushed object hits anything.",
      {.movesOthers = true, .actsOn = ActsOn::kOtherObject}};

  Push() : ActionPrimitive(kInfo) {}

  std::vector<ParameterDecl> parameters() const override { return pushParameters(); }

  std::vector<ActionCandidate> candidates(const PlanningContext& context) const override {
    return pushCandidates(context.scene(), distances_);
  }

  ActionOutcome evaluate(const PlanningContext& context, const ActionCandidate& candidate,
                         const EvaluationRequest& request) const override {
    return evaluatePush(context, candidate, policy_, request);
  }

 protected:
  void configure(const ParameterSet& values) override {
    policy_ = pushPolicyFrom(values);
    distances_ = pushDistancesFrom(values);
  }

 private:
  PushPolicy policy_;
  std::vector<double> distances_;
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(Push)
