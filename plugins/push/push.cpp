// The push action primitive: move one object other than the target along a straight line, so
// that a grasp becomes possible afterwards (push_evaluator.hpp). It acts on other objects and
// never grasps: task planners sequence it before a grasp.
#include "clutterplan/planning/plugin_abi.hpp"
#include "clutterplan/planning/push_evaluator.hpp"

namespace {

class Push final : public clutterplan::PushPrimitive {
 public:
  static constexpr clutterplan::PrimitiveInfo kInfo{
      "push",
      "Push one object other than the target along a straight line with the palm or a finger's "
      "outer side, if no pushed object hits anything.",
      {.movesOthers = true, .actsOn = clutterplan::ActsOn::kOtherObject}};

  Push() : PushPrimitive(kInfo) {}
};

}  // namespace

CLUTTERPLAN_PRIMITIVE_PLUGIN(Push)
