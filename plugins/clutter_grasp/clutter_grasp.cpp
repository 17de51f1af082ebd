// The clutter_grasp action primitive: the framework's grasp evaluation (grasp_evaluator.hpp) with
// this primitive's policy of what may move.
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

class ClutterGrasp final : public clutterplan::PolicyGraspPrimitive {
 public:
  static constexpr clutterplan::PrimitiveInfo kInfo{
      "clutter_grasp",
      "Grasp through clutter (Dogar et al., RSS 2012): push the target into the hand while shoving "
      "other objects aside, if every predicted motion stays collision-free.",
      {.movesTarget = true, .movesOthers = true, .graspsTarget = true}};

  ClutterGrasp() : PolicyGraspPrimitive(kInfo) {}
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(ClutterGrasp)
