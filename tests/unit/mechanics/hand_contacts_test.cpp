// Contact detection between convex outlines and between hand parts and an object.
#include "clutterplan/mechanics/hand_contacts.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

constexpr double kTol = 1e-12;

TEST(ConvexOutline, FlatFacesGiveTheOverlapEndsAsTwoContacts) {
  // a: a wide palm whose front face is x = 0; b: a 4 cm box 1 mm in front of it, offset in y.
  const ConvexOutline a(Box(Vec2(0.02, 0.1)), Pose2(-0.01, 0.0, 0.0));
  const ConvexOutline b(Box(Vec2(0.04, 0.04)), Pose2(0.021, 0.04, 0.0));
  const OutlineContacts c = collideOutlines(a, b, 0.002);
  ASSERT_EQ(c.count, 2);
  EXPECT_NEAR(c.separation, 0.001, kTol);
  std::array<double, 2> ys{c.points[0].point.y(), c.points[1].point.y()};
  std::sort(ys.begin(), ys.end());
  EXPECT_NEAR(ys[0], 0.02, kTol);  // the box's lower corner
  EXPECT_NEAR(ys[1], 0.05, kTol);  // clipped to the palm's edge at y = 0.05
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(c.points[i].gap, 0.001, kTol);
    EXPECT_NEAR((c.points[i].normal - Vec2(1, 0)).norm(), 0.0, kTol);
    EXPECT_NEAR(c.points[i].point.x(), 0.001, kTol);  // on b's boundary
  }
  EXPECT_EQ(collideOutlines(a, b, 0.0005).count, 0);
}

TEST(ConvexOutline, TiltedCornerGivesOnePointContact) {
  const ConvexOutline palm(Box(Vec2(0.02, 0.2)), Pose2(-0.01, 0.0, 0.0));
  const double half = 0.045;
  const double yaw = degToRad(20.0);
  // Place the square so that its lowest-x corner is 0.5 mm in front of the palm.
  const double reach = half * (std::cos(yaw) + std::sin(yaw));
  const ConvexOutline square(Box(Vec2(0.09, 0.09)), Pose2(reach + 0.0005, 0.01, yaw));
  const OutlineContacts c = collideOutlines(palm, square, 0.002);
  ASSERT_EQ(c.count, 1);
  EXPECT_NEAR(c.points[0].gap, 0.0005, 1e-12);
  EXPECT_NEAR(c.points[0].point.x(), 0.0005, 1e-12);
  EXPECT_NEAR(c.points[0].normal.x(), 1.0, 1e-12);
}

TEST(ConvexOutline, ObjectCornerAgainstHandFaceUsesTheObjectFace) {
  // A fingertip corner touching a big object's face: the reference face is the object's.
  const ConvexOutline finger(Box(Vec2(0.05, 0.015)), Pose2(0.025, 0.0, degToRad(30.0)));
  const ConvexOutline object(Box(Vec2(0.2, 0.2)), Pose2(0.151, 0.0, 0.0));  // face at x = 0.051
  const OutlineContacts c = collideOutlines(finger, object, 0.005);
  ASSERT_EQ(c.count, 1);
  const Vec2 tip = Pose2(0.025, 0.0, degToRad(30.0)) * Vec2(0.025, -0.0075);
  EXPECT_NEAR(c.points[0].gap, 0.051 - tip.x(), 1e-12);
  EXPECT_NEAR(c.points[0].point.x(), 0.051, 1e-12);  // projected onto the object's face
  EXPECT_NEAR(c.points[0].point.y(), tip.y(), 1e-12);
  EXPECT_NEAR((c.points[0].normal - Vec2(1, 0)).norm(), 0.0, 1e-12);
}

TEST(ConvexOutline, PenetrationHasNegativeGap) {
  const ConvexOutline a(Box(Vec2(0.02, 0.1)), Pose2(-0.01, 0.0, 0.0));
  const ConvexOutline b(Box(Vec2(0.04, 0.04)), Pose2(0.019, 0.0, 0.0));
  const OutlineContacts c = collideOutlines(a, b, 0.001);
  ASSERT_EQ(c.count, 2);
  EXPECT_NEAR(c.separation, -0.001, kTol);
  EXPECT_NEAR(c.points[0].gap, -0.001, kTol);
}

TEST(ConvexOutline, DiscAgainstFaceCornerAndDisc) {
  const ConvexOutline box(Box(Vec2(0.02, 0.02)));
  // Face region.
  ConvexOutline disc(Circle(0.01), Pose2(0.025, 0.004, 0.0));
  OutlineContacts c = collideOutlines(box, disc, 0.01);
  ASSERT_EQ(c.count, 1);
  EXPECT_NEAR(c.points[0].gap, 0.005, kTol);
  EXPECT_NEAR((c.points[0].normal - Vec2(1, 0)).norm(), 0.0, kTol);
  EXPECT_NEAR((c.points[0].point - Vec2(0.015, 0.004)).norm(), 0.0, kTol);
  // Corner region: the normal points from the corner to the centre.
  disc.place(Pose2(0.013, 0.014, 0.0));
  c = collideOutlines(box, disc, 0.01);
  ASSERT_EQ(c.count, 1);
  const Vec2 d = Vec2(0.013, 0.014) - Vec2(0.01, 0.01);
  EXPECT_NEAR(c.points[0].gap, d.norm() - 0.01, kTol);
  EXPECT_NEAR((c.points[0].normal - d.normalized()).norm(), 0.0, kTol);
  // The other way round: disc pusher into a box face; the point is on the box.
  const ConvexOutline pusher(Circle(0.005), Pose2(-0.016, 0.003, 0.0));
  c = collideOutlines(pusher, box, 0.01);
  ASSERT_EQ(c.count, 1);
  EXPECT_NEAR(c.points[0].gap, 0.001, kTol);
  EXPECT_NEAR((c.points[0].normal - Vec2(1, 0)).norm(), 0.0, kTol);
  EXPECT_NEAR((c.points[0].point - Vec2(-0.01, 0.003)).norm(), 0.0, kTol);
  // Disc on disc.
  const ConvexOutline d1(Circle(0.01));
  const ConvexOutline d2(Circle(0.02), Pose2(0.018, 0.024, 0.0));
  c = collideOutlines(d1, d2, 0.0);
  ASSERT_EQ(c.count, 1);
  EXPECT_NEAR(c.points[0].gap, 0.03 - 0.03, kTol);
  EXPECT_NEAR((c.points[0].normal - Vec2(0.6, 0.8)).norm(), 0.0, kTol);
}

TEST(ConvexOutline, CornerAgainstCornerUsesTheClosestVertices) {
  // Two axis-aligned squares diagonally apart: no face overlaps the other; the closest features
  // are two corners, 1 mm apart along the diagonal.
  const ConvexOutline a(Box(Vec2(0.02, 0.02)));
  const double d = 0.001 / std::sqrt(2.0);
  const ConvexOutline b(Box(Vec2(0.02, 0.02)), Pose2(0.02 + d, 0.02 + d, 0.0));
  const OutlineContacts c = collideOutlines(a, b, 0.002);
  ASSERT_EQ(c.count, 1);
  EXPECT_NEAR(c.points[0].gap, 0.001, 1e-12);
  EXPECT_NEAR((c.points[0].normal - Vec2(1, 1).normalized()).norm(), 0.0, 1e-9);
  EXPECT_NEAR((c.points[0].point - Vec2(0.01 + d, 0.01 + d)).norm(), 0.0, 1e-12);
  EXPECT_LE(c.separation, 0.001);
  EXPECT_EQ(collideOutlines(a, b, 0.0009).count, 0);
}

// Brute-force distance between two shapes: vertex-to-segment distances of their polygon
// approximations, both ways (a disc becomes a 720-gon, 1e-5 relative inside its circle).
double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * e)).norm();
}

double sampledDistance(const Shape& a, const Pose2& X_A, const Shape& b, const Pose2& X_B) {
  std::vector<Vec2> pa = a.polygonApproximation(720);
  std::vector<Vec2> pb = b.polygonApproximation(720);
  for (Vec2& p : pa) p = X_A * p;
  for (Vec2& p : pb) p = X_B * p;
  double best = 1e9;
  for (int pass = 0; pass < 2; ++pass) {
    const auto& points = pass == 0 ? pa : pb;
    const auto& poly = pass == 0 ? pb : pa;
    for (const Vec2& p : points) {
      for (std::size_t i = 0; i < poly.size(); ++i) {
        best = std::min(best, pointSegmentDistance(p, poly[i], poly[(i + 1) % poly.size()]));
      }
    }
  }
  return best;
}

TEST(ConvexOutline, SeparationIsALowerBoundOnTheDistance) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Shape hexagon = ConvexPolygon(
      {{0.02, 0}, {0.01, 0.017}, {-0.01, 0.017}, {-0.02, 0}, {-0.01, -0.017}, {0.01, -0.017}});
  const std::vector<Shape> shapes{Box(Vec2(0.03, 0.02)), Circle(0.012), hexagon};
  for (int trial = 0; trial < 60; ++trial) {
    const Shape& a = shapes[trial % 3];
    const Shape& b = shapes[(trial / 3) % 3];
    const Pose2 Xa(0, 0, kPi * unit(rng));
    const Pose2 Xb(0.04 + 0.03 * unit(rng), 0.03 * unit(rng), kPi * unit(rng));
    const double truth = sampledDistance(a, Xa, b, Xb);
    if (truth < 1e-4) continue;  // the sampled distance is only meaningful when apart
    const OutlineContacts c = collideOutlines(ConvexOutline(a, Xa), ConvexOutline(b, Xb), 1.0);
    EXPECT_LE(c.separation, truth + 2e-6) << trial;
    if (a.asCircle() || b.asCircle()) {
      // Exact against a disc (up to the polygon approximation of the disc in the sampling).
      EXPECT_NEAR(c.separation, truth, 2e-5) << trial;
    }
    EXPECT_GE(c.count, 1);
  }
}

std::vector<HandPart> gripperParts(double opening = 0.09, double fingerLength = 0.05,
                                   double fingerWidth = 0.015, double palmDepth = 0.03) {
  return Hand("test", GripperGeometry{opening, fingerLength, fingerWidth, palmDepth, 0.09}).parts();
}

TEST(HandContacts, BoxAgainstPalmAndFingerSides) {
  const auto parts = gripperParts();
  ASSERT_EQ(parts.size(), 3u);
  // A box 8 cm wide (y) resting on the palm, touching the left finger's inner face.
  const Box box(Vec2(0.04, 0.08));
  const Pose2 X_HO(0.02, 0.005, 0.0);  // spans y ∈ [−0.035, 0.045]
  const std::vector<HandContact> contacts = findHandContacts(parts, box, X_HO, 1e-6);
  int palm = 0;
  int left = 0;
  int right = 0;
  for (const HandContact& c : contacts) {
    const std::string& name = parts[static_cast<std::size_t>(c.part)].name;
    if (name == "palm") {
      ++palm;
      EXPECT_NEAR((c.normal_H - Vec2(1, 0)).norm(), 0.0, kTol);
      EXPECT_NEAR(c.point_H.x(), 0.0, kTol);
    } else if (name == "left_finger") {
      ++left;
      EXPECT_NEAR((c.normal_H - Vec2(0, -1)).norm(), 0.0, kTol);
      EXPECT_NEAR(c.point_H.y(), 0.045, kTol);
    } else {
      ++right;
    }
    EXPECT_NEAR(c.gap, 0.0, 1e-12);
  }
  EXPECT_EQ(palm, 2);
  EXPECT_EQ(left, 2);
  EXPECT_EQ(right, 0);
}

TEST(HandContacts, FingertipPushesAWideObject) {
  const auto parts = gripperParts();
  // A box wider than the opening in front of the fingertips: both fingertip faces touch it.
  const Box box(Vec2(0.05, 0.2));
  const std::vector<HandContact> contacts = findHandContacts(parts, box, Pose2(0.075, 0, 0), 1e-6);
  ASSERT_EQ(contacts.size(), 4u);
  for (const HandContact& c : contacts) {
    EXPECT_NE(parts[static_cast<std::size_t>(c.part)].name, "palm");
    EXPECT_NEAR(c.point_H.x(), 0.05, kTol);
    EXPECT_NEAR(std::abs(c.point_H.y()), c.point_H.y() > 0 ? c.point_H.y() : -c.point_H.y(), kTol);
    const double ay = std::abs(c.point_H.y());
    EXPECT_TRUE(std::abs(ay - 0.045) < kTol || std::abs(ay - 0.06) < kTol) << ay;
  }
}

TEST(HandContacts, PusherOfEveryShape) {
  const Shape object = Box(Vec2(0.09, 0.09));
  const Shape hexagon = ConvexPolygon({{0.01, 0},
                                       {0.005, 0.0087},
                                       {-0.005, 0.0087},
                                       {-0.01, 0},
                                       {-0.005, -0.0087},
                                       {0.005, -0.0087}});
  for (const Shape& pusher : {Shape(Circle(0.005)), Shape(Box(Vec2(0.01, 0.01))), hexagon}) {
    const std::vector<HandPart> parts{{"pusher", PlacedShape{pusher, Pose2()}}};
    // The box's back face at x = front of the pusher + 0.3 mm.
    double front = pusher.asCircle() ? pusher.asCircle()->radius() : 0.0;
    for (const Vec2& v : pusher.vertices()) front = std::max(front, v.x());
    const Pose2 X_HO(front + 0.0003 + 0.045, 0.01, 0.0);
    const std::vector<HandContact> contacts = findHandContacts(parts, object, X_HO, 0.001);
    ASSERT_GE(contacts.size(), 1u) << toString(pusher.type());
    for (const HandContact& c : contacts) {
      EXPECT_NEAR(c.gap, 0.0003, 1e-9) << toString(pusher.type());
      EXPECT_NEAR((c.normal_H - Vec2(1, 0)).norm(), 0.0, 1e-9);
      EXPECT_NEAR(c.point_H.x(), front + 0.0003, 1e-9);
    }
  }
}

TEST(HandContacts, RejectsTooManyParts) {
  const std::vector<HandPart> parts(5, HandPart{"p", PlacedShape{Circle(0.01), Pose2()}});
  EXPECT_THROW(HandContactFinder(parts, Circle(0.02)), InvalidArgument);
  EXPECT_THROW(HandContactFinder({}, Circle(0.02)), InvalidArgument);
}

}  // namespace
}  // namespace clutterplan
