#pragma once
// A small table scene the push and pick-and-place tests share: a 6 cm box target at the bottom
// and a can of 3 cm radius 0.30 m above it, two pressure distributions, the hand from anywhere.
#include "clutterplan/scene/scene.hpp"

namespace clutterplan::testing {

inline Scene boxAndCan() {
  Scene scene;
  scene.name = "table";
  scene.physics.pressure = {PressureDistribution::kCenter, PressureDistribution::kPeriphery};
  scene.objects.push_back({"box", Box(Vec2(0.06, 0.06)), Pose2(0.30, 0.10, 0.0), true, {}, {}});
  scene.objects.push_back({"can", Circle(0.03), Pose2(0.30, 0.40, 0.0), false, {}, {}});
  return scene;
}

}  // namespace clutterplan::testing
