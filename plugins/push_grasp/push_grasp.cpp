// The push_grasp action primitive: the framework's grasp evaluation (grasp_evaluator.hpp) with
// this primitive's policy of what may move.
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

class PushGrasp final : public clutterplan::PolicyGraspPrimitive {
 public:
  static constexpr clutterplan::PrimitiveInfo kInfo{
      "push_grasp",
      "Push-grasp baseline: the hand may push the target into the hand but touch no other object.",
      {.movesTarget = true, .movesOthers = false, .graspsTarget = true}};

  PushGrasp() : PolicyGraspPrimitive(kInfo) {}
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(PushGrasp)
