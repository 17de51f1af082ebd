#pragma once
// The task planner's primitives as the bundled plugins declare them, built in code (tests need
// no plugin library for them): clutter_grasp, push and pick_place.
#include <memory>
#include <vector>

#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/planning/pick_place_evaluator.hpp"
#include "clutterplan/planning/push_evaluator.hpp"

namespace clutterplan::testing {

inline constexpr PrimitiveInfo kClutterGraspInfo{
    "clutter_grasp", "test", {.movesTarget = true, .movesOthers = true, .graspsTarget = true}};
inline constexpr PrimitiveInfo kPushInfo{
    "push", "test", {.movesOthers = true, .actsOn = ActsOn::kOtherObject}};

inline constexpr PrimitiveInfo kPickPlaceInfo{
    "pick_place",
    "test",
    {.movesOthers = true, .placesObject = true, .actsOn = ActsOn::kOtherObject}};

inline std::vector<std::shared_ptr<const ActionPrimitive>> graspPushAndPickPlace() {
  return {std::make_shared<PolicyGraspPrimitive>(kClutterGraspInfo),
          std::make_shared<PushPrimitive>(kPushInfo),
          std::make_shared<PickPlacePrimitive>(kPickPlaceInfo)};
}

inline std::vector<std::shared_ptr<const ActionPrimitive>> graspAndPush() {
  return {std::make_shared<PolicyGraspPrimitive>(kClutterGraspInfo),
          std::make_shared<PushPrimitive>(kPushInfo)};
}

}  // namespace clutterplan::testing
