#pragma once
// The fingers of a parallel-jaw gripper closing on an object, quasi-statically (docs/primitives.md,
// "Closing the fingers"): both fingers close at the same speed; the first to touch the object
// pushes it (the push engine, with that finger as the hand) until the other finger touches too.
// The object is then held unless both fingers touch it only with the corners of their tips (it
// widens on beyond them) or its centre of mass ends more than kHeldComBeyondFingertips past them.
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/geometry/shape.hpp"
#include "clutterplan/scene/hand.hpp"

namespace clutterplan {

/// Points of a footprint within this of a finger's face touch it [m].
inline constexpr double kFingerContactBand = 5e-4;
/// Once the fingers close, the centre of mass may lie this far past the fingertip line and the
/// object still count as held: the push stops where it first crosses the line, and the squeeze
/// may move it forward a little (the Box2D checker judges its replays the same way) [m].
inline constexpr double kHeldComBeyondFingertips = 0.01;

/// The outcome of closeFingersOn(): whether the closed fingers hold the object, and where it ends.
struct FingerClosing {
  /// Both fingers touch it, not only with the corners of their tips, and its centre of mass is
  /// at most kHeldComBeyondFingertips past the fingertips.
  bool held = false;
  Pose2 X_HO;           ///< the object where both fingers touch it, in the hand frame
  double pushed = 0.0;  ///< how far the first finger pushed it before the other touched [m]
  std::string why;      ///< when not held: one sentence
};

/// Closes `hand`'s fingers on `object` at X_HO (its pose in the hand frame, where the fingers
/// close); c is the object's limit-surface radius, mu the hand–object friction. Throws
/// InvalidArgument for a hand that is not a gripper.
CLUTTERPLAN_API FingerClosing closeFingersOn(const Hand& hand, const Shape& object, double c,
                                             double mu, const Pose2& X_HO);

}  // namespace clutterplan
