// The general solver: voting theorem (case 8), flat pushers and line contacts (case 9, Lynch &
// Mason's rule), and complementarity properties on random multi-contact problems.
#include "clutterplan/mechanics/contact_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "clutterplan/core/error.hpp"
#include "clutterplan/geometry/shape.hpp"
#include "clutterplan/mechanics/limit_surface.hpp"

namespace clutterplan {
namespace {

int sign(double x) { return (x > 0) - (x < 0); }

TEST(ContactSolver, Case8MasonsVotingTheorem) {
  std::mt19937_64 rng(1986);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> muDist(0.05, 1.5);
  std::uniform_real_distribution<double> cDist(0.05, 2.0);
  int checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec2 r(unit(rng), unit(rng));
    const Vec2 n = Vec2(unit(rng), unit(rng)).normalized();
    Vec2 vp(unit(rng), unit(rng));
    if (vp.dot(n) <= 1e-3) vp = vp - (vp.dot(n) - 0.5) * n;  // make vp·n > 0
    const double mu = muDist(rng);
    const double c = cDist(rng);
    const ContactInput in{r, n, vp, mu};
    const ContactSolution s = solveContacts(c, std::span(&in, 1));
    ASSERT_EQ(s.status, SolveStatus::kSolved);
    const double omega = s.twist.z();
    if (std::abs(omega) <= 1e-12) continue;
    const Vec2 t = perp(n);
    const int votes = sign(cross(r, n + mu * t)) + sign(cross(r, n - mu * t)) + sign(cross(r, vp));
    ASSERT_EQ(sign(omega), sign(votes)) << "trial " << trial;
    ++checked;
  }
  EXPECT_GE(checked, 10000);
}

// A flat pusher face x = −a/2 of a square, contact segment y ∈ [y0, y1], translating at φ.
ContactSolution flatPush(double c, double y0, double y1, double phi, double mu) {
  const Vec2 vp(std::cos(phi), std::sin(phi));
  const std::array<ContactInput, 2> in{ContactInput{Vec2(-0.045, y0), Vec2(1, 0), vp, mu},
                                       ContactInput{Vec2(-0.045, y1), Vec2(1, 0), vp, mu}};
  return solveContacts(c, in);
}

TEST(ContactSolver, Case9FlatPusherOverAWholeFace) {
  const double c = limitSurfaceRadius(Box(Vec2(0.09, 0.09)), PressureDistribution::kUniform);
  const ContactSolution at20 = flatPush(c, -0.045, 0.045, degToRad(20.0), 0.6);
  ASSERT_EQ(at20.status, SolveStatus::kSolved);
  EXPECT_NEAR(at20.twist.x(), 0.9396926, 1e-6);
  EXPECT_NEAR(at20.twist.y(), 0.3420201, 1e-6);
  EXPECT_LT(std::abs(at20.twist.z()), 1e-9);
  const ContactSolution at45 = flatPush(c, -0.045, 0.045, degToRad(45.0), 0.6);
  ASSERT_EQ(at45.status, SolveStatus::kSolved);
  EXPECT_NEAR(at45.twist.x(), 0.7071068, 1e-6);
  EXPECT_NEAR(at45.twist.y(), 0.4242641, 1e-6);
  EXPECT_LT(std::abs(at45.twist.z()), 1e-9);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(at45.mode[i], ContactMode::kSlidePositive);
    EXPECT_GT(at45.normalForce[i], 0.0);
  }
}

TEST(ContactSolver, LynchMasonRigidTranslationRule) {
  // The face moves the object rigidly iff the line through the COM along vp meets the contact
  // segment and |φ| ≤ atan μ.
  const double c = limitSurfaceRadius(Box(Vec2(0.09, 0.09)), PressureDistribution::kUniform);
  std::mt19937_64 rng(1996);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int rigid = 0;
  int total = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    double y0 = 0.045 * unit(rng);
    double y1 = 0.045 * unit(rng);
    if (std::abs(y1 - y0) < 0.005) continue;
    if (y0 > y1) std::swap(y0, y1);
    const double phi = 1.4 * unit(rng);
    const double mu = 0.2 + 0.8 * (0.5 + 0.5 * unit(rng));
    // Line through the COM along vp meets x = −0.045 at y = −0.045·tan φ.
    const double hit = -0.045 * std::tan(phi);
    const double margin = 1e-3;
    const bool inside =
        hit > y0 + margin && hit < y1 - margin && std::abs(phi) < std::atan(mu) - 1e-3;
    const bool outside =
        hit < y0 - margin || hit > y1 + margin || std::abs(phi) > std::atan(mu) + 1e-3;
    if (!inside && !outside) continue;
    const ContactSolution s = flatPush(c, y0, y1, phi, mu);
    ASSERT_EQ(s.status, SolveStatus::kSolved);
    const Vec2 vp(std::cos(phi), std::sin(phi));
    const bool moved = (s.twist.head<2>() - vp).norm() < 1e-9 && std::abs(s.twist.z()) < 1e-9;
    EXPECT_EQ(moved, inside) << "trial " << trial << " y0=" << y0 << " y1=" << y1 << " phi=" << phi
                             << " mu=" << mu;
    rigid += moved;
    ++total;
  }
  EXPECT_GT(rigid, total / 10);  // both outcomes are exercised
  EXPECT_LT(rigid, total * 9 / 10);
}

TEST(ContactSolver, LineContactTwistIsUniqueAndMatchesOnePointAtTheFaceCentre) {
  // Pushing a face straight: translation along n; a line contact through the COM equals a
  // single contact at the segment centre.
  for (double c : {0.0, 0.004, 0.03}) {
    const ContactSolution s = flatPush(c, -0.02, 0.02, 0.0, 0.6);
    ASSERT_EQ(s.status, SolveStatus::kSolved);
    EXPECT_NEAR((s.twist - Twist(1, 0, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(s.normalForce[0] + s.normalForce[1], 1.0, 1e-9);  // W = M·V = (1, 0, 0)
  }
}

// Rows of the problem, recomputed independently of the solver.
struct Check {
  double maxViolation = 0.0;
  double power = 0.0;
};

Check checkComplementarity(double c, const std::vector<ContactInput>& in,
                           const ContactSolution& s) {
  Check check;
  Wrench W = Wrench::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vec2 f = s.force(static_cast<int>(i), in[i].normal);
    W += wrenchOf(in[i].point, f);
    scale = std::max({scale, f.norm(), in[i].pusherVelocity.norm()});
    check.power += f.dot(in[i].pusherVelocity);
  }
  // V = A·W, written as M·V = W so that c = 0 is covered.
  const Wrench MV(s.twist.x(), s.twist.y(), c * c * s.twist.z());
  double v = (MV - W).cwiseAbs().maxCoeff();
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vec2 n = in[i].normal;
    const Vec2 t = perp(n);
    const Vec2 u = pointVelocity(s.twist, in[i].point) - in[i].pusherVelocity;
    const double fn = s.normalForce[i];
    const double ft = s.tangentialForce[i];
    const double mu = in[i].friction;
    v = std::max({v, -u.dot(n), -fn, std::abs(ft) - mu * fn, std::abs(fn * u.dot(n))});
    // Sliding opposes the tangential force; a contact that slides has its force on the cone edge.
    if (std::abs(u.dot(t)) > 1e-7 * scale) {
      v = std::max(v, ft * sign(u.dot(t)));
      v = std::max(v, std::abs(std::abs(ft) - mu * fn));
    }
  }
  check.maxViolation = v / std::max(scale, 1e-300);
  return check;
}

// Contacts on the boundary of a random convex object, pushed by one rigid pusher motion.
std::vector<ContactInput> randomContacts(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double hx = 0.02 + 0.04 * (0.5 + 0.5 * unit(rng));
  const double hy = 0.02 + 0.04 * (0.5 + 0.5 * unit(rng));
  const Twist pusher(1.0, 0.3 * unit(rng), 5.0 * unit(rng));  // body twist of the pusher
  const Vec2 pusherOrigin(-0.1, 0.05 * unit(rng));
  std::vector<ContactInput> out;
  const double mu = 0.1 + 0.9 * (0.5 + 0.5 * unit(rng));
  for (int i = 0; i < count; ++i) {
    // Pick a face: −x, +y or −y (a pusher from behind, fingers on the sides).
    const int face = static_cast<int>(3 * (0.5 + 0.5 * unit(rng))) % 3;
    Vec2 r;
    Vec2 n;
    if (face == 0) {
      r = {-hx, hy * unit(rng)};
      n = {1, 0};
    } else if (face == 1) {
      r = {hx * unit(rng), hy};
      n = {0, -1};
    } else {
      r = {hx * unit(rng), -hy};
      n = {0, 1};
    }
    const Vec2 vp = pointVelocity(pusher, r - pusherOrigin);
    out.push_back({r, n, vp, mu});
  }
  return out;
}

TEST(ContactSolver, RandomMultiContactProblemsSatisfyComplementarity) {
  std::mt19937_64 rng(42);
  int approximate = 0;
  int total = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const int count = 1 + trial % 4;
    const std::vector<ContactInput> in = randomContacts(rng, count);
    const double c = trial % 7 == 0 ? 0.0 : 0.001 + 0.05 * (trial % 13) / 13.0;
    const ContactSolution s = solveContacts(c, in);
    ASSERT_TRUE(s.twist.allFinite());
    ++total;
    if (s.status != SolveStatus::kSolved) {
      ++approximate;
      continue;
    }
    const Check check = checkComplementarity(c, in, s);
    EXPECT_LT(check.maxViolation, 1e-7) << "trial " << trial << " count " << count << " c " << c;
    EXPECT_GE(check.power, -1e-9) << "the pusher does negative work, trial " << trial;
  }
  RecordProperty("approximate", approximate);
  EXPECT_EQ(approximate, 0) << approximate << " of " << total << " had no exact mode";
}

TEST(ContactSolver, SeparatingPusherGivesNoMotion) {
  const std::array<ContactInput, 2> in{ContactInput{Vec2(-0.05, 0), Vec2(1, 0), Vec2(-1, 0), 0.6},
                                       ContactInput{Vec2(0, 0.05), Vec2(0, -1), Vec2(1, 0), 0.6}};
  for (double c : {0.0, 0.03}) {
    const ContactSolution s = solveContacts(c, in);
    EXPECT_EQ(s.status, SolveStatus::kSolved);
    EXPECT_EQ(s.twist, Twist::Zero());
    EXPECT_EQ(s.mode[0], ContactMode::kSeparate);
    EXPECT_EQ(s.mode[1], ContactMode::kSeparate);
  }
  EXPECT_EQ(solveContacts(0.03, {}).twist, Twist::Zero());
}

TEST(ContactSolver, WedgedObjectTranslatesWithTheHand) {
  // A box against the palm and both fingers: it moves with the hand.
  const double mu = 0.6;
  const Vec2 vp(1, 0);
  const std::vector<ContactInput> in{{Vec2(-0.03, -0.02), Vec2(1, 0), vp, mu},
                                     {Vec2(-0.03, 0.02), Vec2(1, 0), vp, mu},
                                     {Vec2(0.0, 0.02), Vec2(0, -1), vp, mu},
                                     {Vec2(0.0, -0.02), Vec2(0, 1), vp, mu}};
  const ContactSolution s = solveContacts(0.02, in);
  EXPECT_EQ(s.status, SolveStatus::kSolved);
  EXPECT_NEAR((s.twist - Twist(1, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(ContactSolver, RejectsInvalidInput) {
  const ContactInput good{Vec2(-0.05, 0), Vec2(1, 0), Vec2(1, 0), 0.6};
  EXPECT_THROW(solveContacts(-0.1, std::span(&good, 1)), InvalidArgument);
  ContactInput bad = good;
  bad.normal = Vec2(2, 0);
  EXPECT_THROW(solveContacts(0.1, std::span(&bad, 1)), InvalidArgument);
  bad = good;
  bad.friction = -1;
  EXPECT_THROW(solveContacts(0.1, std::span(&bad, 1)), InvalidArgument);
  bad = good;
  bad.point.x() = std::nan("");
  EXPECT_THROW(solveContacts(0.1, std::span(&bad, 1)), InvalidArgument);
  const std::vector<ContactInput> many(kMaxSolverContacts + 1, good);
  EXPECT_THROW(solveContacts(0.1, many), InvalidArgument);
}

}  // namespace
}  // namespace clutterplan
