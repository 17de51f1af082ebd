// Closing the fingers quasi-statically (docs/primitives.md, "Closing the fingers"): the first
// finger to touch pushes the target until the other touches, then friction decides whether it
// is held.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clutterplan/core/error.hpp"
#include "clutterplan/mechanics/finger_closing.hpp"
#include "clutterplan/mechanics/limit_surface.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

FingerClosing close(const Shape& shape, const Pose2& X_HO, double mu = 0.6) {
  return closeFingersOn(Hand::pr2(), shape,
                        limitSurfaceRadius(shape, PressureDistribution::kCenter), mu, X_HO);
}

TEST(FingerClosing, ACentredBoxIsHeldWhereItStands) {
  const auto c = close(Box(Vec2(0.04, 0.06)), Pose2(0.03, 0.0, 0.0));
  EXPECT_TRUE(c.held) << c.why;
  EXPECT_EQ(c.pushed, 0.0);
  EXPECT_EQ(c.X_HO.y(), 0.0);
}

TEST(FingerClosing, TheFirstFingerPushesAnOffCentreBoxToTheMiddle) {
  // 1.5 cm left of the axis: the left finger touches after 0 mm and pushes it 1.5 cm while the
  // right one closes 3 cm.
  const auto c = close(Box(Vec2(0.04, 0.06)), Pose2(0.03, 0.014, 0.0));
  EXPECT_TRUE(c.held) << c.why;
  EXPECT_NEAR(c.pushed, 0.014, 1e-3);  // to the closing push's 0.25 mm samples and the band
  EXPECT_NEAR(c.X_HO.y(), 0.0, 5e-4);
  EXPECT_NEAR(c.X_HO.yaw(), 0.0, 1e-6);  // pushed flat on a face: no turn
  // A disc the same way, moved without the engine.
  const auto disc = close(Circle(0.03), Pose2(0.03, -0.01, 0.0));
  EXPECT_TRUE(disc.held) << disc.why;
  EXPECT_NEAR(disc.X_HO.y(), 0.0, 1e-3);
}

TEST(FingerClosing, ATiltedBarSqueezedAtOppositeCornersCountsAsHeld) {
  // Centred, so both fingers touch at once, at opposite corners 64 mm apart along the fingers:
  // the squeeze turns it flat (the line between the corners passes through its centre).
  EXPECT_TRUE(close(Box(Vec2(0.08, 0.01)), Pose2(0.025, 0.0, degToRad(30.0))).held);
  // Pushed off the fingers' reach instead: the first finger to touch a thin bar far forward
  // turns it out past the fingertips.
  const auto out = close(Box(Vec2(0.06, 0.01)), Pose2(0.052, 0.03, degToRad(80.0)));
  EXPECT_FALSE(out.held);
}

TEST(FingerClosing, AWedgeWideningBeyondTheFingertipsIsNotHeld) {
  // The 9 cm cheese wedge, its base out past the fingertips (5 cm) and its apex at the palm.
  const Shape wedge = ConvexPolygon({Vec2(0.045, -0.015), Vec2(0.0, 0.03), Vec2(-0.045, -0.015)});
  const auto c = close(wedge, Pose2(0.045, 0.0, degToRad(90.0)));
  EXPECT_FALSE(c.held);
  EXPECT_THAT(c.why, HasSubstr("only with their tips"));
  // Turned round, apex forward and base across the fingers near the palm: held.
  const auto turned = close(wedge, Pose2(0.02, 0.0, degToRad(-90.0)));
  EXPECT_TRUE(turned.held) << turned.why;
}

TEST(FingerClosing, ACentreOfMassBeyondTheFingertipsIsNotHeld) {
  // Its centre 1.5 cm past the fingertips (kHeldComBeyondFingertips allows 1 cm).
  const auto c = close(Box(Vec2(0.06, 0.03)), Pose2(0.065, 0.0, 0.0));
  EXPECT_FALSE(c.held);
  EXPECT_THAT(c.why, HasSubstr("beyond the fingertips"));
  EXPECT_THROW(closeFingersOn(Hand("point", PusherGeometry{}), Circle(0.01), 0.01, 0.6, Pose2()),
               InvalidArgument);
}

}  // namespace
}  // namespace clutterplan
