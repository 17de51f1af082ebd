// Reference cases 2–7 and 10: the single-contact closed forms, and the general solver on one
// contact against them.
#include "clutterplan/mechanics/single_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "clutterplan/core/error.hpp"
#include "clutterplan/geometry/shape.hpp"
#include "clutterplan/mechanics/limit_surface.hpp"

namespace clutterplan {
namespace {

const double kSquareC = limitSurfaceRadius(Box(Vec2(0.09, 0.09)), PressureDistribution::kUniform);

ContactSolution solveOne(double c, const Vec2& r, const Vec2& n, const Vec2& vp, double mu) {
  const ContactInput in{r, n, vp, mu};
  return solveContacts(c, std::span(&in, 1));
}

void expectTwistNear(const Twist& a, const Twist& b, double tol) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

TEST(SingleContact, Case2StickingTwist) {
  const Vec2 r(-0.045, 0.02);
  const Vec2 vp(0.03, 0.005);
  const Twist V = stickingTwist(0.05, r, vp);
  expectTwistNear(V, Twist(0.02664975, -0.00253807, -0.16751269), 1e-7);
  EXPECT_NEAR((pointVelocity(V, r) - vp).norm(), 0.0, 1e-7);
  const SingleContactMotion m = singleContactMotion(0.05, r, Vec2(1, 0), vp, 0.6);
  EXPECT_EQ(m.mode, ContactMode::kStick);
  const ContactSolution s = solveOne(0.05, r, Vec2(1, 0), vp, 0.6);
  EXPECT_EQ(s.status, SolveStatus::kSolved);
  EXPECT_EQ(s.mode[0], ContactMode::kStick);
  expectTwistNear(s.twist, Twist(0.02664975, -0.00253807, -0.16751269), 1e-7);
}

TEST(SingleContact, Case3PushThroughTheCom) {
  for (double c : {0.0, 1e-6, 0.01, 0.05, 1.0, 100.0}) {
    for (const Vec2& n : {Vec2(1, 0), Vec2(0.6, -0.8)}) {
      const Vec2 r = -0.07 * n;
      const Vec2 vp = 0.4 * n;
      expectTwistNear(stickingTwist(c, r, vp), Twist(vp.x(), vp.y(), 0.0), 1e-12);
      expectTwistNear(solveOne(c, r, n, vp, 0.6).twist, Twist(vp.x(), vp.y(), 0.0), 1e-12);
    }
  }
}

TEST(SingleContact, Case4MotionConeSlopes) {
  const double a = 0.09;
  const double px = -a / 2;
  struct Expected {
    double py, top, bottom;
  };
  for (const Expected& e :
       {Expected{0.0, 1.62472, -1.62472}, Expected{2 * a / 9, 1.32965, -0.98157},
        Expected{-a / 3, 0.45184, -1.13148}}) {
    const auto [top, bottom] = faceMotionConeSlopes(kSquareC, px, e.py, 0.6);
    EXPECT_NEAR(top, e.top, 1e-5) << "py = " << e.py;
    EXPECT_NEAR(bottom, e.bottom, 1e-5) << "py = " << e.py;
    // The general construction gives the same edges: left (n + μt) is the top one.
    const MotionCone cone = motionCone(kSquareC, Vec2(px, e.py), Vec2(1, 0), 0.6);
    EXPECT_NEAR(cone.velocityLeft.y() / cone.velocityLeft.x(), e.top, 1e-5);
    EXPECT_NEAR(cone.velocityRight.y() / cone.velocityRight.x(), e.bottom, 1e-5);
  }
}

TEST(SingleContact, Case5ContinuityAtTheConeEdges) {
  const Vec2 n(1, 0);
  const Vec2 t = perp(n);
  const double mu = 0.6;
  for (double py : {0.0, 0.02, -0.03}) {
    const Vec2 r(-0.045, py);
    const MotionCone cone = motionCone(kSquareC, r, n, mu);
    for (int side = 0; side < 2; ++side) {
      const Vec2 edge = side == 0 ? cone.velocityLeft : cone.velocityRight;
      const Vec2 vp = edge / edge.x();  // unit push along n, exactly on the edge
      const Twist stick = stickingTwist(kSquareC, r, vp);
      const Twist slide =
          slidingTwist(kSquareC, r, n, vp, side == 0 ? Vec2(n + mu * t) : Vec2(n - mu * t));
      expectTwistNear(stick, slide, 1e-9);
    }
    // Just past the top edge: slide+, force on n + μt.
    const double top = cone.velocityLeft.y() / cone.velocityLeft.x();
    const Vec2 beyond(1.0, top + 1e-3);
    const SingleContactMotion closed = singleContactMotion(kSquareC, r, n, beyond, mu);
    EXPECT_EQ(closed.mode, ContactMode::kSlidePositive);
    const ContactSolution s = solveOne(kSquareC, r, n, beyond, mu);
    EXPECT_EQ(s.mode[0], ContactMode::kSlidePositive);
    EXPECT_GT(s.normalForce[0], 0.0);
    EXPECT_NEAR(s.tangentialForce[0], mu * s.normalForce[0], 1e-12);
    expectTwistNear(s.twist, closed.twist, 1e-9);
    // Just inside: still sticking.
    const Vec2 inside(1.0, top - 1e-3);
    EXPECT_EQ(solveOne(kSquareC, r, n, inside, mu).mode[0], ContactMode::kStick);
  }
}

TEST(SingleContact, Case6FrictionlessTurnRate) {
  const Vec2 r(-0.045, 0.02);
  const Vec2 n(1, 0);
  const double c = 0.0344;
  const Twist V = frictionlessTwist(c, r, n, n);
  EXPECT_NEAR(V.z(), -12.63137, 1e-5);  // vp = n: the turn per unit push along n
  const ContactSolution s = solveOne(c, r, n, n, 0.0);
  EXPECT_NEAR(s.twist.z(), -12.63137, 1e-5);
  EXPECT_NEAR(pointVelocity(s.twist, r).dot(n), 1.0, 1e-12);
}

TEST(SingleContact, Case7MassAtCentre) {
  const Vec2 r(-0.045, 0.02);
  const Vec2 vp(0.05, 0.01);
  const Twist expected(0.03804124, -0.01690722, -0.59793814);
  expectTwistNear(stickingTwist(0.0, r, vp), expected, 1e-6);
  for (double mu : {0.6, 5.0}) {
    const ContactSolution s = solveOne(0.0, r, Vec2(1, 0), vp, mu);
    ASSERT_TRUE(s.twist.allFinite());
    EXPECT_EQ(s.status, SolveStatus::kSolved);
    EXPECT_EQ(s.mode[0], ContactMode::kStick);
    expectTwistNear(s.twist, expected, 1e-6);
  }
  // The limit is continuous: tiny c agrees with c = 0.
  expectTwistNear(solveOne(1e-7, r, Vec2(1, 0), vp, 0.6).twist, expected, 1e-6);
  // Sliding at c = 0 is a pure turn about the COM, finite.
  const ContactSolution slide = solveOne(0.0, r, Vec2(1, 0), Vec2(0.05, 0.2), 0.3);
  ASSERT_TRUE(slide.twist.allFinite());
  EXPECT_NE(slide.mode[0], ContactMode::kStick);
  const SingleContactMotion closed = singleContactMotion(0.0, r, Vec2(1, 0), Vec2(0.05, 0.2), 0.3);
  expectTwistNear(slide.twist, closed.twist, 1e-9);
  EXPECT_NEAR(slide.twist.head<2>().norm(), 0.0, 1e-12);
  EXPECT_THROW(motionCone(0.0, r, Vec2(1, 0), 0.6), InvalidArgument);
}

TEST(SingleContact, Case10DiscFlatPusher) {
  const double R = 5.0;
  const double c = 2.0 * R / 3.0;
  const double mu = 0.6;
  const Vec2 r(-R, 0.0);
  const Vec2 n(1, 0);
  const double limit = std::atan(mu * (1.0 + R * R / (c * c)));
  EXPECT_NEAR(radToDeg(limit), 62.85, 0.01);
  for (double deg : {10.0, 30.0, 62.7, 62.9, 70.0, 85.0}) {
    const double phi = degToRad(deg);
    const Vec2 vp(std::cos(phi), std::sin(phi));
    const ContactSolution s = solveOne(c, r, n, vp, mu);
    EXPECT_EQ(s.mode[0] == ContactMode::kStick, phi <= limit) << deg;
    EXPECT_EQ(singleContactMotion(c, r, n, vp, mu).mode == ContactMode::kStick, phi <= limit);
  }
  const double phi = degToRad(30.0);
  const ContactSolution s = solveOne(c, r, n, Vec2(std::cos(phi), std::sin(phi)), mu);
  expectTwistNear(s.twist, Twist(0.86603, 0.15385, -0.06923), 1e-5);
}

TEST(SingleContact, SolverMatchesClosedFormsOnRandomContacts) {
  std::mt19937_64 rng(20120712);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> muDist(0.0, 1.5);
  std::uniform_real_distribution<double> cDist(0.005, 0.2);
  int compared = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec2 r(0.1 * unit(rng), 0.1 * unit(rng));
    const double angle = kPi * unit(rng);
    const Vec2 n(std::cos(angle), std::sin(angle));
    const Vec2 vp(unit(rng), unit(rng));
    const double mu = muDist(rng);
    const double c = trial % 10 == 0 ? 0.0 : cDist(rng);
    const ContactSolution s = solveOne(c, r, n, vp, mu);
    ASSERT_TRUE(s.twist.allFinite());
    ASSERT_EQ(s.status, SolveStatus::kSolved) << trial;
    const SingleContactMotion closed = singleContactMotion(c, r, n, vp, mu);
    const double scale = 1.0 + closed.twist.norm();
    EXPECT_LT((s.twist - closed.twist).norm() / scale, 1e-8)
        << "trial " << trial << " mode " << toString(s.mode[0]) << " vs " << toString(closed.mode);
    if ((s.twist - closed.twist).norm() / scale < 1e-8) ++compared;
  }
  EXPECT_EQ(compared, 20000);
}

TEST(SingleContact, MotionConeTestEqualsFrictionConeTest) {
  // Sticking iff vp lies in the motion cone iff the sticking force lies in the friction cone.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 5000; ++trial) {
    const Vec2 r(0.1 * unit(rng), 0.1 * unit(rng));
    const Vec2 n = Vec2(unit(rng), unit(rng)).normalized();
    const Vec2 vp = n + 2.0 * unit(rng) * perp(n);
    const double mu = 0.05 + 1.4 * (0.5 + 0.5 * unit(rng));
    const double c = 0.01 + 0.1 * (0.5 + 0.5 * unit(rng));
    const auto [alpha, beta] = motionConeCoordinates(motionCone(c, r, n, mu), vp);
    const Twist V = stickingTwist(c, r, vp);
    const Vec2 f(V.x(), V.y());
    const double slack = mu * f.dot(n) - std::abs(f.dot(perp(n)));
    if (std::abs(slack) < 1e-9 || std::abs(alpha) < 1e-9 || std::abs(beta) < 1e-9) continue;
    EXPECT_EQ(alpha >= 0 && beta >= 0, slack >= 0) << trial;
  }
}

}  // namespace
}  // namespace clutterplan
