// The static_grasp action primitive: the framework's grasp evaluation (grasp_evaluator.hpp) with
// this primitive's policy of what may move.
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

class StaticGrasp final : public clutterplan::PolicyGraspPrimitive {
 public:
  static constexpr clutterplan::PrimitiveInfo kInfo{
      "static_grasp",
      "Static baseline: close the hand on the target where it stands, touching nothing before the "
      "fingers close.",
      {.movesTarget = false, .movesOthers = false, .graspsTarget = true}};

  StaticGrasp() : PolicyGraspPrimitive(kInfo) {}
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(StaticGrasp)
