#include "clutterplan/planning/grasp_evaluator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/mechanics/finger_closing.hpp"
#include "clutterplan/mechanics/limit_surface.hpp"

namespace clutterplan {
namespace {

using Regions = std::array<RoundedConvex, kMaxHandParts>;

// The hand's parts at X_WH, from the context's outlines (no allocation).
int handRegions(const PlanningContext& context, const Pose2& X_WH, Regions& out) {
  int n = 0;
  for (const auto& part : context.handOutlines()) {
    part.outline.placeInto(X_WH * part.X_HS, out[static_cast<std::size_t>(n++)]);
  }
  return n;
}

Pose2 advanced(const Pose2& X_WH0, double s) {
  return Pose2(X_WH0.translation() + s * X_WH0.xAxis(), X_WH0.yaw());
}

std::string sampleSuffix(std::size_t sample) {
  return sample == 0 ? std::string() : fmt::format(", sample {}", sample);
}

// The hand's parts at one yaw, to be placed at many translations along the approach (the
// back-up search): each part's rotation and offset are composed once, with the numbers that
// composing X_WH * X_HS at every step would give. What a part can meet anywhere along the
// searched stretch is gathered from the broad phase once, so each step tests only those.
class HandAtYaw {
 public:
  /// The parts along p_WH from `from` to `to` (the back-up search's two ends).
  HandAtYaw(const PlanningContext& context, const Pose2& X_WH, const Vec2& from, const Vec2& to)
      : context_(context) {
    std::vector<int> ids;
    RoundedConvex region;
    for (const auto& part : context.handOutlines()) {
      Part& p = parts_[static_cast<std::size_t>(count_++)];
      p = {&part.outline,
           X_WH.rotate(part.X_HS.translation()),
           Pose2(0.0, 0.0, wrapAngle(X_WH.yaw() + part.X_HS.yaw())),
           {}};
      Aabb stretch;
      for (const Vec2& end : {from, to}) {
        p.outline->placeInto(p.rotation, p.offset + end, region);
        stretch.extend(region.bounds());
      }
      context.staticGrid().query(stretch, ids);
      p.candidates = ids;
    }
  }

  /// True if some part with the hand at p_WH overlaps an obstacle or an object sample.
  bool overlapsAnything(const Vec2& p_WH) const {
    RoundedConvex region;
    for (int p = 0; p < count_; ++p) {
      const Part& part = parts_[static_cast<std::size_t>(p)];
      part.outline->placeInto(part.rotation, part.offset + p_WH, region);
      for (int id : part.candidates) {
        const RoundedConvex& other = id < context_.obstacleCount()
                                         ? context_.obstacleRegion(static_cast<std::size_t>(id))
                                         : context_.objectRegion(context_.sampleOfId(id).object,
                                                                 context_.sampleOfId(id).sample);
        if (region.bounds().overlaps(other.bounds()) &&
            overlapsDeeperThan(region, other, kContactTolerance)) {
          return true;
        }
      }
    }
    return false;
  }

 private:
  struct Part {
    const ShapeOutline* outline;
    Vec2 offset;     // R_WH · p_HS
    Pose2 rotation;  // yaw of X_WS
    std::vector<int> candidates;  // what the part's broad phase finds along the stretch
  };
  const PlanningContext& context_;
  std::array<Part, kMaxHandParts> parts_{};
  int count_ = 0;
};

// Hand travel in [0, d] at which a part's sweep first overlaps `other` (bisection).
double firstTouch(const RoundedConvex& part, const Vec2& direction, double d,
                  const RoundedConvex& other, double tolerance) {
  double lo = 0.0;
  double hi = d;
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (overlapsDeeperThan(RoundedConvex::swept(part, mid * direction), other, tolerance)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

// How far a footprint turning by `turn` about its origin leaves the hull of its two ends: a vertex
// at distance r leaves the chord between its ends by r(1 − cos(turn/2)).
double turnBulge(const ShapeOutline& outline, double turn) {
  return outline.coreRadius() * (1.0 - std::cos(0.5 * std::min(std::abs(turn), kPi)));
}

// The largest distance between two of `poses`' positions.
double largestDistance(const Pose2* poses, int count) {
  double out = 0.0;
  for (int j = 0; j < count; ++j) {
    for (int l = 0; l < j; ++l) {
      out = std::max(out, (poses[j].translation() - poses[l].translation()).norm());
    }
  }
  return out;
}

// Footprints gathered into one hull: their core points and box, the turn between their yaws,
// and the largest distance between the poses of one group (a bound's poses at one travel).
struct FootprintSpan {
  std::vector<Vec2> points;
  Aabb bounds;
  double yaw0 = 0.0;
  double yawLo = 0.0;
  double yawHi = 0.0;
  double spread = 0.0;

  void clear() {
    points.clear();  // keeps its capacity
    bounds = Aabb{};
    yaw0 = yawLo = yawHi = spread = 0.0;
  }
  /// One group of poses (the first group's first pose sets the reference yaw).
  void add(const ShapeOutline& outline, const Pose2* poses, int count) {
    if (points.empty()) yaw0 = poses[0].yaw();
    RoundedConvex placed;
    spread = std::max(spread, largestDistance(poses, count));
    for (int j = 0; j < count; ++j) {
      const double turn = wrapAngle(poses[j].yaw() - yaw0);
      yawLo = std::min(yawLo, turn);
      yawHi = std::max(yawHi, turn);
      outline.placeInto(poses[j], placed);
      for (int v = 0; v < placed.size(); ++v) points.push_back(placed.vertex(v));
      bounds.extend(placed.bounds());
    }
  }
  /// The rounding that makes the points' hull hold every footprint and the turn between them;
  /// for a bound also its margin and spread growth.
  double radius(const ShapeOutline& outline, bool bounded) const {
    return outline.rounding() + turnBulge(outline, yawHi - yawLo) +
           (bounded ? kBoundMargin + kBoundSpreadGrowth * spread : 0.0);
  }
};

// A predicted trajectory in the world. Samples are looked up (push database) and moved to the
// world only when a check reads them, with the same numbers as transforming the whole
// trajectory and interpolating it.
class WorldTrack {
 public:
  WorldTrack(const Pose2& X_WH0, LazyPushResult result)
      : X_WH0_(X_WH0),
        result_(std::move(result)),
        world_(result_.size()),
        known_(result_.size(), 0) {}

  /// poseAtTravel() of the world trajectory.
  Pose2 at(double s) const {
    const std::size_t n = result_.size();
    if (s <= result_.travel(0)) return sample(0);
    if (s >= result_.travel(n - 1)) return sample(n - 1);
    const std::size_t upper = firstAtOrAbove(s);
    const std::size_t lower = upper - 1;
    const double span = result_.travel(upper) - result_.travel(lower);
    const double w = span > 0 ? (s - result_.travel(lower)) / span : 1.0;
    const Pose2& a = sample(lower);
    const Pose2& b = sample(upper);
    return Pose2((1 - w) * a.translation() + w * b.translation(),
                 a.yaw() + w * wrapAngle(b.yaw() - a.yaw()));
  }

  /// at(s).translation(), without the rotation.
  Vec2 positionAt(double s) const {
    const std::size_t n = result_.size();
    if (s <= result_.travel(0)) return sample(0).translation();
    if (s >= result_.travel(n - 1)) return sample(n - 1).translation();
    const std::size_t upper = firstAtOrAbove(s);
    const std::size_t lower = upper - 1;
    const double span = result_.travel(upper) - result_.travel(lower);
    const double w = span > 0 ? (s - result_.travel(lower)) / span : 1.0;
    return (1 - w) * sample(lower).translation() + w * sample(upper).translation();
  }

  bool bounded() const { return result_.bounded; }

  /// The travels a check over [a, b] must see: a, every trajectory sample strictly between, b
  /// (between two of them the prediction moves linearly, as at() interpolates).
  void travelsIn(double a, double b, std::vector<double>& out) const {
    out.clear();
    out.push_back(a);
    for (std::size_t i = firstAtOrAbove(a); i < result_.size() && result_.travel(i) < b; ++i) {
      if (result_.travel(i) > a) out.push_back(result_.travel(i));
    }
    if (b > a) out.push_back(b);
  }

  /// The first travel in [a, b] at which the centre of mass is outside `rect` (for a bounded
  /// prediction: any pose of its bound, or within the bound's margin of an edge). Checking the
  /// samples is enough: between them the centre moves on a straight line and `rect` is convex.
  std::optional<double> leaves(const WorldRect& rect, double a, double b) const {
    travelsIn(a, b, scratch_);
    for (double t : scratch_) {
      if (!result_.bounded) {
        if (!rect.contains(positionAt(t))) return t;
        continue;
      }
      std::array<Pose2, kMaxBoundPoses + 1> poses;
      const int n = posesAt(t, poses);
      const double margin = kBoundMargin + kBoundSpreadGrowth * largestDistance(poses.data(), n);
      for (int j = 0; j < n; ++j) {
        if (rect.inset(poses[static_cast<std::size_t>(j)].translation()) < margin) return t;
      }
    }
    return std::nullopt;
  }

  /// A box holding every footprint from travel a to b, for the broad phase: the centres' box
  /// grown by the outline's reach (any turn); the sweep's own box for a bounded prediction.
  Aabb reachBox(double a, double b, const ShapeOutline& outline) const {
    if (result_.bounded) {
      Sweep all;
      sweep(a, b, outline, all);
      return all.bounds;
    }
    travelsIn(a, b, scratch_);
    Aabb box;
    for (double t : scratch_) {
      const Vec2 p = positionAt(t);
      box.extend(Aabb{p, p});
    }
    const double reach = outline.coreRadius() + outline.rounding();
    box.min -= Vec2::Constant(reach);
    box.max += Vec2::Constant(reach);
    return box;
  }

  /// Every footprint from travel a to b (travelsIn(a, b); for a bounded prediction, every pose
  /// of its bounds there): their core points and the rounding that makes their hull hold the
  /// whole motion (the turn's bulge over all their yaws; for a bound, its margin and spread
  /// growth too). Cheap to box; hulled only where the box meets something.
  struct Sweep {
    FootprintSpan span;
    double radius = 0.0;
    Aabb bounds;
    RoundedConvex region() const { return RoundedConvex::hullOfPoints(span.points, radius); }
  };
  void sweep(double a, double b, const ShapeOutline& outline, Sweep& out) const {
    travelsIn(a, b, scratch_);
    sweep(scratch_.data(), static_cast<int>(scratch_.size()), outline, out);
  }
  void sweep(const double* travels, int count, const ShapeOutline& outline, Sweep& out) const {
    out.span.clear();
    std::array<Pose2, kMaxBoundPoses + 1> poses;
    for (int i = 0; i < count; ++i) out.span.add(outline, poses.data(), posesAt(travels[i], poses));
    out.radius = out.span.radius(outline, result_.bounded);
    const double grow = out.radius - outline.rounding();
    out.bounds = out.span.bounds;
    out.bounds.min -= Vec2::Constant(grow);
    out.bounds.max += Vec2::Constant(grow);
  }

  /// The footprint at travel s; for a bounded prediction, a region holding every footprint the
  /// bound allows (boundedFootprint over at(s) and the bound's poses).
  void regionAt(double s, const ShapeOutline& outline, RoundedConvex& out) const {
    if (!result_.bounded) {
      outline.placeInto(at(s), out);
      return;
    }
    std::array<Pose2, kMaxBoundPoses + 1> poses;
    const int n = posesAt(s, poses) - 1;
    boundedFootprint(outline, poses.data(), n + 1, out);
  }

 private:
  // at(t), then (for a bounded prediction) the bound's poses at t in the world; returns how many.
  int posesAt(double t, std::array<Pose2, kMaxBoundPoses + 1>& out) const {
    out[0] = at(t);
    if (!result_.bounded) return 1;
    BoundPoses bound;
    const int n = result_.boundsAt(t, bound);
    for (int j = 0; j < n; ++j)
      out[static_cast<std::size_t>(j + 1)] = X_WH0_ * bound[static_cast<std::size_t>(j)];
    return n + 1;
  }

  // The first sample with travel ≥ s (std::lower_bound's answer).
  std::size_t firstAtOrAbove(double s) const {
    std::size_t lo = 0;
    std::size_t count = result_.size();
    while (count > 0) {
      const std::size_t half = count / 2;
      if (result_.travel(lo + half) < s) {
        lo += half + 1;
        count -= half + 1;
      } else {
        count = half;
      }
    }
    return lo;
  }

  const Pose2& sample(std::size_t i) const {
    if (!known_[i]) {
      world_[i] = X_WH0_ * result_.pose(i);
      known_[i] = 1;
    }
    return world_[i];
  }

  Pose2 X_WH0_;
  LazyPushResult result_;
  mutable std::vector<Pose2> world_;
  mutable std::vector<char> known_;
  mutable std::vector<double> scratch_;  // travelsIn's answer for one check (no allocation each)
};

// The model's prediction (sample by sample where the model can), counted in the evaluation.
LazyPushResult predictPush(const PlanningContext& context, ActionOutcome& e, std::size_t object,
                           PressureDistribution pressure, const Pose2& X_H0O,
                           const PushOptions& options) {
  LazyPushResult result =
      context.pushModel().predictLazy(context.scene(), object, pressure, X_H0O, options);
  ++e.counts.predictions;
  if (result.fallbackReason != nullptr) {
    ++e.counts.fallbacks;
    ++e.counts.fallbackReasons[result.fallbackReason];
  }
  if (result.bounded) ++e.counts.bounded;
  return result;
}

// Width of a footprint at X_HO across the fingers (its extent along the hand's y).
double widthAcrossFingers(const ShapeOutline& outline, const Pose2& X_HO) {
  const RoundedConvex placed = outline.placed(X_HO);
  return placed.bounds().max.y() - placed.bounds().min.y();
}

// True if the COM at X_HO (in the hand frame where the fingers close) is held by them.
bool inGraspRegion(const GraspRegion& region, const Pose2& X_HO) {
  return X_HO.x() < region.fingertipX + kGraspRegionTolerance &&
         std::abs(X_HO.y()) < region.halfOpening;
}

// A bounded prediction is graspable at travel s where every pose of its bound is (the grasp
// region is convex).
bool boundGraspableAt(const LazyPushResult& result, const GraspRegion& region, double s) {
  BoundPoses bound;
  const int n = result.boundsAt(s, bound);
  return std::all_of(bound.begin(), bound.begin() + n, [&](const Pose2& X_H0O) {
    return inGraspRegion(region, Pose2(X_H0O.x() - s, X_H0O.y(), X_H0O.yaw()));
  });
}

struct MovingSample {
  std::size_t object;
  std::size_t sample;
  // Trajectory in the world, per pressure distribution (scene.physics.pressure order).
  std::vector<WorldTrack> trajectories;
  std::vector<bool> moved;
};

ActionOutcome reject(ActionOutcome e, const char* code, std::string sentence) {
  e.feasible = false;
  e.reasonCode = code;
  e.reason = std::move(sentence);
  return e;
}

}  // namespace

void boundedFootprint(const ShapeOutline& outline, const Pose2* poses, int count,
                      RoundedConvex& out) {
  if (count < 1 || count > kMaxBoundPoses + 1) {
    throw InvalidArgument(
        fmt::format("a bounded footprint needs 1 to {} poses, got {}", kMaxBoundPoses + 1, count));
  }
  FootprintSpan span;
  span.add(outline, poses, count);
  out = RoundedConvex::hullOfPoints(std::move(span.points), span.radius(outline, true));
}

std::vector<ParameterDecl> graspParameters() {
  return {ParameterDecl::real("max_push_distance", 0.5, 0.01, 2.0,
                              "longest push of a grasp, and longest back-up to a start pose [m]"),
          ParameterDecl::real("check_step", 5e-3, 1e-4, 0.05,
                              "ignored: predicted footprints are checked continuously along the "
                              "push [m]")
              .deprecatedBecause("predicted footprints are checked continuously along the push, "
                                 "so the value is ignored; remove it from the scene"),
          ParameterDecl::boolean("bounded_lookups", true,
                                 "where a push-database lookup is in doubt about a pose only, "
                                 "decide with a bound over the table's rows first and run the "
                                 "engine only where the bound cannot decide")};
}

GraspPolicy graspPolicyFrom(const ParameterSet& parameters, bool targetMayMove, bool othersMayMove) {
  GraspPolicy policy;
  policy.targetMayMove = targetMayMove;
  policy.othersMayMove = othersMayMove;
  policy.maxPushDistance = parameters.getDouble("max_push_distance");
  policy.boundedLookups = parameters.getBool("bounded_lookups");
  return policy;
}

std::optional<Pose2> graspStartPose(const PlanningContext& context,
                                    const ActionCandidate& candidate, double maxBackup) {
  const Scene& scene = context.scene();
  const double yaw = degToRad(candidate.approachDeg);
  const Pose2 onTarget(scene.objects[context.targetIndex()].X_WO.translation() +
                           candidate.lateralOffset * Vec2(-std::sin(yaw), std::cos(yaw)),
                       yaw);
  // advanced(onTarget, s).translation(), without building the pose.
  auto at = [&](double s) -> Vec2 { return onTarget.translation() + s * onTarget.xAxis(); };
  const double limit = maxBackup;
  const HandAtYaw hand(context, onTarget, at(0.0), at(-(limit + kBackupStep)));
  double backup = 0.0;
  while (hand.overlapsAnything(at(-backup))) {
    backup += kBackupStep;
    if (backup > limit) return std::nullopt;
  }
  if (backup > 0.0) {  // refine between the last overlapping and the first free back-up
    double lo = backup - kBackupStep;
    double hi = backup;
    for (int i = 0; i < 8; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (hand.overlapsAnything(at(-mid))) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    backup = hi;
  }
  return advanced(onTarget, -backup);
}

double boundedWidthAlongY(const ShapeOutline& outline, const Pose2* poses, int count) {
  if (count < 1 || count > kMaxBoundPoses + 1) {
    throw InvalidArgument(
        fmt::format("a bounded width needs 1 to {} poses, got {}", kMaxBoundPoses + 1, count));
  }
  double lo = 0.0;
  double hi = 0.0;
  for (int i = 1; i < count; ++i) {
    const double turn = wrapAngle(poses[i].yaw() - poses[0].yaw());
    lo = std::min(lo, turn);
    hi = std::max(hi, turn);
  }
  return outline.widthAlongYOverTurn(poses[0].yaw() + lo - kBoundYawMargin,
                                     poses[0].yaw() + hi + kBoundYawMargin);
}

namespace {

// The target where the fingers close: whether its COM lies between them, its width across them,
// and (checked only where both of those pass) whether closing the fingers holds it.
struct TargetAtClose {
  bool held = false;
  double width = 0.0;
  bool closes = true;
  std::string notHeld;  // why closing the fingers does not hold it
};

// A bounded prediction is between the fingers if every pose of its bound is (the grasp region
// is convex), is as wide as the widest its outline gets over the bound's yaws, and is held if it
// is held at every pose of its bound.
TargetAtClose targetAtClose(const PlanningContext& context, PressureDistribution pressure,
                            const LazyPushResult& result, const GraspRegion& graspRegion,
                            double fitWidth) {
  const Scene& scene = context.scene();
  const SceneObject& target = scene.objects[context.targetIndex()];
  const ShapeOutline& outline = context.objectOutline(context.targetIndex());
  const Vec2 closeTravel(result.finalTravel(), 0.0);
  std::array<Pose2, kMaxBoundPoses + 1> X_HO;  // in the hand frame where they close
  X_HO[0] = result.pose(result.size() - 1);
  int count = 1;
  if (result.bounded) {
    BoundPoses bound;
    const int n = result.boundsAt(result.finalTravel(), bound);
    for (int i = 0; i < n; ++i) {
      // The bound names the blend itself too (PushQuery::boundsAt): once is enough, since each
      // pose may cost a closing push.
      const Pose2& pose = bound[static_cast<std::size_t>(i)];
      if (pose.translation() == X_HO[0].translation() && pose.yaw() == X_HO[0].yaw()) continue;
      X_HO[static_cast<std::size_t>(count++)] = pose;
    }
  }
  for (int i = 0; i < count; ++i) {
    Pose2& pose = X_HO[static_cast<std::size_t>(i)];
    pose = Pose2(pose.translation() - closeTravel, pose.yaw());
  }
  TargetAtClose at;
  at.held = std::all_of(X_HO.begin(), X_HO.begin() + count,
                        [&](const Pose2& pose) { return inGraspRegion(graspRegion, pose); });
  at.width = result.bounded ? boundedWidthAlongY(outline, X_HO.data(), count)
                            : widthAcrossFingers(outline, X_HO[0]);
  if (!at.held || at.width > fitWidth) return at;
  const double c = limitSurfaceRadius(target.shape, pressure);
  const double mu = scene.frictionFor(target);
  for (int i = 0; i < count && at.closes; ++i) {
    const FingerClosing closing =
        closeFingersOn(scene.hand, target.shape, c, mu, X_HO[static_cast<std::size_t>(i)]);
    at.closes = closing.held;
    at.notHeld = closing.why;
  }
  return at;
}

// A footprint meeting something along the push (step 4c): mover m under pressure p meets an
// obstacle or a standing object (`other`), or mover n under pressure q.
struct SweepHit {
  std::size_t m = 0;
  std::size_t p = 0;
  std::optional<std::pair<std::size_t, std::size_t>> mover;  // (n, q)
  std::string other;
  double travel = 0.0;
  bool offSupport = false;  // instead: mover m's centre of mass leaves the support
};

// How the lookups of one pass of evaluateFrom answer.
struct PassLookups {
  bool bounded = false;  // lookups in doubt about a pose may answer with a bound
  /// The target's graspable travels, which set d, are the engine's wherever a lookup doubts
  /// them (the second pass); the other predictions may still be bounded.
  bool exactTravels = false;
  /// The first pass's target predictions up to where they become graspable that the engine
  /// answered (sample k, pressure p at k·P + p; sized on first use), for the second pass to
  /// reuse: a lookup is cheaper made again than kept.
  std::vector<std::optional<LazyPushResult>>* travels = nullptr;
};

// Steps 2 to 5 from the start pose e.action.X_WH_start (step 1). With lookups.bounded, lookups in
// doubt about a pose answer with a bound; where a check fails on a bounded prediction, that
// prediction is made again without one (the engine answers) and the check repeated. A target made
// again may fail where the fingers close only because d came from bounds: then `redo` is set, and
// the caller evaluates again with lookups.exactTravels (so the verdict is the one the engine's d
// gives).
ActionOutcome evaluateFrom(const PlanningContext& context, ActionOutcome e,
                           const GraspPolicy& policy, const GraspRegion& graspRegion,
                           const PassLookups& lookups, bool& redo) {
  redo = false;
  const bool bounded = lookups.bounded;
  bool dFromBounds = false;  // d, the longest graspable travel, came from a bound alone
  const Scene& scene = context.scene();
  const auto& pressures = scene.physics.pressure;
  const std::size_t targetIndex = context.targetIndex();
  const SceneObject& target = scene.objects[targetIndex];
  const Pose2 X_WH0 = e.action.X_WH_start;
  const Pose2 X_H0W = X_WH0.inverse();
  auto exactly = [](PushOptions options) {
    options.allowBounded = false;
    return options;
  };

  // Step 2: the push distance at which the target is graspable, for every sample and pressure.
  std::vector<MovingSample> moving;  // the target's samples first, when it may move
  double d = 0.0;
  const double maxPush = policy.maxPushDistance;
  // The target must fit between the open fingers where they close, and be held by them.
  const double fitWidth = scene.hand.gripper()->opening - kClosingFitMargin;
  PushOptions toD;  // set once d is known
  auto closeOn = [&](LazyPushResult& result, std::size_t k, std::size_t p,
                     bool refined) -> std::optional<ActionOutcome> {
    auto fails = [&](const TargetAtClose& a) { return !a.held || a.width > fitWidth || !a.closes; };
    TargetAtClose at = targetAtClose(context, pressures[p], result, graspRegion, fitWidth);
    if (result.bounded && fails(at)) {
      result = predictPush(context, e, targetIndex, pressures[p],
                           X_H0W * context.samplesOf(targetIndex)[k], exactly(toD));
      ++e.counts.refined;
      refined = true;
      at = targetAtClose(context, pressures[p], result, graspRegion, fitWidth);
    }
    if (refined && fails(at) && dFromBounds) {
      redo = true;
      return e;
    }
    e.action.pushDistance = d;  // where the fingers would have closed
    if (!at.held) {
      return reject(std::move(e), reason::kTargetNotGraspable,
                    fmt::format("target '{}' leaves the grasp region again before the fingers "
                                "close at {:.3f} m (pressure {}{})",
                                target.name, d, toString(pressures[p]), sampleSuffix(k)));
    }
    if (at.width > fitWidth) {
      return reject(std::move(e), reason::kTargetTooWide,
                    fmt::format("target '{}' is {:.3f} m across the fingers where they close, more "
                                "than the {:.3f} m opening less a {:.0f} mm margin (pressure {}{})",
                                target.name, at.width, scene.hand.gripper()->opening,
                                kClosingFitMargin * 1e3, toString(pressures[p]), sampleSuffix(k)));
    }
    if (!at.closes) {
      return reject(
          std::move(e), reason::kTargetNotHeld,
          fmt::format("target '{}' is not held when the fingers close at {:.3f} m: {} "
                      "(pressure {}{})",
                      target.name, d, at.notHeld, toString(pressures[p]), sampleSuffix(k)));
    }
    return std::nullopt;
  };
  if (policy.targetMayMove) {
    // First where each sample becomes graspable under each pressure distribution (a push that
    // stops there is short and cheap); then the target's trajectory up to the longest of them.
    PushOptions untilGraspable;
    untilGraspable.distance = maxPush;
    untilGraspable.stopWhenGraspable = true;
    untilGraspable.allowBounded = bounded && !lookups.exactTravels;
    std::vector<LazyPushResult> firstPass;
    for (std::size_t k = 0; k < context.samplesOf(targetIndex).size(); ++k) {
      const Pose2 X_H0O = X_H0W * context.samplesOf(targetIndex)[k];
      for (std::size_t p = 0; p < pressures.size(); ++p) {
        const PressureDistribution pressure = pressures[p];
        const std::size_t slot = k * pressures.size() + p;
        auto& travels = *lookups.travels;
        LazyPushResult result =
            lookups.exactTravels && slot < travels.size() && travels[slot]
                ? *travels[slot]
                : predictPush(context, e, targetIndex, pressure, X_H0O, untilGraspable);
        std::optional<double> graspable = result.graspableTravel;
        if (result.bounded && graspable) {
          if (!boundGraspableAt(result, graspRegion, *graspable)) {
            result = predictPush(context, e, targetIndex, pressure, X_H0O, exactly(untilGraspable));
            ++e.counts.refined;
            graspable = result.graspableTravel;
          }
        }
        if (!lookups.exactTravels && !result.bounded && result.fallbackReason != nullptr) {
          travels.resize(context.samplesOf(targetIndex).size() * pressures.size());
          travels[slot] = result;
        }
        if (!graspable) {
          return reject(std::move(e), reason::kTargetNotGraspable,
                        fmt::format("target '{}' does not become graspable within {:.2f} m "
                                    "(pressure {}{})",
                                    target.name, maxPush, toString(pressure), sampleSuffix(k)));
        }
        // A bound's travel is where the last of its rows becomes graspable, so the engine's is
        // no later: d is the engine's unless a bound alone sets it.
        if (*graspable > d) {
          dFromBounds = result.bounded;
        } else if (*graspable == d) {
          dFromBounds = dFromBounds && result.bounded;
        }
        d = std::max(d, *graspable);
        firstPass.push_back(std::move(result));
      }
    }
    toD.distance = std::max(d, 1e-6);
    toD.allowBounded = bounded;
    for (std::size_t k = 0; k < context.samplesOf(targetIndex).size(); ++k) {
      MovingSample m{targetIndex, k, {}, {}};
      for (std::size_t p = 0; p < pressures.size(); ++p) {
        LazyPushResult& result = firstPass[k * pressures.size() + p];
        // Graspable once is not enough: pushed on to d (for another sample or pressure) the
        // target may slide or turn out past the fingertips again; the fingers close at d. The
        // predictions that set d are checked too: a lookup's graspable travel is where its own
        // pose is graspable, so they pass unless the model is inconsistent.
        if (result.finalTravel() < d) {
          result = predictPush(context, e, targetIndex, pressures[p],
                               X_H0W * context.samplesOf(targetIndex)[k], toD);
        }
        if (auto rejected = closeOn(result, k, p, false)) return *rejected;
        m.moved.push_back(result.moved);
        m.trajectories.emplace_back(X_WH0, std::move(result));
      }
      moving.push_back(std::move(m));
    }
  } else {
    for (const auto& sample : context.samplesOf(targetIndex)) {
      const Vec2 com_H = X_H0W * sample.translation();
      if (std::abs(com_H.y()) >= graspRegion.halfOpening) {
        return reject(std::move(e), reason::kTargetNotGraspable,
                      fmt::format("target '{}' is not between the fingers ({:.3f} m off the hand's "
                                  "axis, the opening allows {:.3f} m)",
                                  target.name, std::abs(com_H.y()), graspRegion.halfOpening));
      }
      d = std::max(d, com_H.x() - graspRegion.fingertipX + kPredictionOverlapTolerance);
    }

    d = std::max(d, 0.0);
  }
  e.action.pushDistance = d;
  const Vec2 direction = X_WH0.xAxis();
  const Vec2 sweep = d * direction;
  // Steps 3 and 4a: what the hand sweeps through on its way.
  Regions parts;
  const int partCount = handRegions(context, X_WH0, parts);
  std::vector<int> ids;
  std::vector<std::pair<std::size_t, std::size_t>> touched;  // (object, sample), not the target
  for (int p = 0; p < partCount; ++p) {
    const RoundedConvex swept = RoundedConvex::swept(parts[static_cast<std::size_t>(p)], sweep);
    context.staticGrid().query(swept.bounds(), ids);
    for (int id : ids) {
      if (id < context.obstacleCount()) {
        const auto& obstacle = context.obstacleRegion(static_cast<std::size_t>(id));
        if (overlapsDeeperThan(swept, obstacle, kContactTolerance)) {
          const double at = firstTouch(parts[static_cast<std::size_t>(p)], direction, d, obstacle,
                                       kContactTolerance);
          return reject(std::move(e), reason::kHandHitsObstacle,
                        fmt::format("hand hits '{}' after {:.3f} m", scene.obstacles[static_cast<std::size_t>(id)].name, at));
        }
        continue;
      }
      const auto ref = context.sampleOfId(id);
      const auto& other = context.objectRegion(ref.object, ref.sample);
      if (!overlapsDeeperThan(swept, other, kContactTolerance)) continue;
      if (ref.object == targetIndex) {
        if (!policy.targetMayMove) {
          const double at = firstTouch(parts[static_cast<std::size_t>(p)], direction, d, other, kContactTolerance);
          return reject(std::move(e), reason::kTargetMoves,
                        fmt::format("hand touches the target '{}' after {:.3f} m{}", target.name,
                                    at, sampleSuffix(ref.sample)));
        }
        continue;
      }
      if (!policy.othersMayMove) {
        const double at = firstTouch(parts[static_cast<std::size_t>(p)], direction, d, other, kContactTolerance);
        return reject(std::move(e), reason::kTouchesOtherObject,
                      fmt::format("hand touches '{}' after {:.3f} m{}", scene.objects[ref.object].name,
                                  at, sampleSuffix(ref.sample)));
      }
      touched.emplace_back(ref.object, ref.sample);
    }
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());

  // Step 4b: predict every touched object from its trajectories.
  PushOptions options;
  options.distance = std::max(d, 1e-6);
  options.allowBounded = bounded;
  for (const auto& [object, sample] : touched) {
    MovingSample m{object, sample, {}, {}};
    for (auto pressure : pressures) {
      LazyPushResult result = predictPush(context, e, object, pressure,
                                          X_H0W * context.samplesOf(object)[sample], options);
      m.moved.push_back(result.moved);
      m.trajectories.emplace_back(X_WH0, std::move(result));
    }
    moving.push_back(std::move(m));
  }

  // Step 4c: no predicted footprint may meet another object or an obstacle along the push.
  // Each object's pressure distribution is its own unknown: a mover is checked against what
  // stands still under each of its distributions, and two movers under every combination of
  // theirs (P² per pair of moving samples and step; a bounding-box test first makes the pairs
  // that stay apart cost one comparison each).
  auto isMoving = [&](std::size_t object, std::size_t sample) {
    return std::any_of(moving.begin(), moving.end(), [&](const MovingSample& m) {
      return m.object == object && m.sample == sample;
    });
  };
  const std::size_t pressureCount = pressures.size();
  const double step = policy.trajectoryStep;
  const int steps = static_cast<int>(std::ceil(d / step - 1e-9));
  // Pairs of moving samples that overlap before the push are inconsistent hypotheses, not a
  // prediction.
  std::vector<char> pairChecked(moving.size() * moving.size(), 0);
  for (std::size_t m = 0; m < moving.size(); ++m) {
    for (std::size_t n = m + 1; n < moving.size(); ++n) {
      pairChecked[m * moving.size() + n] =
          moving[n].object != moving[m].object &&
          !overlapsDeeperThan(context.objectRegion(moving[m].object, moving[m].sample),
                              context.objectRegion(moving[n].object, moving[n].sample),
                              kPredictionOverlapTolerance);
    }
  }
  // Continuous checks: each stretch of `step` is checked with the region its footprints sweep
  // (WorldTrack::sweep; boxed first, hulled only where the box meets something), and where that
  // region meets something, segment by segment between trajectory samples (where the prediction
  // moves linearly), so nothing slips between two checks.
  using Sweep = WorldTrack::Sweep;
  auto segmentHit = [&](const WorldTrack& track, const ShapeOutline& outline, double a, double b,
                        const RoundedConvex& other) -> std::optional<double> {
    std::vector<double> travels;
    track.travelsIn(a, b, travels);
    Sweep segment;
    for (std::size_t i = 0; i + 1 < travels.size(); ++i) {
      track.sweep(&travels[i], 2, outline, segment);
      if (segment.bounds.overlaps(other.bounds()) &&
          overlapsDeeperThan(segment.region(), other, kPredictionOverlapTolerance)) {
        return travels[i + 1];
      }
    }
    return std::nullopt;
  };
  auto pairSegmentHit = [&](const WorldTrack& one, const ShapeOutline& oneOutline,
                            const WorldTrack& two, const ShapeOutline& twoOutline, double a,
                            double b) -> std::optional<double> {
    std::vector<double> travels;
    std::vector<double> more;
    one.travelsIn(a, b, travels);
    two.travelsIn(a, b, more);
    travels.insert(travels.end(), more.begin(), more.end());
    std::sort(travels.begin(), travels.end());
    travels.erase(std::unique(travels.begin(), travels.end()), travels.end());
    Sweep first;
    Sweep second;
    for (std::size_t i = 0; i + 1 < travels.size(); ++i) {
      one.sweep(&travels[i], 2, oneOutline, first);
      two.sweep(&travels[i], 2, twoOutline, second);
      if (first.bounds.overlaps(second.bounds) &&
          overlapsDeeperThan(first.region(), second.region(), kPredictionOverlapTolerance)) {
        return travels[i + 1];
      }
    }
    return std::nullopt;
  };
  // Per mover and pressure [m · P + p], for one stretch: the broad-phase box, and the sweep and
  // its hull, made only where the box meets something.
  std::vector<Aabb> boxes(moving.size() * pressureCount);
  std::vector<Sweep> sweeps(boxes.size());
  std::vector<char> swept(boxes.size(), 0);
  std::vector<std::optional<RoundedConvex>> hulls(boxes.size());
  double from = 0.0;
  double s = 0.0;
  auto hullOf = [&](std::size_t i) -> const RoundedConvex& {
    if (!hulls[i]) {
      if (!swept[i]) {
        const MovingSample& mover = moving[i / pressureCount];
        mover.trajectories[i % pressureCount].sweep(from, s, context.objectOutline(mover.object),
                                                    sweeps[i]);
        swept[i] = 1;
      }
      hulls[i] = sweeps[i].region();
    }
    return *hulls[i];
  };
  auto firstHit = [&]() -> std::optional<SweepHit> {
    for (int k = 1; k <= steps; ++k) {
      from = std::min(d, (k - 1) * step);
      s = std::min(d, k * step);
      for (std::size_t m = 0; m < moving.size(); ++m) {
        for (std::size_t p = 0; p < pressureCount; ++p) {
          const std::size_t i = m * pressureCount + p;
          boxes[i] =
              moving[m].trajectories[p].reachBox(from, s, context.objectOutline(moving[m].object));
          swept[i] = 0;
          hulls[i].reset();
        }
      }
      for (std::size_t m = 0; m < moving.size(); ++m) {
        const auto& mover = moving[m];
        const ShapeOutline& outline = context.objectOutline(mover.object);
        for (std::size_t p = 0; p < pressureCount; ++p) {
          if (!mover.moved[p]) continue;
          if (scene.support.extent) {
            if (auto at = mover.trajectories[p].leaves(*scene.support.extent, from, s)) {
              return SweepHit{m, p, std::nullopt, {}, *at, true};
            }
          }
          const std::size_t i = m * pressureCount + p;
          context.staticGrid().query(boxes[i], ids);
          for (int id : ids) {
            if (id < context.obstacleCount()) {
              const RoundedConvex& obstacle = context.obstacleRegion(static_cast<std::size_t>(id));
              if (overlapsDeeperThan(hullOf(i), obstacle, kPredictionOverlapTolerance)) {
                if (auto at = segmentHit(mover.trajectories[p], outline, from, s, obstacle)) {
                  return SweepHit{m, p, std::nullopt,
                                  scene.obstacles[static_cast<std::size_t>(id)].name, *at};
                }
              }
              continue;
            }
            const auto ref = context.sampleOfId(id);
            if (ref.object == mover.object || isMoving(ref.object, ref.sample)) continue;
            const auto& other = context.objectRegion(ref.object, ref.sample);
            if (overlapsDeeperThan(context.objectRegion(mover.object, mover.sample), other,
                                   kPredictionOverlapTolerance)) {
              continue;
            }
            if (overlapsDeeperThan(hullOf(i), other, kPredictionOverlapTolerance)) {
              if (auto at = segmentHit(mover.trajectories[p], outline, from, s, other)) {
                return SweepHit{m, p, std::nullopt, scene.objects[ref.object].name, *at};
              }
            }
          }
        }
        for (std::size_t n = m + 1; n < moving.size(); ++n) {
          if (!pairChecked[m * moving.size() + n]) continue;
          for (std::size_t p = 0; p < pressureCount; ++p) {
            for (std::size_t q = 0; q < pressureCount; ++q) {
              if (!mover.moved[p] && !moving[n].moved[q]) continue;
              const std::size_t a = m * pressureCount + p;
              const std::size_t b = n * pressureCount + q;
              if (!boxes[a].overlaps(boxes[b]) ||
                  !overlapsDeeperThan(hullOf(a), hullOf(b), kPredictionOverlapTolerance)) {
                continue;
              }
              if (auto at =
                      pairSegmentHit(mover.trajectories[p], outline, moving[n].trajectories[q],
                                     context.objectOutline(moving[n].object), from, s)) {
                return SweepHit{m, p, std::make_pair(n, q), {}, *at};
              }
            }
          }
        }
      }
    }
    return std::nullopt;
  };
  // A bounded prediction that meets something is made again without a bound; a target made
  // again is checked where the fingers close again.
  auto refine = [&](std::size_t m, std::size_t p) -> std::optional<ActionOutcome> {
    MovingSample& mover = moving[m];
    if (!mover.trajectories[p].bounded()) return std::nullopt;
    const Pose2 X_H0O = X_H0W * context.samplesOf(mover.object)[mover.sample];
    LazyPushResult result =
        predictPush(context, e, mover.object, pressures[p], X_H0O, exactly(options));
    ++e.counts.refined;
    if (mover.object == targetIndex) {
      if (auto rejected = closeOn(result, mover.sample, p, true)) return rejected;
    }
    mover.moved[p] = result.moved;
    mover.trajectories[p] = WorldTrack(X_WH0, std::move(result));
    return std::nullopt;
  };
  while (const auto hit = firstHit()) {
    const MovingSample& mover = moving[hit->m];
    const bool moverBounded = mover.trajectories[hit->p].bounded();
    const bool otherBounded =
        hit->mover && moving[hit->mover->first].trajectories[hit->mover->second].bounded();
    if (moverBounded || otherBounded) {
      if (auto rejected = refine(hit->m, hit->p)) return *rejected;
      if (hit->mover) {
        if (auto rejected = refine(hit->mover->first, hit->mover->second)) return *rejected;
      }
      continue;
    }
    const std::string& name = scene.objects[mover.object].name;
    if (hit->offSupport) {
      return reject(
          std::move(e), reason::kPushedOffSupport,
          fmt::format("pushed object '{}' is pushed over the support's edge after "
                      "{:.3f} m (pressure {}{})",
                      name, hit->travel, toString(pressures[hit->p]), sampleSuffix(mover.sample)));
    }
    if (!hit->mover) {
      return reject(std::move(e), reason::kPushedObjectCollides,
                    fmt::format("pushed object '{}' hits '{}' after {:.3f} m (pressure {}{})", name,
                                hit->other, hit->travel, toString(pressures[hit->p]),
                                sampleSuffix(mover.sample)));
    }
    // Name the one that moved first (the mover, when both did).
    const auto [n, q] = *hit->mover;
    const std::size_t p = hit->p;
    const bool aMoved = mover.moved[p];
    const auto& first = aMoved ? mover : moving[n];
    const std::string pressureText =
        pressureCount == 1 || p == q
            ? std::string(toString(pressures[aMoved ? p : q]))
            : fmt::format("{} for '{}', {} for '{}'", toString(pressures[p]), name,
                          toString(pressures[q]), scene.objects[moving[n].object].name);
    return reject(std::move(e), reason::kPushedObjectCollides,
                  fmt::format("pushed object '{}' hits '{}' after {:.3f} m (pressure {}{})",
                              scene.objects[first.object].name,
                              scene.objects[(aMoved ? moving[n] : mover).object].name, hit->travel,
                              pressureText, sampleSuffix(first.sample)));
  }

  // A target that stands still must fit between the fingers where it stands (checked after the
  // sweep: a target the fingers run into is `target_moves`).
  if (!policy.targetMayMove) {
    for (std::size_t k = 0; k < context.samplesOf(targetIndex).size(); ++k) {
      const Pose2 X_HO = X_H0W * context.samplesOf(targetIndex)[k];
      const double width = widthAcrossFingers(context.objectOutline(targetIndex), X_HO);
      if (width > fitWidth) {
        return reject(
            std::move(e), reason::kTargetTooWide,
            fmt::format("target '{}' is {:.3f} m across the fingers where they close, "
                        "more than the {:.3f} m opening less a {:.0f} mm margin "
                        "(pressure {}{})",
                        target.name, width, scene.hand.gripper()->opening, kClosingFitMargin * 1e3,
                        toString(pressures.front()), sampleSuffix(k)));
      }
      for (const auto pressure : pressures) {
        const FingerClosing closing =
            closeFingersOn(scene.hand, target.shape, limitSurfaceRadius(target.shape, pressure),
                           scene.frictionFor(target), Pose2(X_HO.x() - d, X_HO.y(), X_HO.yaw()));
        if (!closing.held) {
          return reject(std::move(e), reason::kTargetNotHeld,
                        fmt::format("target '{}' is not held when the fingers close: {} "
                                    "(pressure {}{})",
                                    target.name, closing.why, toString(pressure), sampleSuffix(k)));
        }
      }
    }
  }

  // Step 4d: nothing but the target may end between the fingers, where they close.
  const Pose2 X_WH1 = advanced(X_WH0, d);
  const auto* g = scene.hand.gripper();
  const RoundedConvex closing = RoundedConvex::fromShape(
      Box(Vec2(g->fingerLength, g->opening)), X_WH1 * Pose2(0.5 * g->fingerLength, 0.0, 0.0));
  context.staticGrid().query(closing.bounds(), ids);
  for (int id : ids) {
    if (id >= context.obstacleCount()) continue;
    if (overlapsDeeperThan(context.obstacleRegion(static_cast<std::size_t>(id)), closing,
                           kPredictionOverlapTolerance)) {
      return reject(std::move(e), reason::kHandBlocked,
                    fmt::format("'{}' stands between the fingers where they close",
                                scene.obstacles[static_cast<std::size_t>(id)].name));
    }
  }
  RoundedConvex movedRegion;  // reused: a region is 1 kB
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (i == targetIndex) continue;
    for (std::size_t k = 0; k < context.samplesOf(i).size(); ++k) {
      for (std::size_t p = 0; p < pressures.size(); ++p) {
        auto mover = std::find_if(moving.begin(), moving.end(), [&](const MovingSample& m) {
          return m.object == i && m.sample == k;
        });
        auto endsBetween = [&]() {
          if (mover == moving.end()) {
            return overlapsDeeperThan(context.objectRegion(i, k), closing,
                                      kPredictionOverlapTolerance);
          }
          mover->trajectories[p].regionAt(d, context.objectOutline(i), movedRegion);
          return overlapsDeeperThan(movedRegion, closing, kPredictionOverlapTolerance);
        };
        bool between = endsBetween();
        if (between && mover != moving.end() && mover->trajectories[p].bounded()) {
          if (auto rejected = refine(static_cast<std::size_t>(mover - moving.begin()), p)) {
            return *rejected;
          }
          between = endsBetween();
        }
        if (between) {
          return reject(std::move(e), reason::kHandBlocked,
                        fmt::format("'{}' ends between the fingers with the target (pressure {}{})",
                                    scene.objects[i].name, toString(pressures[p]), sampleSuffix(k)));
        }
      }
    }
  }

  // Step 5: feasible. Report the nominal predictions.
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const MovingSample* m = nullptr;
    for (const auto& candidateSample : moving) {
      if (candidateSample.object == i && candidateSample.sample == 0) m = &candidateSample;
    }
    for (std::size_t p = 0; p < pressures.size(); ++p) {
      ObjectOutcome outcome;
      outcome.name = scene.objects[i].name;
      outcome.pressure = pressures[p];
      outcome.initial = scene.objects[i].X_WO;
      outcome.final = m ? m->trajectories[p].at(d) : outcome.initial;
      outcome.moved = m != nullptr && ((outcome.final.translation() - outcome.initial.translation()).norm() > 1e-9 ||
                                       std::abs(wrapAngle(outcome.final.yaw() - outcome.initial.yaw())) > 1e-9);
      if (outcome.moved) {
        for (int k = 0; k <= steps; ++k) {
          outcome.path.push_back(m->trajectories[p].at(std::min(d, k * step)));
        }
      }
      e.action.predicted.push_back(std::move(outcome));
    }
  }
  e.feasible = true;
  return e;
}

}  // namespace

ActionOutcome evaluateGrasp(const PlanningContext& context, const ActionCandidate& candidate,
                            const GraspPolicy& policy, const TerminationCondition& stop) {
  ActionOutcome e;
  e.action.candidate = candidate;
  auto budgetExhausted = [&] {
    return reject(std::move(e), reason::kBudgetExhausted,
                  "the evaluation was stopped: the planning budget ran out");
  };
  if (stop()) return budgetExhausted();
  // Step 1: the start pose.
  const auto start = graspStartPose(context, candidate, policy.maxPushDistance);
  if (!start) {
    return reject(std::move(e), reason::kNoStartPose,
                  fmt::format("no collision-free start pose within {:.2f} m of the target",
                              policy.maxPushDistance));
  }
  e.action.X_WH_start = *start;
  const auto region = graspRegionOf(context.scene().hand);
  if (!region) {
    return reject(std::move(e), reason::kTargetNotGraspable, "the hand is not a gripper");
  }
  bool redo = false;
  std::vector<std::optional<LazyPushResult>> travels;  // no allocation unless the engine answers
  PassLookups lookups{policy.boundedLookups, false, &travels};
  ActionOutcome first = evaluateFrom(context, e, policy, *region, lookups, redo);
  if (!redo) return first;
  if (stop()) return budgetExhausted();
  lookups.exactTravels = true;
  ActionOutcome exact = evaluateFrom(context, std::move(e), policy, *region, lookups, redo);
  exact.counts += first.counts;
  return exact;
}

}  // namespace clutterplan
