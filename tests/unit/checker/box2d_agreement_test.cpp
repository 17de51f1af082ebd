// The Box2D replay of single-object pushes agrees with the quasi-static engine. Both model the
// same hand, the same ellipsoidal limit surface and the same contact friction, so they may differ
// only by Box2D's discretisation: float arithmetic, the 0.1 mm polygon skin (objects end about
// 0.2 mm further along the push) and an iterative contact solver. Tolerances (docs/validation.md):
//  - point pusher, off-centre: turn within 2 % of the engine's (the cylinder-model guard);
//  - gripper: poses along the whole push within 0.5 mm for translations, 2 mm and 3.5 deg while a
//    tilted box turns flush against the palm (a sliding transient), 0.5 mm at the end.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>

#include "box2d_replay.hpp"
#include "clutterplan/mechanics/push_simulator.hpp"
#include "clutterplan/mechanics/scene_push.hpp"

namespace clutterplan {
// Test names and failure messages show the pressure distribution by name.
inline void PrintTo(PressureDistribution pressure, std::ostream* os) { *os << toString(pressure); }
}  // namespace clutterplan

namespace clutterplan::box2d {
namespace {

constexpr PressureDistribution kAllPressures[] = {PressureDistribution::kUniform,
                                                  PressureDistribution::kPeriphery,
                                                  PressureDistribution::kCenter};

Hand pointPusher() { return Hand("point", PusherGeometry{Circle(0.005)}); }

struct Comparison {
  Pose2 expectedFinal;       // quasi-static engine
  Pose2 simulatedFinal;      // Box2D
  double maxPositionError = 0.0;  // over the trajectory samples [m]
  double maxYawErrorDeg = 0.0;
  double expectedTurnDeg = 0.0;
  double simulatedTurnDeg = 0.0;
};

// Pushes one object, starting at X_HO in the hand's start frame (here the world), by `distance`
// with both engines and compares the trajectories sample by sample.
Comparison compare(const Hand& hand, const Shape& shape, const Pose2& X_HO,
                   PressureDistribution pressure, double distance, const Box2dSettings& settings = {}) {
  Scene scene;
  scene.hand = hand;
  scene.physics.pressure = {pressure};
  scene.objects.push_back({"object", shape, X_HO, true, std::nullopt, std::nullopt});
  PushOptions options;
  options.distance = distance;
  const PushResult expected =
      simulatePush(hand, shape, pressure, scene.physics.handObjectFriction, X_HO, options);
  ReplayRequest request;
  request.distance = distance;
  request.pressure = pressure;
  const ReplayResult replay = replayInBox2d(scene, request, settings);

  Comparison out;
  const auto& simulated = replay.trajectories_W.at(0);
  out.expectedFinal = expected.finalPose();
  out.simulatedFinal = simulated.back().X_H0O;
  for (const auto& sample : simulated) {
    const Pose2 X = poseAtTravel(expected.trajectory, sample.travel);
    out.maxPositionError = std::max(out.maxPositionError, (X.translation() - sample.X_H0O.translation()).norm());
    out.maxYawErrorDeg = std::max(out.maxYawErrorDeg, std::abs(radToDeg(wrapAngle(X.yaw() - sample.X_H0O.yaw()))));
  }
  out.expectedTurnDeg = radToDeg(wrapAngle(out.expectedFinal.yaw() - X_HO.yaw()));
  out.simulatedTurnDeg = radToDeg(wrapAngle(out.simulatedFinal.yaw() - X_HO.yaw()));
  return out;
}

class EveryPressure : public ::testing::TestWithParam<PressureDistribution> {};
INSTANTIATE_TEST_SUITE_P(Box2dAgreement, EveryPressure, ::testing::ValuesIn(kAllPressures),
                         [](const auto& info) { return std::string(toString(info.param)); });

// The reference pushes of a 9 cm square by a 5 mm point pusher, off the COM by 2 and 3 cm, and
// tilted: the object turns by 13–45 deg in 5 cm, and Box2D turns it by the same amount.
TEST_P(EveryPressure, OffCentrePointPushTurnsTheObjectAsTheEnginePredicts) {
  const Shape square = Box(Vec2(0.09, 0.09));
  for (const Pose2& start : {Pose2(0.05, 0.02, 0.0), Pose2(0.05, -0.03, 0.0), Pose2(0.05, 0.02, degToRad(10))}) {
    SCOPED_TRACE(::testing::Message() << "start y " << start.y() << ", yaw " << start.yawDegrees());
    const Comparison c = compare(pointPusher(), square, start, GetParam(), 0.05);
    ASSERT_GT(std::abs(c.expectedTurnDeg), 10.0);
    EXPECT_NEAR(c.simulatedTurnDeg, c.expectedTurnDeg, 0.02 * std::abs(c.expectedTurnDeg));
    EXPECT_LT(c.maxPositionError, 5e-4);
  }
}

// The guard: with fixed friction-joint limits (a cylinder limit surface) the same pushes turn the
// object far less, so the test above would fail if that model slipped in.
TEST_P(EveryPressure, TheCylinderSupportModelFailsTheTurnTest) {
  Box2dSettings cylinder;
  cylinder.ellipsoidSupport = false;
  const Comparison c = compare(pointPusher(), Box(Vec2(0.09, 0.09)), Pose2(0.05, 0.02, 0.0), GetParam(), 0.05, cylinder);
  EXPECT_GT(std::abs(c.simulatedTurnDeg - c.expectedTurnDeg), 0.02 * std::abs(c.expectedTurnDeg));
}

TEST_P(EveryPressure, CentredGripperPushTranslatesTheBox) {
  const Comparison c = compare(Hand::pr2(), Box(Vec2(0.07, 0.05)), Pose2(0.1, 0.0, 0.0), GetParam(), 0.2);
  EXPECT_LT(c.maxPositionError, 5e-4);
  EXPECT_LT(c.maxYawErrorDeg, 0.05);
  EXPECT_NEAR(c.simulatedFinal.x(), 0.235, 5e-4);  // against the palm: 0.2 + 0.035
}

TEST_P(EveryPressure, OffCentreGripperPushOfALongBoxTranslatesItAlongTheFinger) {
  const Comparison c = compare(Hand::pr2(), Box(Vec2(0.2, 0.05)), Pose2(0.15, 0.06, 0.0), GetParam(), 0.2);
  EXPECT_LT(c.maxPositionError, 5e-4);
  EXPECT_LT(c.maxYawErrorDeg, 0.1);
}

TEST_P(EveryPressure, TiltedBoxTurnsFlushAgainstThePalm) {
  const Comparison c = compare(Hand::pr2(), Box(Vec2(0.07, 0.05)), Pose2(0.1, 0.03, degToRad(25)), GetParam(), 0.2);
  EXPECT_NEAR(c.simulatedTurnDeg, -25.0, 0.1);
  EXPECT_NEAR(c.expectedTurnDeg, -25.0, 0.1);
  EXPECT_LT(c.maxPositionError, 2e-3);
  EXPECT_LT(c.maxYawErrorDeg, 3.5);
  EXPECT_LT((c.simulatedFinal.translation() - c.expectedFinal.translation()).norm(), 2e-3);
}

// A disc's yaw does not change its footprint; its position does.
TEST_P(EveryPressure, DiscCaughtByAFingertipEndsWhereTheEnginePutsIt) {
  const Comparison c = compare(Hand::pr2(), Circle(0.03), Pose2(0.1, 0.02, 0.0), GetParam(), 0.2);
  EXPECT_LT(c.maxPositionError, 5e-4);
  EXPECT_LT((c.simulatedFinal.translation() - c.expectedFinal.translation()).norm(), 5e-4);
}

TEST(Box2dAgreement, PolygonWithMoreThanEightVerticesIsSplitAndPushedLikeTheEngine) {
  std::vector<Vec2> vertices;
  for (int i = 0; i < 12; ++i) {
    const double a = 2.0 * kPi * i / 12.0;
    vertices.emplace_back(0.035 * std::cos(a), 0.025 * std::sin(a));
  }
  const ConvexPolygon polygon(vertices);
  const auto pieces = splitConvexPolygon(polygon.vertices());
  ASSERT_EQ(pieces.size(), 2u);
  double area = 0.0;
  for (const auto& piece : pieces) {
    EXPECT_LE(piece.size(), 8u);
    EXPECT_FALSE(ConvexPolygon::validate(piece).has_value());
    area += Shape(ConvexPolygon(piece)).area();
  }
  EXPECT_NEAR(area, Shape(polygon).area(), 1e-12);
  const Comparison c = compare(pointPusher(), polygon, Pose2(0.05, 0.01, 0.0), PressureDistribution::kUniform, 0.05);
  ASSERT_GT(std::abs(c.expectedTurnDeg), 5.0);
  EXPECT_NEAR(c.simulatedTurnDeg, c.expectedTurnDeg, 0.02 * std::abs(c.expectedTurnDeg));
  EXPECT_LT(c.maxPositionError, 5e-4);
}

TEST(Box2dSplit, SmallPolygonsStayWhole) {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(splitConvexPolygon(square), std::vector<std::vector<Vec2>>{square});
  std::vector<Vec2> twenty;
  for (int i = 0; i < 20; ++i) twenty.emplace_back(std::cos(2 * kPi * i / 20), std::sin(2 * kPi * i / 20));
  const auto pieces = splitConvexPolygon(twenty);
  EXPECT_EQ(pieces.size(), 3u);  // 18 fan triangles in runs of 6
  std::size_t covered = 0;
  for (const auto& piece : pieces) covered += piece.size() - 2;
  EXPECT_EQ(covered, 18u);
}

}  // namespace
}  // namespace clutterplan::box2d
