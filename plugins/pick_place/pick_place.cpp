// The pick_place action primitive: grasp one object other than the target through clutter, lift
// it out of the plane and set it down in the scene's place region (pick_place_evaluator.hpp). It
// acts on other objects and never grasps the target: task planners sequence it before a grasp.
#include "clutterplan/planning/pick_place_evaluator.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

class PickPlace final : public clutterplan::PickPlacePrimitive {
 public:
  static constexpr clutterplan::PrimitiveInfo kInfo{
      "pick_place",
      "Grasp one object other than the target through clutter, lift it and set it down at a free "
      "pose of the place region, if every predicted motion stays collision-free.",
      {.movesOthers = true,
       .graspsTarget = false,
       .placesObject = true,
       .actsOn = clutterplan::ActsOn::kOtherObject}};

  PickPlace() : PickPlacePrimitive(kInfo) {}
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(PickPlace)
