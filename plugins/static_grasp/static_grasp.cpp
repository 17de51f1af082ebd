// The static_grasp action primitive: the framework's grasp evaluation (grasp_evaluator.hpp) with
// this primitive's policy of what may move.
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

constexpr const char* kName = "static_grasp";
constexpr const char* kDescription =
    "Static baseline: close the hand on the target where it stands, touching nothing before the fingers close.";

class StaticGrasp final : public clutterplan::PolicyGraspPrimitive {
 public:
  StaticGrasp()
      : PolicyGraspPrimitive(kName, kDescription, /*targetMayMove=*/false,
                             /*othersMayMove=*/false) {}
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(StaticGrasp, kName, kDescription)
