// The clutter_grasp action primitive: the framework's grasp evaluation (grasp_evaluator.hpp) with
// this primitive's policy of what may move.
#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

constexpr const char* kName = "clutter_grasp";
constexpr const char* kDescription =
    "Grasp through clutter (Dogar et al., RSS 2012): push the target into the hand while shoving other objects aside, if every predicted motion stays collision-free.";

class ClutterGrasp final : public clutterplan::PolicyGraspPrimitive {
 public:
  ClutterGrasp()
      : PolicyGraspPrimitive(kName, kDescription, /*targetMayMove=*/true,
                             /*othersMayMove=*/true) {}
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(ClutterGrasp, kName, kDescription)
