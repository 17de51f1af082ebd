#pragma once
// The robot hand, in its own frame H: origin at the middle of the palm's front face (between the
// finger bases), +x toward the fingertips (the approach and push direction), +y toward the left
// finger. A pusher's frame is its shape's frame, +x the push direction.
#include <string>
#include <variant>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/shape.hpp"

namespace clutterplan {

/// A parallel-jaw gripper, open, seen from above.
struct CLUTTERPLAN_API GripperGeometry {
  double opening = 0.09;        ///< free space between the fingers' inner faces [m]
  double fingerLength = 0.05;   ///< from the palm's front face to the fingertips [m]
  double fingerWidth = 0.015;   ///< thickness of each finger along y [m]
  double palmDepth = 0.03;      ///< extent of the palm behind its front face, along −x [m]
  double height = 0.09;         ///< height of the hand above the support plane [m] (paper: 9 cm)

  /// Throws InvalidArgument unless every dimension is positive and finite.
  void validate() const;
};

/// A single pusher of any supported shape.
struct CLUTTERPLAN_API PusherGeometry {
  Shape shape = Circle(0.005);  ///< footprint in the hand frame; default a disc of radius 5 mm
};

/// One rigid part of a hand, in the hand frame. Names: "palm", "left_finger", "right_finger",
/// "pusher".
struct CLUTTERPLAN_API HandPart {
  std::string name;    ///< one of the names above
  PlacedShape placed;  ///< X_PS = pose of the part's shape in the hand frame H
};

/// The robot hand: a parallel-jaw gripper or a single pusher, as rigid parts in the hand frame H
/// (origin at the middle of the palm's front face, +x the approach and push direction).
class CLUTTERPLAN_API Hand {
 public:
  /// A gripper of three box parts (palm, left and right finger); throws InvalidArgument unless
  /// gripper.validate() passes. `presetName` is what presetName() returns.
  Hand(std::string presetName, GripperGeometry gripper);
  /// A single pusher, one part whose shape frame is the hand frame.
  Hand(std::string presetName, PusherGeometry pusher);

  /// The PR2-like gripper preset documented in docs/scene-format.md.
  static Hand pr2();

  /// Preset this hand was built from, or "custom".
  const std::string& presetName() const { return preset_; }
  /// True for a gripper, false for a pusher.
  bool isGripper() const { return std::holds_alternative<GripperGeometry>(geometry_); }
  /// The gripper's geometry, or nullptr for a pusher.
  const GripperGeometry* gripper() const { return std::get_if<GripperGeometry>(&geometry_); }
  /// The pusher's geometry, or nullptr for a gripper.
  const PusherGeometry* pusher() const { return std::get_if<PusherGeometry>(&geometry_); }

  /// The rigid parts that make up the hand, in the hand frame.
  const std::vector<HandPart>& parts() const { return parts_; }

  /// For a gripper: the two fingertip centres (left, right) on the front edge, in the hand frame.
  /// The target is graspable once its COM is behind the line joining them (the paper's heuristic).
  std::pair<Vec2, Vec2> fingertipLine() const;

 private:
  std::string preset_;
  std::variant<GripperGeometry, PusherGeometry> geometry_;
  std::vector<HandPart> parts_;
};

}  // namespace clutterplan
