// Integrated pushes (reference case 11 and more): straight translation, turning sense, aligning
// flush, graspability, lost and regained contact, convergence in the step, random properties.
#include "clutterplan/mechanics/push_simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "clutterplan/core/error.hpp"
#include "clutterplan/mechanics/limit_surface.hpp"
#include "clutterplan/mechanics/single_contact.hpp"

namespace clutterplan {
namespace {

constexpr double kMu = 0.6;

// A flat pusher: a 2 cm deep, 40 cm wide board whose front face is x = 0 in the hand frame.
Hand flatPalm() { return Hand("board", PusherGeometry{Box(Vec2(0.02, 0.4))}); }
std::vector<HandPart> boardParts(double frontX, double width) {
  return {HandPart{"board", PlacedShape{Box(Vec2(0.02, width)), Pose2(frontX - 0.01, 0.0, 0.0)}}};
}

// Yaw distance to the nearest multiple of 90° (a square is flush on the palm then).
double offFlush(double yaw) {
  const double quarter = kPi / 2;
  return std::abs(yaw - quarter * std::round(yaw / quarter));
}

// Travel at which a square first sits flush (within tolerance) on the pusher.
std::optional<double> flushTravel(const PushResult& r, double tolerance) {
  for (const PushSample& s : r.trajectory) {
    if (offFlush(s.X_H0O.yaw()) < tolerance) return s.travel;
  }
  return std::nullopt;
}

void expectHealthy(const PushResult& r, const std::string& what) {
  for (const PushSample& s : r.trajectory) ASSERT_TRUE(s.X_H0O.isFinite()) << what;
  EXPECT_LE(r.diagnostics.maxPenetration, kPenetrationTolerance) << what;
  EXPECT_LE(r.diagnostics.maxConeViolation, 1e-7) << what;
  EXPECT_GE(r.diagnostics.minHandPower, -1e-7) << what;
  EXPECT_EQ(r.diagnostics.approximateSolves, 0) << what;
}

TEST(PushSimulator, DiscPushedByAFlatPalmTranslatesStraight) {
  const Circle disc(0.04);
  for (double offset : {0.0, 0.01, -0.07, 0.15}) {
    for (auto pressure : {PressureDistribution::kCenter, PressureDistribution::kPeriphery}) {
      const Pose2 start(0.1, offset, 0.3);
      const PushResult r = simulatePush(flatPalm(), disc, pressure, kMu, start);
      expectHealthy(r, "disc");
      ASSERT_TRUE(r.moved);
      EXPECT_NEAR(r.finalPose().y(), offset, 1e-9) << offset;
      EXPECT_NEAR(r.finalPose().yaw(), 0.3, 1e-9) << offset;
      // It ends resting on the board's face at x = 0.01 in the final hand frame.
      EXPECT_NEAR(r.finalPose().x() - r.finalTravel(), 0.01 + 0.04, 2e-5);
    }
  }
}

TEST(PushSimulator, HandTravelsFreelyUntilContact) {
  const PushResult r = simulatePush(flatPalm(), Box(Vec2(0.05, 0.05)),
                                    PressureDistribution::kUniform, kMu, Pose2(0.2, 0.0, 0.0));
  // Contact at travel 0.2 − 0.025 − 0.01 = 0.165; the box never moves before.
  ASSERT_EQ(r.trajectory.size(), 501u);
  for (const PushSample& s : r.trajectory) {
    if (s.travel <= 0.165 - 1e-9) EXPECT_NEAR(s.X_H0O.x(), 0.2, 1e-12) << s.travel;
    if (s.travel >= 0.166) EXPECT_NEAR(s.X_H0O.x(), s.travel + 0.035, 2e-5) << s.travel;
  }
  EXPECT_NEAR(r.trajectory[137].travel, 0.137, 1e-12);
  EXPECT_NEAR(r.finalTravel(), 0.5, 1e-12);
  EXPECT_GT(r.diagnostics.freeSteps, 100);
  // Out of the way: never touched.
  const PushResult miss = simulatePush(flatPalm(), Box(Vec2(0.05, 0.05)),
                                       PressureDistribution::kUniform, kMu, Pose2(0.2, 0.3, 0.0));
  EXPECT_FALSE(miss.moved);
  EXPECT_EQ(miss.diagnostics.steps, 0);
}

TEST(PushSimulator, OffCentrePointPushTurnsWithTheVotingSign) {
  const Hand pointPusher("point", PusherGeometry{Circle(0.005)});
  const Box square(Vec2(0.09, 0.09));
  const double c = limitSurfaceRadius(square, PressureDistribution::kUniform);
  for (double offset : {0.02, -0.02, 0.035}) {
    // Pusher at y = 0 hits the square's back face at height −offset relative to its COM.
    const Pose2 start(0.06, offset, 0.0);
    PushOptions options;
    options.distance = 0.03;
    const PushResult r = PushSimulator(pointPusher, square, c, kMu).push(start, options);
    expectHealthy(r, "point push");
    const Vec2 rc(-0.045, -offset);
    const Vec2 n(1, 0);
    const Vec2 t = perp(n);
    const int votes =
        (cross(rc, n + kMu * t) > 0) + (cross(rc, n - kMu * t) > 0) + (cross(rc, n) > 0);
    const double turned = r.finalPose().yaw();
    EXPECT_GT(std::abs(turned), 0.01) << offset;
    EXPECT_EQ(turned > 0, votes >= 2) << offset;
    // Early on the turn rate matches the single-contact solution.
    const double omega = singleContactMotion(c, rc, n, n, kMu).twist.z();
    const double touch = 0.06 - 0.045 - 0.005;
    for (const PushSample& s : r.trajectory) {
      if (std::abs(s.travel - (touch + 0.002)) < 1e-9) {
        EXPECT_NEAR(s.X_H0O.yaw(), omega * 0.002, 0.05 * std::abs(omega * 0.002)) << offset;
      }
    }
  }
}

TEST(PushSimulator, TiltedSquareTurnsFlushThenTranslates) {
  const Box square(Vec2(0.09, 0.09));
  for (double deg : {20.0, -30.0, 10.0}) {
    const Pose2 start(0.12, 0.005, degToRad(deg));
    const PushResult r =
        simulatePush(flatPalm(), square, PressureDistribution::kUniform, kMu, start);
    expectHealthy(r, "tilted square");
    const std::optional<double> flush = flushTravel(r, degToRad(0.1));
    ASSERT_TRUE(flush.has_value()) << deg;
    EXPECT_LT(*flush, 0.4);
    // After becoming flush the square translates with the board: the yaw stays put.
    const double flushYaw = r.finalPose().yaw();
    EXPECT_LT(offFlush(flushYaw), degToRad(0.1));
    for (const PushSample& s : r.trajectory) {
      if (s.travel > *flush + 0.01) {
        EXPECT_NEAR(s.X_H0O.yaw(), flushYaw, 1e-6) << deg << " at " << s.travel;
      }
    }
    // And rests on the face (COM 4.5 cm in front of it).
    EXPECT_NEAR(r.finalPose().x() - r.finalTravel(), 0.01 + 0.045, 5e-5);
  }
}

TEST(PushSimulator, TiltedSquareTurnsFlushOnTheGripperPalm) {
  // A 6 cm square, tilted, fits between the fingers; the palm turns it flush and carries it.
  const Hand gripper = Hand::pr2();
  for (double deg : {20.0, -25.0}) {
    const PushResult r =
        simulatePush(gripper, Box(Vec2(0.06, 0.06)), PressureDistribution::kUniform, kMu,
                     Pose2(0.12, 0.0, degToRad(deg)));
    expectHealthy(r, "gripper flush");
    ASSERT_TRUE(flushTravel(r, degToRad(0.1)).has_value()) << deg;
    EXPECT_LT(offFlush(r.finalPose().yaw()), degToRad(0.1)) << deg;
    EXPECT_NEAR(r.finalPose().x() - r.finalTravel(), 0.03, 5e-5) << deg;
    ASSERT_TRUE(r.graspableTravel.has_value());
    EXPECT_LT(*r.graspableTravel, 0.12 - 0.05 + 0.03);  // before it reaches the palm's depth
  }
}

TEST(PushSimulator, FlushDistanceGrowsFromCenterToUniformToPeriphery) {
  const Box square(Vec2(0.09, 0.09));
  const Pose2 start(0.12, 0.01, degToRad(25.0));
  std::vector<double> travels;
  for (auto pressure : {PressureDistribution::kCenter, PressureDistribution::kUniform,
                        PressureDistribution::kPeriphery}) {
    const PushResult r = simulatePush(flatPalm(), square, pressure, kMu, start);
    expectHealthy(r, toString(pressure));
    const std::optional<double> flush = flushTravel(r, degToRad(0.5));
    ASSERT_TRUE(flush.has_value()) << toString(pressure);
    travels.push_back(*flush);
  }
  EXPECT_LT(travels[0], travels[1]);
  EXPECT_LT(travels[1], travels[2]);
}

TEST(PushSimulator, CentredObjectBecomesGraspableWhereGeometryPredicts) {
  const Hand gripper = Hand::pr2();
  // The COM crosses the fingertip line (x = 5 cm) before the palm touches it.
  for (const Shape& object : {Shape(Circle(0.03)), Shape(Box(Vec2(0.06, 0.06)))}) {
    const PushResult r =
        simulatePush(gripper, object, PressureDistribution::kUniform, kMu, Pose2(0.2, 0.0, 0.0));
    ASSERT_TRUE(r.graspableTravel.has_value());
    EXPECT_NEAR(*r.graspableTravel, 0.15, 1e-9);
    EXPECT_NEAR(r.finalTravel(), 0.5, 1e-12);
    PushOptions stop;
    stop.stopWhenGraspable = true;
    const PushResult stopped = simulatePush(gripper, object, PressureDistribution::kUniform, kMu,
                                            Pose2(0.2, 0.0, 0.0), stop);
    EXPECT_NEAR(stopped.finalTravel(), 0.15, 1e-9);
    EXPECT_FALSE(stopped.moved);
    EXPECT_NEAR(stopped.trajectory[stopped.trajectory.size() - 2].travel, 0.15, 1e-9);
  }
  // A box wider than the opening is pushed by the fingertips and never becomes graspable.
  const PushResult wide = simulatePush(gripper, Box(Vec2(0.05, 0.14)),
                                       PressureDistribution::kUniform, kMu, Pose2(0.15, 0.0, 0.0));
  expectHealthy(wide, "wide box");
  EXPECT_TRUE(wide.moved);
  EXPECT_FALSE(wide.graspableTravel.has_value());
  EXPECT_NEAR(wide.finalPose().x() - wide.finalTravel(), 0.05 + 0.025, 5e-5);
  // A pusher has no grasp region.
  EXPECT_FALSE(
      simulatePush(flatPalm(), Circle(0.03), PressureDistribution::kUniform, kMu, Pose2(0.2, 0, 0))
          .graspableTravel.has_value());
}

TEST(PushSimulator, FingertipDeflectsADisc) {
  // A disc (R = 2.5 cm) meeting the left fingertip face (y ∈ [4.5, 6] cm, x = 5 cm):
  //  - centred beyond the inner corner: the corner pushes it into the opening, where it ends
  //    against the palm and the finger's inner face, graspable;
  //  - centred on the face: pushed straight (a flat face on a disc);
  //  - centred beyond the outer corner: pushed out, it slides off and the hand passes it.
  const Hand gripper = Hand::pr2();
  const double R = 0.025;
  for (double y : {0.03, 0.04, 0.052, 0.07}) {
    const PushResult r = simulatePush(gripper, Circle(R), PressureDistribution::kPeriphery, kMu,
                                      Pose2(0.15, y, 0.0));
    expectHealthy(r, "deflected disc");
    EXPECT_TRUE(r.moved);
    const Pose2 end = r.finalPose();
    const Vec2 com_H(end.x() - r.finalTravel(), end.y());
    if (y < 0.045) {
      ASSERT_TRUE(r.graspableTravel.has_value()) << y;
      EXPECT_NEAR(com_H.y(), 0.045 - R, 1e-4) << y;  // against the inner face
      EXPECT_NEAR(com_H.x(), R, 1e-4) << y;          // against the palm
    } else if (y < 0.06) {
      EXPECT_FALSE(r.graspableTravel.has_value()) << y;
      EXPECT_NEAR(com_H.y(), y, 1e-9);
      EXPECT_NEAR(com_H.x(), 0.05 + R, 1e-4);
    } else {
      EXPECT_FALSE(r.graspableTravel.has_value()) << y;
      EXPECT_NEAR(com_H.y(), 0.06 + R, 1e-4);  // just clear of the finger's outer face
      EXPECT_LT(com_H.x(), -0.1);              // the hand went past it
    }
  }
}

TEST(PushSimulator, ContactIsLostAndRegained) {
  // A narrow pusher in front pushes a disc near its edge: the disc slides off to the side
  // (contact lost). A wide board 15 cm behind catches it later (contact regained) and it then
  // translates straight.
  std::vector<HandPart> parts{
      HandPart{"finger", PlacedShape{Box(Vec2(0.15, 0.01)), Pose2(0.075, 0.0, 0.0)}},
      HandPart{"board", PlacedShape{Box(Vec2(0.02, 0.4)), Pose2(-0.01, 0.0, 0.0)}}};
  const Circle disc(0.02);
  PushSimulator sim(parts, std::nullopt, disc,
                    limitSurfaceRadius(disc, PressureDistribution::kUniform), kMu);
  const PushResult r = sim.push(Pose2(0.25, 0.017, 0.0));
  expectHealthy(r, "lost and regained");
  // Phases by how the pose changes between consecutive samples.
  int phase = 0;  // 0 before contact, 1 pushed by the finger, 2 still, 3 pushed by the board
  double lostAt = 0.0;
  double regainedAt = 0.0;
  for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
    const bool moving =
        (r.trajectory[i].X_H0O.translation() - r.trajectory[i - 1].X_H0O.translation()).norm() >
        1e-9;
    if (phase == 0 && moving) phase = 1;
    if (phase == 1 && !moving) {
      phase = 2;
      lostAt = r.trajectory[i].travel;
    }
    if (phase == 2 && moving) {
      phase = 3;
      regainedAt = r.trajectory[i].travel;
    }
    if (phase == 3) EXPECT_TRUE(moving) << "at " << r.trajectory[i].travel;
  }
  ASSERT_EQ(phase, 3);
  EXPECT_GT(regainedAt, lostAt);
  // The disc left the finger's side (|y| ≥ 0.005 + R) and was caught by the board.
  EXPECT_GT(std::abs(r.finalPose().y()), 0.025 - 1e-4);
  EXPECT_NEAR(r.finalPose().x() - r.finalTravel(), 0.02, 5e-5);
  const double yAtRegain = r.finalPose().y();
  for (const PushSample& s : r.trajectory) {
    if (s.travel > regainedAt + 0.002) EXPECT_NEAR(s.X_H0O.y(), yAtRegain, 1e-9);
  }
}

TEST(PushSimulator, ConvergesAsTheStepHalves) {
  // Against a reference with a 1/16 mm step: the error shrinks as the step is refined (first
  // order, with some noise from when contacts start), and the default 1 mm step is within 0.5 mm
  // and 0.5° after 30 cm of pushing.
  const Hand gripper = Hand::pr2();
  struct Case {
    Shape shape;
    Pose2 start;
  };
  const std::vector<Case> cases{{Box(Vec2(0.07, 0.05)), Pose2(0.12, 0.03, degToRad(35.0))},
                                {Box(Vec2(0.09, 0.09)), Pose2(0.12, 0.02, degToRad(25.0))},
                                {Circle(0.03), Pose2(0.12, 0.035, 0.0)}};
  for (const Case& c : cases) {
    auto run = [&](double step) {
      PushOptions options;
      options.step = step;
      options.sampleSpacing = 2e-3;
      options.distance = 0.3;
      const PushResult r =
          simulatePush(gripper, c.shape, PressureDistribution::kUniform, kMu, c.start, options);
      expectHealthy(r, "convergence");
      return r.finalPose();
    };
    const Pose2 reference = run(6.25e-5);
    std::vector<double> position;
    std::vector<double> yaw;
    for (double step : {2e-3, 1e-3, 2.5e-4}) {
      const Pose2 p = run(step);
      position.push_back((p.translation() - reference.translation()).norm());
      yaw.push_back(std::abs(wrapAngle(p.yaw() - reference.yaw())));
    }
    EXPECT_LT(position[1], 5e-4) << toString(c.shape.type());
    EXPECT_LT(yaw[1], degToRad(0.5)) << toString(c.shape.type());
    EXPECT_LT(position[2] + 0.05 * yaw[2], 0.5 * (position[0] + 0.05 * yaw[0]))
        << toString(c.shape.type());
  }
}

// A random push of the trial's kind: a box, disc or convex polygon of 4–10 cm, one of three
// hands, one of the three pressure distributions, μ in [0.1, 1], a start 7–17 cm ahead of the hand.
struct RandomPush {
  Shape shape;
  const Hand* hand;
  PressureDistribution pressure;
  double mu;
  Pose2 start;
};

RandomPush randomPush(int trial, std::mt19937_64& rng, const std::vector<const Hand*>& hands) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double s1 = 0.02 + 0.03 * (0.5 + 0.5 * unit(rng));
  const double s2 = 0.02 + 0.03 * (0.5 + 0.5 * unit(rng));
  std::vector<Shape> shapes{Box(Vec2(2 * s1, 2 * s2)), Circle(s1)};
  // A random convex polygon: sorted angles on an ellipse.
  std::vector<double> angles;
  for (int k = 0; k < 7; ++k) angles.push_back(kPi * unit(rng));
  std::sort(angles.begin(), angles.end());
  std::vector<Vec2> v;
  for (double a : angles) v.emplace_back(s1 * std::cos(a), s2 * std::sin(a));
  if (!ConvexPolygon::validate(v)) {
    const ConvexPolygon poly(v);
    const Vec2 centroid = Shape(poly).centroid();
    for (Vec2& p : v) p -= centroid;
    shapes.push_back(ConvexPolygon(v));
  }
  RandomPush push{shapes[static_cast<std::size_t>(trial) % shapes.size()],
                  hands[static_cast<std::size_t>(trial / 3) % hands.size()],
                  static_cast<PressureDistribution>(trial % 3), 0.0, Pose2()};
  push.mu = 0.1 + 0.9 * (0.5 + 0.5 * unit(rng));
  // One draw per statement (a call's arguments are evaluated in an unspecified order), so
  // every compiler tries the same pushes; the order is the one GCC used.
  const double yaw = kPi * unit(rng);
  const double y = 0.06 * unit(rng);
  push.start = Pose2(0.12 + 0.05 * unit(rng), y, yaw);
  return push;
}

const std::vector<const Hand*>& threeHands() {
  static const Hand gripper = Hand::pr2();
  static const Hand pointPusher("point", PusherGeometry{Circle(0.008)});
  static const Hand boxPusher("box", PusherGeometry{Box(Vec2(0.03, 0.06))});
  static const std::vector<const Hand*> hands{&gripper, &pointPusher, &boxPusher};
  return hands;
}

TEST(PushSimulator, RandomPushesArePhysical) {
  std::mt19937_64 rng(2012);
  int moved = 0;
  int tried = 0;
  // 400 trials: about one in fifty (a thin polygon spun by centre pressure) once met the hand
  // late, and 80 trials did not include one.
  for (int trial = 0; trial < 400; ++trial) {
    const RandomPush p = randomPush(trial, rng, threeHands());
    if (!findHandContacts(p.hand->parts(), p.shape, p.start, 0.0).empty()) continue;  // overlaps
    ++tried;
    PushOptions options;
    options.distance = 0.3;
    const PushResult r = simulatePush(*p.hand, p.shape, p.pressure, p.mu, p.start, options);
    expectHealthy(r, "trial " + std::to_string(trial));
    moved += r.moved;
  }
  EXPECT_GT(tried, 200);
  EXPECT_GT(moved, tried / 2);
}

TEST(PushSimulator, SteadyStatesEndTheIntegrationWithTheSameTrajectory) {
  std::mt19937_64 rng(1999);
  long steady = 0;
  long integrated = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const RandomPush p = randomPush(trial, rng, threeHands());
    if (!findHandContacts(p.hand->parts(), p.shape, p.start, 0.0).empty()) continue;
    PushOptions options;
    options.distance = 0.3;
    const PushResult fast = simulatePush(*p.hand, p.shape, p.pressure, p.mu, p.start, options);
    options.extrapolateSteadyStates = false;
    const PushResult full = simulatePush(*p.hand, p.shape, p.pressure, p.mu, p.start, options);
    ASSERT_EQ(fast.trajectory.size(), full.trajectory.size()) << "trial " << trial;
    for (std::size_t i = 0; i < full.trajectory.size(); ++i) {
      const Pose2& a = fast.trajectory[i].X_H0O;
      const Pose2& b = full.trajectory[i].X_H0O;
      ASSERT_EQ(fast.trajectory[i].travel, full.trajectory[i].travel);
      ASSERT_NEAR(a.x(), b.x(), 1e-9) << "trial " << trial << " sample " << i;
      ASSERT_NEAR(a.y(), b.y(), 1e-9) << "trial " << trial << " sample " << i;
      ASSERT_NEAR(wrapAngle(a.yaw() - b.yaw()), 0.0, 1e-9) << "trial " << trial;
    }
    EXPECT_EQ(fast.graspableTravel, full.graspableTravel) << "trial " << trial;
    EXPECT_EQ(fast.moved, full.moved) << "trial " << trial;
    EXPECT_EQ(full.diagnostics.steadySteps, 0);
    steady += fast.diagnostics.steadySteps;
    integrated += full.diagnostics.steps + full.diagnostics.freeSteps;
  }
  // The shortcut is taken: a good part of the steps follow from a steady state.
  EXPECT_GT(steady, integrated / 5);
}

TEST(PushSimulator, AFastTurningObjectIsIntegratedInParts) {
  // A thin polygon under centre pressure (c = 0.73 mm) spins about its centre of mass, by up to
  // 40° per millimetre of travel. Integrated in whole 1 mm steps, its corner followed the chord
  // instead of the arc and ended 0.81 mm inside the gripper; in parts of 1° it stays out.
  const ConvexPolygon sliver({{0.0021263559873934612, -0.030006300907838141},
                              {0.0036039735425030398, -0.030311326374961822},
                              {0.0057701339626694981, -0.030547031302035326},
                              {0.0085344161854353853, 0.02264324088621911},
                              {0.0052514598947538283, 0.022665606239786508},
                              {-0.0026300533634774801, 0.020316251532863049},
                              {-0.013092175514259504, 0.0088194403924763375}});
  const Pose2 start(0.12300518724987197, 0.030488495845576821, 1.2071899139513484);
  PushOptions options;
  options.distance = 0.3;
  const PushResult r = simulatePush(Hand::pr2(), sliver, PressureDistribution::kCenter,
                                    0.57213241185802, start, options);
  expectHealthy(r, "sliver");
  EXPECT_GT(r.diagnostics.splitSteps, 0);
  EXPECT_LT(r.diagnostics.splitSteps, r.diagnostics.steps);
  // An object that turns slowly is integrated in whole steps, as before.
  const PushResult box =
      simulatePush(Hand::pr2(), Box(Vec2(0.07, 0.05)), PressureDistribution::kUniform, kMu,
                   Pose2(0.12, 0.03, degToRad(35.0)), options);
  EXPECT_EQ(box.diagnostics.splitSteps, 0);
}

TEST(PushSimulator, StartingInOverlapIsProjectedOut) {
  // A box whose back 5 mm sit inside the board: pushed out first, then pushed normally.
  const PushResult r = simulatePush(flatPalm(), Box(Vec2(0.04, 0.04)),
                                    PressureDistribution::kUniform, kMu, Pose2(0.025, 0.0, 0.0));
  EXPECT_NEAR(r.diagnostics.initialPenetration, 0.005, 1e-12);
  EXPECT_GE(r.diagnostics.projections, 1);
  EXPECT_LE(r.diagnostics.maxPenetration, kPenetrationTolerance);
  EXPECT_NEAR(r.finalPose().x() - r.finalTravel(), 0.03, 5e-5);
}

TEST(PushSimulator, DeterministicAndFiniteAtZeroC) {
  const Hand gripper = Hand::pr2();
  const Box box(Vec2(0.06, 0.04));
  const Pose2 start(0.1, 0.03, degToRad(15.0));
  // Mass at the centre (c = 0): off-centre contacts spin the box about its COM, finitely.
  const PushResult a = simulatePush(gripper, box, 0.0, kMu, start);
  const PushResult b = simulatePush(gripper, box, 0.0, kMu, start);
  expectHealthy(a, "c = 0");
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].X_H0O.x(), b.trajectory[i].X_H0O.x());
    EXPECT_EQ(a.trajectory[i].X_H0O.y(), b.trajectory[i].X_H0O.y());
    EXPECT_EQ(a.trajectory[i].X_H0O.yaw(), b.trajectory[i].X_H0O.yaw());
  }
  EXPECT_TRUE(a.moved);
  // And it ends up in the gripper, against the palm (COM at half its length from it, in some
  // orientation).
  const Vec2 com_H(a.finalPose().x() - a.finalTravel(), a.finalPose().y());
  EXPECT_LT(com_H.x(), 0.05);
  EXPECT_GT(com_H.x(), 0.019);
  EXPECT_TRUE(a.graspableTravel.has_value());
}

TEST(PushSimulator, RejectsBadOptions) {
  PushOptions options;
  options.step = 0.0;
  EXPECT_THROW(simulatePush(flatPalm(), Circle(0.03), 0.02, kMu, Pose2(0.1, 0, 0), options),
               InvalidArgument);
  EXPECT_THROW(simulatePush(flatPalm(), Circle(0.03), -0.02, kMu, Pose2(0.1, 0, 0)),
               InvalidArgument);
  EXPECT_THROW(simulatePush(flatPalm(), Circle(0.03), 0.02, -1.0, Pose2(0.1, 0, 0)),
               InvalidArgument);
}

}  // namespace
}  // namespace clutterplan

namespace clutterplan {
namespace {

// A distance that is not a whole number of steps ends with one shorter step, never a zero-length
// one (which once divided a contact gap by zero).
TEST(PushSimulator, PartialLastStepIsHandledAndIsAPrefixOfTheLongPush) {
  const Hand hand = Hand::pr2();
  const Shape disc = Circle(0.035);
  // Touching the right fingertip's corner at the start.
  const Pose2 X_HO(0.0825, 0.073, -kPi / 2);
  PushOptions longPush;
  longPush.distance = 0.1;
  const PushResult full =
      simulatePush(hand, disc, PressureDistribution::kPeriphery, 0.6, X_HO, longPush);
  for (double distance : {0.0325, 0.0335352, 0.0309961, 0.0005}) {
    PushOptions options;
    options.distance = distance;
    const PushResult r =
        simulatePush(hand, disc, PressureDistribution::kPeriphery, 0.6, X_HO, options);
    EXPECT_DOUBLE_EQ(r.finalTravel(), distance);
    ASSERT_TRUE(r.finalPose().isFinite());
    // Every whole-step sample equals the long push's sample at the same travel.
    for (std::size_t k = 0; k + 1 < r.trajectory.size(); ++k) {
      EXPECT_NEAR(r.trajectory[k].travel, full.trajectory[k].travel, 1e-12);
      EXPECT_NEAR(
          (r.trajectory[k].X_H0O.translation() - full.trajectory[k].X_H0O.translation()).norm(),
          0.0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace clutterplan
