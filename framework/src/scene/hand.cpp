#include "clutterplan/scene/hand.hpp"

#include <fmt/format.h>

#include <cmath>

#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

HandPart boxPart(std::string name, double xMin, double xMax, double yMin, double yMax) {
  return HandPart{std::move(name),
                  PlacedShape{Box(Vec2(xMax - xMin, yMax - yMin)),
                              Pose2(0.5 * (xMin + xMax), 0.5 * (yMin + yMax), 0.0)}};
}

std::vector<HandPart> gripperParts(const GripperGeometry& g) {
  const double inner = 0.5 * g.opening;
  const double outer = inner + g.fingerWidth;
  return {boxPart("palm", -g.palmDepth, 0.0, -outer, outer),
          boxPart("left_finger", 0.0, g.fingerLength, inner, outer),
          boxPart("right_finger", 0.0, g.fingerLength, -outer, -inner)};
}

}  // namespace

void GripperGeometry::validate() const {
  const std::pair<const char*, double> fields[] = {{"opening", opening},
                                                   {"finger_length", fingerLength},
                                                   {"finger_width", fingerWidth},
                                                   {"palm_depth", palmDepth},
                                                   {"height", height}};
  for (const auto& [name, value] : fields) {
    if (!(std::isfinite(value) && value > 0)) {
      throw InvalidArgument(fmt::format("gripper {} must be positive and finite, got {}", name, value));
    }
  }
}

Hand::Hand(std::string presetName, GripperGeometry gripper)
    : preset_(std::move(presetName)), geometry_(gripper) {
  gripper.validate();
  parts_ = gripperParts(gripper);
}

Hand::Hand(std::string presetName, PusherGeometry pusher)
    : preset_(std::move(presetName)), geometry_(pusher) {
  parts_ = {HandPart{"pusher", PlacedShape{pusher.shape, Pose2()}}};
}

Hand Hand::pr2() {
  // PR2 parallel gripper, simplified to three boxes: 9 cm maximum opening, 5 cm fingers.
  GripperGeometry g;
  g.opening = 0.09;
  g.fingerLength = 0.05;
  g.fingerWidth = 0.015;
  g.palmDepth = 0.03;
  g.height = 0.09;
  return Hand("pr2", g);
}

std::pair<Vec2, Vec2> Hand::fingertipLine() const {
  const auto* g = gripper();
  if (g == nullptr) throw InvalidArgument("fingertipLine() is defined for grippers only");
  const double y = 0.5 * g->opening + 0.5 * g->fingerWidth;
  return {Vec2(g->fingerLength, y), Vec2(g->fingerLength, -y)};
}

}  // namespace clutterplan
