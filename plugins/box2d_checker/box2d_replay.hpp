#pragma once
// A push replayed in Box2D 2.4.1: the scene as a planar rigid-body world where objects touch each
// other, the obstacles and the hand. The only file of clutterplan that sees Box2D types is
// box2d_replay.cpp; docs/validation.md explains the model and its settings.
#include <vector>

#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/planning/plan_checker.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan::box2d {

/// Box2D's slop and polygon skin are compiled in for bodies of 0.1–10 units: the world is in
/// centimetres, converted at the edge.
inline constexpr double kUnitsPerMeter = 100.0;
/// Standard gravity in world units (cm/s²); only its product with the support friction matters.
inline constexpr double kGravity = 9.81 * kUnitsPerMeter;
/// A grasped target's COM may end this far beyond the fingertip line once the fingers closed [m].
inline constexpr double kGraspedComBeyondFingertips = 0.01;
/// Box2D polygons hold at most this many vertices (b2_maxPolygonVertices).
inline constexpr int kMaxPolygonVertices = 8;

struct Box2dSettings {
  double rateHz = 480.0;           // simulation steps per second
  double handSpeed = 0.02;         // hand speed along the push [m/s]; ≤ 2 cm/s stays quasi-static
  double closingSpeed = 0.01;      // speed of each finger while closing [m/s]
  int velocityIterations = 10;     // Box2D solver iterations per step
  int positionIterations = 8;
  double settleTime = 0.1;         // simulated after the fingers stop, before poses are read [s]
  /// false: fixed joint limits F and F·c, the cylinder limit surface. Wrong (off-centre pushes
  /// barely turn); kept so a test can show that the agreement tests would catch it.
  bool ellipsoidSupport = true;
};

/// Convex pieces of at most `maxVertices` vertices whose union is the convex polygon (a fan from
/// the first vertex); the polygon itself when it is small enough. Counter-clockwise like the input.
std::vector<std::vector<Vec2>> splitConvexPolygon(const std::vector<Vec2>& vertices,
                                                  int maxVertices = kMaxPolygonVertices);

/// Replays `request` in a fresh world. Deterministic. Thread-safe: concurrent calls run one at a
/// time, because Box2D keeps global counters. Throws InvalidArgument on a negative
/// distance, a non-finite pose or settings out of range.
ReplayResult replayInBox2d(const Scene& scene, const ReplayRequest& request,
                           const Box2dSettings& settings = {});

}  // namespace clutterplan::box2d
