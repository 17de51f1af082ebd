// The push_grasp action primitive: the framework's grasp evaluation (grasp_evaluator.hpp) with
// this primitive's policy of what may move.
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

constexpr const char* kName = "push_grasp";
constexpr const char* kDescription =
    "Push-grasp baseline: the hand may push the target into the hand but touch no other object.";

class PushGrasp final : public clutterplan::PolicyGraspPrimitive {
 public:
  PushGrasp()
      : PolicyGraspPrimitive(kName, kDescription, /*targetMayMove=*/true,
                             /*othersMayMove=*/false) {}
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(PushGrasp, kName, kDescription)
