#pragma once
// Predicted trajectories in the world, for the grasp evaluator's continuous checks: footprints
// gathered into swept hulls, and a trajectory whose samples are moved to the world only when a
// check reads them. Private to the planning layer.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"

namespace clutterplan::detail {

// How far a footprint turning by `turn` about its origin leaves the hull of its two ends: a vertex
// at distance r leaves the chord between its ends by r(1 − cos(turn/2)).
inline double turnBulge(const ShapeOutline& outline, double turn) {
  return outline.coreRadius() * (1.0 - std::cos(0.5 * std::min(std::abs(turn), kPi)));
}

// The largest distance between two of `poses`' positions.
inline double largestDistance(const Pose2* poses, int count) {
  double out = 0.0;
  for (int j = 0; j < count; ++j) {
    for (int l = 0; l < j; ++l) {
      out = std::max(out, (poses[j].translation() - poses[l].translation()).norm());
    }
  }
  return out;
}

// A region's extent along the two diagonals, (x + y)/√2 and (x − y)/√2. With the region's box it
// makes an eight-sided bound: two sweeps are compared with it before their hulls are made and
// compared (boxes of footprints that turn are loose; most pairs whose boxes meet are apart here).
struct DiagonalSpan {
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = Vec2::Constant(-std::numeric_limits<double>::infinity());

  /// The span of `points` grown by `radius`.
  static DiagonalSpan of(const std::vector<Vec2>& points, double radius) {
    DiagonalSpan out;
    for (const Vec2& p : points) out.add(p);
    out.grow(radius);
    return out;
  }
  /// The span of a region (its core's vertices grown by its rounding).
  static DiagonalSpan of(const RoundedConvex& region) {
    DiagonalSpan out;
    for (int v = 0; v < region.size(); ++v) out.add(region.vertex(v));
    out.grow(region.radius());
    return out;
  }
  void extend(const DiagonalSpan& o) {
    lo = lo.cwiseMin(o.lo);
    hi = hi.cwiseMax(o.hi);
  }
  bool overlaps(const DiagonalSpan& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
  /// The span of the region grown by `radius` all round.
  void grow(double radius) {
    lo -= Vec2::Constant(radius);
    hi += Vec2::Constant(radius);
  }

 private:
  void add(const Vec2& p) {
    constexpr double k = 0.70710678118654752440;  // 1/√2
    const Vec2 d(k * (p.x() + p.y()), k * (p.x() - p.y()));
    lo = lo.cwiseMin(d);
    hi = hi.cwiseMax(d);
  }
};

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
        world_(new std::byte[result_.size() * sizeof(Pose2)]),
        known_(result_.size(), 0) {}

  /// poseAtTravel() of the world trajectory. The last answer is kept: consecutive sweeps share
  /// the travel where one ends and the next begins.
  Pose2 at(double s) const {
    if (lastAt_ && *lastAt_ == s) return lastPose_;
    lastPose_ = interpolatedAt(s);
    lastAt_ = s;
    return lastPose_;
  }

  /// at(s).translation(), without the rotation.
  Vec2 positionAt(double s) const {
    const std::size_t n = result_.size();
    if (s <= result_.travel(0)) return sample(0).translation();
    if (s >= result_.travel(n - 1)) return sample(n - 1).translation();
    const std::size_t upper = firstAtOrAbove(s);
    if (result_.travel(upper) == s) return sample(upper).translation();
    const std::size_t lower = upper - 1;
    const double span = result_.travel(upper) - result_.travel(lower);
    const double w = (s - result_.travel(lower)) / span;
    return (1 - w) * sample(lower).translation() + w * sample(upper).translation();
  }

  bool bounded() const { return result_.bounded; }

  /// The travels a check over [a, b] must see: a, every trajectory sample strictly between, b
  /// (between two of them the prediction moves linearly, as at() interpolates), and `breaks`
  /// strictly between (ascending; a check over a run of stretches sees their ends too, so that
  /// its region holds each of theirs), in order.
  void travelsIn(double a, double b, std::vector<double>& out,
                 std::span<const double> breaks = {}) const {
    out.clear();
    out.push_back(a);
    for (std::size_t i = firstAtOrAbove(a); i < result_.size() && result_.travel(i) < b; ++i) {
      if (result_.travel(i) > a) out.push_back(result_.travel(i));
    }
    if (b > a) out.push_back(b);
    for (double t : breaks) {
      if (!(t > a && t < b)) continue;
      const auto at = std::lower_bound(out.begin(), out.end(), t);
      if (*at != t) out.insert(at, t);  // at is before b's entry: t < b
    }
  }

  /// The first travel in [a, b] at which the centre of mass is outside `rect` (for a bounded
  /// prediction: any pose of its bound, or within the bound's margin of an edge). Checking the
  /// samples is enough: between them the centre moves on a straight line and `rect` is convex.
  std::optional<double> leaves(const WorldRect& rect, double a, double b,
                               std::span<const double> breaks = {}) const {
    travelsIn(a, b, scratch_, breaks);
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

  struct Sweep;
  /// A box holding every footprint from travel a to b, for the broad phase: the centres' box
  /// grown by the outline's reach (any turn). For a bounded prediction it is the box of its
  /// sweep, which `made` then holds (returns true), so the caller need not make it again. With
  /// `breaks` (ascending, strictly inside), the sweep of a bounded prediction sees them too;
  /// the box of a longer stretch holds those of the stretches in it either way.
  bool reachBox(double a, double b, const ShapeOutline& outline, Aabb& box, Sweep& made,
                std::span<const double> breaks = {}) const {
    if (result_.bounded) {
      sweep(a, b, outline, made, breaks);
      box = made.bounds;
      return true;
    }
    if (!samplesBox(a, b, box)) {
      travelsIn(a, b, scratch_, breaks);
      box = Aabb{};
      for (double t : scratch_) {
        const Vec2 p = positionAt(t);
        box.extend(Aabb{p, p});
      }
    }
    const double reach = outline.coreRadius() + outline.rounding();
    box.min -= Vec2::Constant(reach);
    box.max += Vec2::Constant(reach);
    return false;
  }

  /// Every footprint from travel a to b (travelsIn(a, b); for a bounded prediction, every pose
  /// of its bounds there): their core points and the rounding that makes their hull hold the
  /// whole motion (the turn's bulge over all their yaws; for a bound, its margin and spread
  /// growth too). Cheap to box; hulled only where the box meets something.
  struct Sweep {
    FootprintSpan span;
    double radius = 0.0;
    Aabb bounds;
    DiagonalSpan diagonals;  ///< of the hull of span.points grown by radius
    RoundedConvex region() const {
      return RoundedConvex::hullOfPoints(std::span<const Vec2>(span.points), radius);
    }
    /// The same region grown by `c` all round (its box and diagonals too).
    void grow(double c) {
      radius += c;
      bounds.min -= Vec2::Constant(c);
      bounds.max += Vec2::Constant(c);
      diagonals.grow(c);
    }
  };
  void sweep(double a, double b, const ShapeOutline& outline, Sweep& out,
             std::span<const double> breaks = {}) const {
    travelsIn(a, b, scratch_, breaks);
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
    out.diagonals = DiagonalSpan::of(out.span.points, out.radius);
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
  // The bound's first pose is the prediction itself: at a sample's travel, that sample's (at(t)
  // is), elsewhere the source's pose at t besides the interpolation.
  // A sample's bound poses are kept: the sweeps of neighbouring stretches and the segment
  // checks read the same samples again.
  int posesAt(double t, std::array<Pose2, kMaxBoundPoses + 1>& out) const {
    out[0] = at(t);
    if (!result_.bounded) return 1;
    const std::size_t i = firstAtOrAbove(t);
    if (i < result_.size() && result_.travel(i) == t) {
      if (keptBounds_.empty()) keptBounds_.resize(result_.size());
      KeptBound& kept = keptBounds_[i];
      if (kept.first < 0) {
        std::array<Pose2, kMaxBoundPoses> poses;
        kept.count = worldBoundsAt(t, false, poses.data());
        kept.first = static_cast<std::int32_t>(keptPoses_.size());
        keptPoses_.insert(keptPoses_.end(), poses.begin(), poses.begin() + kept.count);
      }
      std::copy_n(keptPoses_.begin() + kept.first, kept.count, out.begin() + 1);
      return 1 + kept.count;
    }
    // Between samples (a stretch's end): the last few are kept, as a probe and then its
    // stretches, and each stretch and the next, read the same ends.
    if (!between_) between_ = std::make_unique<std::array<BetweenPoses, 4>>();
    for (const BetweenPoses& kept : *between_) {
      if (kept.travel == t) {
        std::copy_n(kept.poses.begin(), kept.count, out.begin() + 1);
        return 1 + kept.count;
      }
    }
    BetweenPoses& slot = (*between_)[betweenNext_];
    betweenNext_ = (betweenNext_ + 1) % between_->size();
    slot.count = worldBoundsAt(t, true, slot.poses.data());
    slot.travel = t;
    std::copy_n(slot.poses.begin(), slot.count, out.begin() + 1);
    return 1 + slot.count;
  }

  // The bound's poses at t in the world (with the source's own pose at t where `withPose`);
  // returns how many were written to `out`.
  int worldBoundsAt(double t, bool withPose, Pose2* out) const {
    PlanarBoundPoses bound;
    const int n = result_.planarBoundsAt(t, bound, withPose);
    for (int j = 0; j < n; ++j) {
      out[j] = bound[static_cast<std::size_t>(j)].composedAfter(X_WH0_).pose();
    }
    return n;
  }

  // A box in the world holding positionAt(t) for every t in [a, b], from the prediction's own
  // bound on the samples that make those positions (none computed); false if it has none.
  bool samplesBox(double a, double b, Aabb& out) const {
    const std::size_t n = result_.size();
    const std::size_t above = firstAtOrAbove(a);
    const std::size_t first = above == 0 ? 0 : std::min(above, n) - 1;
    const std::size_t last = std::min(firstAtOrAbove(b), n - 1);
    Aabb inH0;
    if (!result_.positionBounds(first, last, inH0)) return false;
    // The box moved to the world: its centre placed, its half-extents through |R|.
    const Vec2 centre = X_WH0_ * (0.5 * (inH0.min + inH0.max));
    const Vec2 half = 0.5 * (inH0.max - inH0.min);
    const double c = std::abs(X_WH0_.xAxis().x());
    const double s = std::abs(X_WH0_.xAxis().y());
    const Vec2 extent(c * half.x() + s * half.y(), s * half.x() + c * half.y());
    constexpr double kRounding = 1e-9;  // the placement's rounding
    out = Aabb{centre - extent - Vec2::Constant(kRounding),
               centre + extent + Vec2::Constant(kRounding)};
    return true;
  }

  // At a sample's travel, that sample (its trigonometry computed once); between two, the pose
  // interpolated linearly, the yaw along the shorter turn.
  Pose2 interpolatedAt(double s) const {
    const std::size_t n = result_.size();
    if (s <= result_.travel(0)) return sample(0);
    if (s >= result_.travel(n - 1)) return sample(n - 1);
    const std::size_t upper = firstAtOrAbove(s);
    if (result_.travel(upper) == s) return sample(upper);
    const std::size_t lower = upper - 1;
    const double span = result_.travel(upper) - result_.travel(lower);
    const double w = (s - result_.travel(lower)) / span;
    const Pose2& a = sample(lower);
    const Pose2& b = sample(upper);
    return Pose2((1 - w) * a.translation() + w * b.translation(),
                 a.yaw() + w * wrapAngle(b.yaw() - a.yaw()));
  }

  // The first sample with travel ≥ s (std::lower_bound's answer). The checks read travels in
  // order, a stretch or less apart, so the search steps on from the last answer first.
  std::size_t firstAtOrAbove(double s) const {
    const std::size_t n = result_.size();
    std::size_t i = lastAbove_;
    if (i == 0 || result_.travel(i - 1) < s) {
      for (const std::size_t end = std::min(i + 8, n); i < end && result_.travel(i) < s;) ++i;
      if (i == n || !(result_.travel(i) < s)) {
        lastAbove_ = i;
        return i;
      }
    }
    lastAbove_ = lowerBound(s);
    return lastAbove_;
  }
  std::size_t lowerBound(double s) const {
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

  // Sample i in the world, as X_WH0 * pose(i) gives its numbers (the looked-up pose's own
  // trigonometry left out; the world pose's computed once, for the footprints placed there).
  const Pose2& sample(std::size_t i) const {
    std::byte* slot = world_.get() + i * sizeof(Pose2);
    if (!known_[i]) {
      ::new (static_cast<void*>(slot)) Pose2(result_.planarPose(i).composedAfter(X_WH0_).pose());
      known_[i] = 1;
    }
    return *std::launder(reinterpret_cast<const Pose2*>(slot));
  }

  Pose2 X_WH0_;
  LazyPushResult result_;
  // The samples moved to the world, each placed in its slot as it is made (known_): most never
  // are, so the slots are left unset, not filled with a long trajectory's worth of poses for
  // every track.
  static_assert(std::is_trivially_destructible_v<Pose2> &&
                alignof(Pose2) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);
  std::unique_ptr<std::byte[]> world_;
  mutable std::vector<char> known_;
  // A bounded prediction's samples' bound poses, as computed: where each sample's are in
  // keptPoses_ (first −1: not yet), sized on first use; most samples are never read.
  struct KeptBound {
    std::int32_t first = -1;
    std::int32_t count = 0;
  };
  mutable std::vector<KeptBound> keptBounds_;
  mutable std::vector<Pose2> keptPoses_;
  // A bounded prediction's bound poses at the last travels between samples read (NaN: none).
  struct BetweenPoses {
    double travel = std::numeric_limits<double>::quiet_NaN();
    int count = 0;
    std::array<Pose2, kMaxBoundPoses> poses;
  };
  mutable std::unique_ptr<std::array<BetweenPoses, 4>> between_;
  mutable std::size_t betweenNext_ = 0;
  mutable std::vector<double> scratch_;   // travelsIn's answer for one check (no allocation each)
  mutable std::optional<double> lastAt_;  // the travel of the last at(), whose pose is lastPose_
  mutable Pose2 lastPose_;
  mutable std::size_t lastAbove_ = 0;  // firstAtOrAbove()'s last answer
};

}  // namespace clutterplan::detail
