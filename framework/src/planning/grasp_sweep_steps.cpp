// Steps 3 and 4a–4c of the grasp evaluation: what the hand sweeps through, the objects it
// touches, and whether their predicted footprints meet anything along the push.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <utility>

#include "clutterplan/collision/collision.hpp"
#include "grasp_evaluation.hpp"

namespace clutterplan::detail {
namespace {

// A footprint meeting something along the push (step 4c): mover m under pressure p meets an
// obstacle or a standing object (`other`), or mover n under pressure q.
struct SweepHit {
  std::size_t m = 0;
  std::size_t p = 0;
  std::optional<std::pair<std::size_t, std::size_t>> mover;  // (n, q)
  std::string other;
  std::optional<std::size_t> otherObject;  // `other` is this standing object (scene index)
  double travel = 0.0;
  bool offSupport = false;  // instead: mover m's centre of mass leaves the support
  bool touches = true;      // false: they come within the push clearance only
};

// Where a check first meets something in a stretch, and whether the footprints touch there or
// only come within the push clearance.
struct SegmentHit {
  double travel = 0.0;
  bool touches = true;
};

// The continuous search of step 4c over the movers' predicted trajectories. Each object's
// pressure distribution is its own unknown: a mover is checked against what stands still under
// each of its distributions, and two movers under every combination of theirs (P² per pair of
// moving samples and step; one box around a sample's every distribution first makes the pairs
// that stay apart cost one comparison each). What stands still is tested object by object first,
// against one region around all of an object's samples (PlanningContext::objectGrid and
// objectHull), and sample by sample only where that region is met. Each stretch of `step` is
// checked with the region its footprints sweep (WorldTrack::sweep; boxed first, hulled only where
// the box meets something), and where that region meets something, segment by segment between
// trajectory samples (where the prediction moves linearly), so nothing slips between two checks.
//
// With a push clearance c (EvaluationRequest::pushClearance), every moving footprint is grown by
// c, so a mover must keep c from what stands and from other movers. Two footprints that start
// within c of each other (objects touching before the push) are held to touching only: the push
// did not bring them that close.
class MoverSweep {
 public:
  MoverSweep(const PlanningContext& context, const std::vector<MovingSample>& moving, double d,
             double step, double clearance, std::vector<int>& ids)
      : context_(context),
        scene_(context.scene()),
        moving_(moving),
        pressureCount_(scene_.physics.pressure.size()),
        d_(d),
        step_(step),
        steps_(static_cast<int>(std::ceil(d / step - 1e-9))),
        clearance_(clearance),
        ids_(ids),
        pairChecked_(moving.size() * moving.size(), 0),
        pairTolerance_(pairChecked_.size(), kPredictionOverlapTolerance),
        boxes_(moving.size() * pressureCount_),
        sweeps_(boxes_.size()),
        swept_(boxes_.size(), 0),
        hulls_(boxes_.size()),
        projected_(boxes_.size()),
        movingMask_(context.sampleCount(), 0),
        moverBoxes_(moving.size()),
        objectBoxes_(scene_.objects.size()),
        objectNear_(scene_.objects.size(), 0),
        moversOf_(scene_.objects.size()),
        objectSlot_(scene_.objects.size(), 0),
        objectSpans_(scene_.objects.size()),
        meets_(pressureCount_, 0),
        standingDiagonals_(static_cast<std::size_t>(context.obstacleCount()) +
                           scene_.objects.size()) {
    for (std::size_t i = 0; i < moving.size(); ++i) {
      const MovingSample& m = moving[i];
      movingMask_[context.sampleIndex(m.object, m.sample)] = 1;
      if (std::find(movingObjects_.begin(), movingObjects_.end(), m.object) ==
          movingObjects_.end()) {
        movingObjects_.push_back(m.object);
      }
      moversOf_[m.object].push_back(i);
    }
    for (std::size_t slot = 0; slot < movingObjects_.size(); ++slot) {
      objectSlot_[movingObjects_[slot]] = slot;
    }
    pairAxes_.assign(movingObjects_.size() * movingObjects_.size(),
                     Vec2::Constant(std::numeric_limits<double>::quiet_NaN()));
    standingAxes_.assign(movingObjects_.size() * standingDiagonals_.size(),
                         Vec2::Constant(std::numeric_limits<double>::quiet_NaN()));
    // Pairs of moving samples that overlap before the push are inconsistent hypotheses, not a
    // prediction. Both footprints of a pair that is checked are grown by the clearance.
    for (std::size_t m = 0; m < moving.size(); ++m) {
      for (std::size_t n = m + 1; n < moving.size(); ++n) {
        const RoundedConvex& a = context.objectRegion(moving[m].object, moving[m].sample);
        const RoundedConvex& b = context.objectRegion(moving[n].object, moving[n].sample);
        const std::size_t pair = m * moving.size() + n;
        pairChecked_[pair] = moving[n].object != moving[m].object &&
                             !overlapsDeeperThan(a, b, kPredictionOverlapTolerance);
        if (pairChecked_[pair] && clearance_ > 0.0) {
          pairTolerance_[pair] += clearance_ * (startsNear(a, b) ? 2.0 : 1.0);
        }
      }
    }
  }

  /// The first meeting along the push, in travel order of the stretches.
  std::optional<SweepHit> firstHit() {
    for (int first = 1; first <= steps_; first += kStretchesPerProbe) {
      const int last = std::min(steps_, first + kStretchesPerProbe - 1);
      // A run of stretches is probed at once first: where nothing meets anything over the whole
      // run (no region it sweeps meets anything), nothing does over any stretch of it, so only
      // runs that meet something are searched stretch by stretch.
      if (last > first && moving_.size() >= kMoversToProbe && !meetsAnything(first - 1, last)) {
        continue;
      }
      for (int k = first; k <= last; ++k) {
        beginStretch(k - 1, k);
        for (std::size_t m = 0; m < moving_.size(); ++m) {
          if (auto hit = standingHit(m)) return hit;
          if (auto hit = moverHit(m)) return hit;
        }
      }
    }
    return std::nullopt;
  }

 private:
  // Stretches probed at once (firstHit). A probe's regions are made with the footprints at its
  // stretches' ends too (breaks_), so each holds those of its stretches and the probe answers
  // nothing differently; it saves the per-stretch tests where movers pass close to things that
  // they do not meet (objects pushed side by side, their samples).
  static constexpr int kStretchesPerProbe = 4;
  // Probes pay where many movers pass close to things (each sample of an uncertain object is
  // one); with a few, most runs meet something and a probe costs more than it saves.
  static constexpr std::size_t kMoversToProbe = 8;
  // A probe's regions and boxes are grown by this too [m]: a region of the same footprints made
  // with another reference yaw may differ in its radius's last bit.
  static constexpr double kProbeSlack = 1e-9;

  // Whether, from stretch `from` (exclusive, in steps) to `to`, any mover's regions meet
  // anything as the search tests them (before its segment-by-segment checks), or a mover leaves
  // the support. Where one does, the stretches are searched one by one, every mover again.
  bool meetsAnything(int from, int to) {
    beginStretch(from, to);
    probing_ = true;
    bool meets = false;
    for (std::size_t m = 0; m < moving_.size() && !meets; ++m) {
      meets = standingHit(m).has_value() || moverHit(m).has_value();
    }
    probing_ = false;
    return meets;
  }

  // Travel from `from` steps to `to` steps (at most d), with every per-stretch bound made anew.
  void beginStretch(int from, int to) {
    from_ = std::min(d_, from * step_);
    s_ = std::min(d_, to * step_);
    breaks_.clear();
    for (int k = from + 1; k < to; ++k) breaks_.push_back(std::min(d_, k * step_));
    grow_ = clearance_ + (to - from > 1 ? kProbeSlack : 0.0);
    for (std::size_t m = 0; m < moving_.size(); ++m) {
      for (std::size_t p = 0; p < pressureCount_; ++p) {
        const std::size_t i = m * pressureCount_ + p;
        swept_[i] = moving_[m].trajectories[p].reachBox(
            from_, s_, context_.objectOutline(moving_[m].object), boxes_[i], sweeps_[i], breaks_);
        if (grow_ > 0.0) {
          boxes_[i].min -= Vec2::Constant(grow_);
          boxes_[i].max += Vec2::Constant(grow_);
          if (swept_[i]) sweeps_[i].grow(grow_);
        }
        hulls_[i].reset();
        projected_[i].axis = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
      }
      moverBoxes_[m] = Aabb{};
      for (std::size_t p = 0; p < pressureCount_; ++p) {
        moverBoxes_[m].extend(boxes_[m * pressureCount_ + p]);
      }
    }
    // One box around each moving object's every sample and distribution: an object whose box
    // meets nothing standing skips the test of each of its samples.
    for (std::size_t object : movingObjects_) {
      objectBoxes_[object] = Aabb{};
      objectSpans_[object].reset();
    }
    for (std::size_t m = 0; m < moving_.size(); ++m) {
      objectBoxes_[moving_[m].object].extend(moverBoxes_[m]);
    }
    for (std::size_t object : movingObjects_) {
      context_.objectGrid().query(objectBoxes_[object], ids_);
      const int own = context_.obstacleCount() + static_cast<int>(object);
      objectNear_[object] =
          std::any_of(ids_.begin(), ids_.end(), [own](int id) { return id != own; });
    }
  }

  // Mover m leaving the support, or meeting an obstacle or a standing object, in this stretch.
  std::optional<SweepHit> standingHit(std::size_t m) {
    const auto& mover = moving_[m];
    const ShapeOutline& outline = context_.objectOutline(mover.object);
    for (std::size_t p = 0; p < pressureCount_; ++p) {
      if (!mover.moved[p]) continue;
      if (scene_.support.extent) {
        if (auto at = mover.trajectories[p].leaves(*scene_.support.extent, from_, s_, breaks_)) {
          return SweepHit{m, p, std::nullopt, {}, std::nullopt, *at, true, true};
        }
      }
      if (!objectNear_[mover.object]) continue;
      const std::size_t i = m * pressureCount_ + p;
      // Objects first as one region around all their samples, then the samples themselves
      // (ascending, as the sample grid would list them).
      context_.objectGrid().query(boxes_[i], ids_);
      for (int id : ids_) {
        if (id < context_.obstacleCount()) {
          const RoundedConvex& obstacle = context_.obstacleRegion(static_cast<std::size_t>(id));
          if (sweptBounds(i).overlaps(obstacle.bounds()) &&
              sweeps_[i].diagonals.overlaps(standingDiagonals(static_cast<std::size_t>(id))) &&
              meetsStanding(i, obstacle, standingAxis(mover.object, id),
                            kPredictionOverlapTolerance)) {
            const double tolerance = standingTolerance(mover, obstacle);
            if (tolerance > kPredictionOverlapTolerance &&
                !overlapsDeeperThan(hullOf(i), obstacle, tolerance)) {
              continue;
            }
            if (probing_) return SweepHit{};
            if (auto at = segmentHit(mover.trajectories[p], outline, obstacle, tolerance)) {
              return SweepHit{m,
                              p,
                              std::nullopt,
                              scene_.obstacles[static_cast<std::size_t>(id)].name,
                              std::nullopt,
                              at->travel,
                              false,
                              at->touches};
            }
          }
          continue;
        }
        const auto object = static_cast<std::size_t>(id - context_.obstacleCount());
        if (object == mover.object ||
            !sweptBounds(i).overlaps(context_.objectHull(object).bounds()) ||
            !sweeps_[i].diagonals.overlaps(standingDiagonals(static_cast<std::size_t>(id))) ||
            !meetsStanding(i, context_.objectHull(object), standingAxis(mover.object, id),
                           kPredictionOverlapTolerance)) {
          continue;
        }
        const std::size_t samples = context_.samplesOf(object).size();
        for (std::size_t k = 0; k < samples; ++k) {
          if (movingMask_[context_.sampleIndex(object, k)]) continue;
          // A sample the mover's overlaps before the push is an inconsistent hypothesis, not
          // something it hits (tested second: the sweep misses most samples near it).
          const auto& other = context_.objectRegion(object, k);
          if (!other.bounds().overlaps(boxes_[i]) ||
              !meetsStanding(i, other, standingAxis(mover.object, id),
                             kPredictionOverlapTolerance) ||
              overlapsDeeperThan(context_.objectRegion(mover.object, mover.sample), other,
                                 kPredictionOverlapTolerance)) {
            continue;
          }
          const double tolerance = standingTolerance(mover, other);
          if (tolerance > kPredictionOverlapTolerance &&
              !overlapsDeeperThan(hullOf(i), other, tolerance)) {
            continue;
          }
          if (probing_) return SweepHit{};
          if (auto at = segmentHit(mover.trajectories[p], outline, other, tolerance)) {
            return SweepHit{m,      p,          std::nullopt, scene_.objects[object].name,
                            object, at->travel, false,        at->touches};
          }
        }
      }
    }
    return std::nullopt;
  }

  // Mover m meeting a later mover n, under every combination of their distributions.
  std::optional<SweepHit> moverHit(std::size_t m) {
    const auto& mover = moving_[m];
    const ShapeOutline& outline = context_.objectOutline(mover.object);
    std::size_t metObject = scene_.objects.size();  // the object meets_ is for
    for (std::size_t n = m + 1; n < moving_.size(); ++n) {
      // One box around each sample's every distribution first: the pairs that stay apart cost
      // one comparison, not P².
      if (!pairChecked_[m * moving_.size() + n] || !moverBoxes_[m].overlaps(moverBoxes_[n])) {
        continue;
      }
      // Then the other object's every sample and distribution at once: a sweep of m whose
      // eight-sided bound misses theirs misses each of them (N·P tests, not N²·P², where two
      // objects move side by side).
      const std::size_t other = moving_[n].object;
      if (other != metObject) {
        metObject = other;
        const ObjectSpan& span = objectSpan(other);
        for (std::size_t p = 0; p < pressureCount_; ++p) {
          const std::size_t a = m * pressureCount_ + p;
          meets_[p] =
              sweptBounds(a).overlaps(span.box) && sweeps_[a].diagonals.overlaps(span.diagonals);
        }
      }
      for (std::size_t p = 0; p < pressureCount_; ++p) {
        if (!meets_[p]) continue;
        for (std::size_t q = 0; q < pressureCount_; ++q) {
          if (!mover.moved[p] && !moving_[n].moved[q]) continue;
          if (!mover.admitted[p] || !moving_[n].admitted[q]) continue;
          const std::size_t a = m * pressureCount_ + p;
          const std::size_t b = n * pressureCount_ + q;
          const double tolerance = pairTolerance_[m * moving_.size() + n];
          if (!boxes_[a].overlaps(boxes_[b]) || !sweptBounds(a).overlaps(sweptBounds(b)) ||
              !sweeps_[a].diagonals.overlaps(sweeps_[b].diagonals) ||
              !sweepsMeet(a, b, pairAxis(mover.object, other), tolerance)) {
            continue;
          }
          if (probing_) return SweepHit{};
          if (auto at = pairSegmentHit(mover.trajectories[p], outline, moving_[n].trajectories[q],
                                       context_.objectOutline(moving_[n].object), tolerance)) {
            return SweepHit{m,          p,     std::make_pair(n, q), {}, std::nullopt,
                            at->travel, false, at->touches};
          }
        }
      }
    }
    return std::nullopt;
  }

  // Whether the sweeps of mover × pressure a and b overlap deeper than `tolerance` (their hulls,
  // overlapsDeeperThan). Two objects that move side by side meet in their boxes at nearly every
  // pair of samples and stretch, and are apart in nearly all: the direction that last showed a
  // pair of theirs apart (`axis`, NaN: none yet) is tried first, on the sweeps' points, before
  // any hull is made or scanned.
  bool sweepsMeet(std::size_t a, std::size_t b, Vec2& axis, double tolerance) {
    const WorldTrack::Sweep& one = sweeps_[a];
    const WorldTrack::Sweep& two = sweeps_[b];
    if (!std::isnan(axis.x()) &&
        apartAlong(spanOf(a, axis), spanOf(b, axis), one.radius + two.radius, tolerance)) {
      return false;
    }
    return overlapsDeeperThan(hullOf(a), hullOf(b), tolerance, axis);
  }

  // The span of sweep i's points along `u`, kept for the last direction asked: a mover is tested
  // against every sample of another object along one direction, and each of those against every
  // sample of the first.
  const AxisSpan& spanOf(std::size_t i, const Vec2& u) {
    Projected& kept = projected_[i];
    if (!(kept.axis == u)) {
      kept.axis = u;
      kept.span = spanAlong(sweepPoints(i), u);
    }
    return kept.span;
  }

  // Whether the sweep of mover × pressure i overlaps a standing region deeper than `tolerance`
  // (its hull, overlapsDeeperThan): as sweepsMeet, the direction that last showed this mover's
  // object apart from that standing region's object (`axis`) is tried first.
  bool meetsStanding(std::size_t i, const RoundedConvex& region, Vec2& axis, double tolerance) {
    if (!std::isnan(axis.x()) && apartAlong(spanOf(i, axis), spanAlong(region.vertices(), axis),
                                            sweeps_[i].radius + region.radius(), tolerance)) {
      return false;
    }
    return overlapsDeeperThan(hullOf(i), region, tolerance, axis);
  }

  // The direction last found between a moving object's sweeps and a standing region (an
  // obstacle, or a standing object's samples or their hull; by objectGrid id).
  Vec2& standingAxis(std::size_t object, int id) {
    return standingAxes_[objectSlot_[object] * standingDiagonals_.size() +
                         static_cast<std::size_t>(id)];
  }

  // The points whose hull, rounded by the sweep's radius, is the region hullOf(i) tests: the
  // sweep's own, or the hull's vertices where the hull would stand in for too many (a box).
  std::span<const Vec2> sweepPoints(std::size_t i) {
    const auto& points = sweeps_[i].span.points;
    if (points.size() <= static_cast<std::size_t>(RoundedConvex::kMaxVertices)) return points;
    return hullOf(i).vertices();
  }

  // The direction last found between two moving objects' sweeps (scene indices, one < two).
  Vec2& pairAxis(std::size_t one, std::size_t two) {
    return pairAxes_[objectSlot_[one] * movingObjects_.size() + objectSlot_[two]];
  }

  // The box of the sweep of mover × pressure i over this stretch (its footprints as placed,
  // tighter than the broad phase's reach box): a hull is made only where this box meets
  // something.
  const Aabb& sweptBounds(std::size_t i) {
    if (!swept_[i]) {
      const MovingSample& mover = moving_[i / pressureCount_];
      grownSweep(mover.trajectories[i % pressureCount_], context_.objectOutline(mover.object),
                 sweeps_[i]);
      swept_[i] = 1;
    }
    return sweeps_[i].bounds;
  }

  // The eight-sided bound around the sweeps of every sample and distribution of a moving object
  // over this stretch, made on first use.
  struct ObjectSpan {
    Aabb box;
    DiagonalSpan diagonals;
  };
  const ObjectSpan& objectSpan(std::size_t object) {
    auto& span = objectSpans_[object];
    if (!span) {
      span.emplace();
      for (std::size_t m : moversOf_[object]) {
        for (std::size_t p = 0; p < pressureCount_; ++p) {
          const std::size_t i = m * pressureCount_ + p;
          span->box.extend(sweptBounds(i));
          span->diagonals.extend(sweeps_[i].diagonals);
        }
      }
    }
    return *span;
  }

  // The diagonal span of an obstacle's region or of a standing object's region around all its
  // samples (by objectGrid id), made on first use.
  const DiagonalSpan& standingDiagonals(std::size_t id) {
    auto& span = standingDiagonals_[id];
    if (!span) {
      const auto obstacles = static_cast<std::size_t>(context_.obstacleCount());
      span = DiagonalSpan::of(id < obstacles ? context_.obstacleRegion(id)
                                             : context_.objectHull(id - obstacles));
    }
    return *span;
  }

  // The sweep of mover × pressure i over this stretch, hulled on first use.
  const RoundedConvex& hullOf(std::size_t i) {
    if (!hulls_[i]) {
      sweptBounds(i);
      hulls_[i] = sweeps_[i].region();
    }
    return *hulls_[i];
  }

  // The region `track`'s footprints sweep over `travels`, grown by the clearance: every sweep
  // step 4c tests is made here (or, for a bounded prediction, by reachBox and grown where it is).
  void grownSweep(const WorldTrack& track, const double* travels, int count,
                  const ShapeOutline& outline, WorldTrack::Sweep& out) const {
    track.sweep(travels, count, outline, out);
    out.grow(clearance_);
  }
  // The same over this stretch (a probe's grown by kProbeSlack too).
  void grownSweep(const WorldTrack& track, const ShapeOutline& outline,
                  WorldTrack::Sweep& out) const {
    track.sweep(from_, s_, outline, out, breaks_);
    out.grow(grow_);
  }

  // Whether two footprints at the start come within the clearance of each other.
  bool startsNear(const RoundedConvex& a, const RoundedConvex& b) const {
    return clearance_ > 0.0 && overlapsDeeperThan(a, b, -clearance_);
  }

  // The overlap a mover's grown footprints may have with a standing region: the tolerance, so
  // that the clearance is kept, or the clearance more where they start within it.
  double standingTolerance(const MovingSample& mover, const RoundedConvex& other) const {
    const bool near = startsNear(context_.objectRegion(mover.object, mover.sample), other);
    return kPredictionOverlapTolerance + (near ? clearance_ : 0.0);
  }

  // Whether regions grown by the clearance (`grown` of the two) touch without it.
  bool touchesUngrown(const RoundedConvex& a, const RoundedConvex& b, int grown) const {
    return clearance_ == 0.0 ||
           overlapsDeeperThan(a, b, kPredictionOverlapTolerance + grown * clearance_);
  }

  // Where in this stretch `track` first meets `other`, segment by segment.
  std::optional<SegmentHit> segmentHit(const WorldTrack& track, const ShapeOutline& outline,
                                       const RoundedConvex& other, double tolerance) const {
    std::vector<double> travels;
    track.travelsIn(from_, s_, travels);
    WorldTrack::Sweep segment;
    for (std::size_t i = 0; i + 1 < travels.size(); ++i) {
      grownSweep(track, &travels[i], 2, outline, segment);
      if (!segment.bounds.overlaps(other.bounds())) continue;
      const RoundedConvex region = segment.region();
      if (overlapsDeeperThan(region, other, tolerance)) {
        return SegmentHit{travels[i + 1], touchesUngrown(region, other, 1)};
      }
    }
    return std::nullopt;
  }

  // Where in this stretch two tracks first meet, over the samples of both.
  std::optional<SegmentHit> pairSegmentHit(const WorldTrack& one, const ShapeOutline& oneOutline,
                                           const WorldTrack& two, const ShapeOutline& twoOutline,
                                           double tolerance) const {
    std::vector<double> travels;
    std::vector<double> more;
    one.travelsIn(from_, s_, travels);
    two.travelsIn(from_, s_, more);
    travels.insert(travels.end(), more.begin(), more.end());
    std::sort(travels.begin(), travels.end());
    travels.erase(std::unique(travels.begin(), travels.end()), travels.end());
    WorldTrack::Sweep first;
    WorldTrack::Sweep second;
    for (std::size_t i = 0; i + 1 < travels.size(); ++i) {
      grownSweep(one, &travels[i], 2, oneOutline, first);
      grownSweep(two, &travels[i], 2, twoOutline, second);
      if (!first.bounds.overlaps(second.bounds)) continue;
      const RoundedConvex a = first.region();
      const RoundedConvex b = second.region();
      if (overlapsDeeperThan(a, b, tolerance)) {
        return SegmentHit{travels[i + 1], touchesUngrown(a, b, 2)};
      }
    }
    return std::nullopt;
  }

  const PlanningContext& context_;
  const Scene& scene_;
  const std::vector<MovingSample>& moving_;
  const std::size_t pressureCount_;
  const double d_;
  const double step_;
  const int steps_;
  const double clearance_;
  std::vector<int>& ids_;
  std::vector<char> pairChecked_;
  // Per pair of movers [m · M + n]: the overlap their grown footprints may have (the clearance
  // once, twice where they start within it of each other; the tolerance without one).
  std::vector<double> pairTolerance_;
  // Per mover and pressure [m · P + p], for one stretch: the broad-phase box, and the sweep and
  // its hull, made only where the box meets something.
  std::vector<Aabb> boxes_;
  std::vector<WorldTrack::Sweep> sweeps_;
  std::vector<char> swept_;
  std::vector<std::optional<RoundedConvex>> hulls_;
  struct Projected {
    Vec2 axis = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());  // NaN: none
    AxisSpan span;
  };
  std::vector<Projected> projected_;  // per mover and pressure, one stretch: spanOf()'s last
  std::vector<char> movingMask_;      // per object sample (PlanningContext::sampleIndex): it moves
  std::vector<std::size_t> movingObjects_;  // the objects with a moving sample, each once
  std::vector<Aabb> moverBoxes_;  // per mover, for one stretch: around boxes_ of every pressure
  // Per moving object (scene index), for one stretch: around its movers' boxes, and whether an
  // obstacle or another object's samples lie in it.
  std::vector<Aabb> objectBoxes_;
  std::vector<char> objectNear_;
  std::vector<std::vector<std::size_t>> moversOf_;  // per object: its movers (in moving_)
  std::vector<std::size_t> objectSlot_;  // per moving object: its index in movingObjects_
  // Per pair of moving objects [slot · K + slot]: the direction that last showed two of their
  // sweeps apart (sweepsMeet), kept across samples, distributions and stretches.
  std::vector<Vec2> pairAxes_;
  std::vector<Vec2> standingAxes_;  // [slot · (obstacles + objects) + objectGrid id], the same
  std::vector<std::optional<ObjectSpan>> objectSpans_;  // per moving object, one stretch
  std::vector<char> meets_;  // moverHit(): per distribution of m, it meets the other object
  std::vector<std::optional<DiagonalSpan>> standingDiagonals_;  // per objectGrid id
  double from_ = 0.0;  // the stretch [from_, s_] being checked
  double s_ = 0.0;
  bool probing_ = false;  // meetsAnything(): a meeting region is the answer, not its segments
  // The ends of the stretches inside [from_, s_] (a probe's): its regions are made with the
  // footprints there too, so that each holds the regions of those stretches.
  std::vector<double> breaks_;
  double grow_ = 0.0;  // what the stretch's boxes and sweeps are grown by: the clearance, and
                       // kProbeSlack in a probe
};

}  // namespace

bool GraspEvaluation::handSweep(std::vector<std::pair<std::size_t, std::size_t>>& touched) {
  const Vec2 direction = X_WH0_.xAxis();
  const Vec2 sweep = d_ * direction;
  Regions parts;
  const int partCount = handRegions(context_, X_WH0_, parts);
  // Where the hand first touches `other`: the earliest touch of any part (a finger may reach it
  // well before the palm whose sweep found it). A part as far from it as the earliest touch so
  // far touches it no earlier (the hand moves at unit speed), and one whose sweep to there
  // misses it neither; the nearest part is searched first.
  auto touchOf = [&](const RoundedConvex& other) {
    // How far each part is from it at least: the gap between their boxes along x or y.
    std::array<std::pair<double, int>, kMaxHandParts> nearest;
    for (int q = 0; q < partCount; ++q) {
      const Aabb& a = parts[static_cast<std::size_t>(q)].bounds();
      const Aabb& b = other.bounds();
      const double gap = std::max({0.0, a.min.x() - b.max.x(), b.min.x() - a.max.x(),
                                   a.min.y() - b.max.y(), b.min.y() - a.max.y()});
      nearest[static_cast<std::size_t>(q)] = {gap, q};
    }
    for (int i = 1; i < partCount; ++i) {  // a few parts: insertion
      for (int j = i;
           j > 0 && nearest[static_cast<std::size_t>(j)] < nearest[static_cast<std::size_t>(j - 1)];
           --j) {
        std::swap(nearest[static_cast<std::size_t>(j)], nearest[static_cast<std::size_t>(j - 1)]);
      }
    }
    double at = d_;
    for (int i = 0; i < partCount; ++i) {
      const auto [gap, q] = nearest[static_cast<std::size_t>(i)];
      if (gap >= at) break;
      const RoundedConvex& part = parts[static_cast<std::size_t>(q)];
      if (overlapsDeeperThan(RoundedConvex::swept(part, at * direction), other,
                             kContactTolerance)) {
        at = firstTouch(part, direction, at, other, kContactTolerance);
      }
    }
    return at;
  };
  for (int p = 0; p < partCount; ++p) {
    const RoundedConvex& part = parts[static_cast<std::size_t>(p)];
    const RoundedConvex swept = RoundedConvex::swept(part, sweep);
    context_.staticGrid().query(swept.bounds(), ids_);
    for (int id : ids_) {
      if (id < context_.obstacleCount()) {
        const auto& obstacle = context_.obstacleRegion(static_cast<std::size_t>(id));
        if (overlapsDeeperThan(swept, obstacle, kContactTolerance)) {
          const double at = touchOf(obstacle);
          return reject(reason::kHandHitsObstacle,
                        fmt::format("hand hits '{}' after {:.3f} m",
                                    scene_.obstacles[static_cast<std::size_t>(id)].name, at));
        }
        continue;
      }
      const auto ref = context_.sampleOfId(id);
      const auto& other = context_.objectRegion(ref.object, ref.sample);
      if (!overlapsDeeperThan(swept, other, kContactTolerance)) continue;
      if (ref.object == targetIndex_ || ref.object == sceneTarget_) {
        if (!policy_.targetMayMove || ref.object != targetIndex_) {
          const double at = touchOf(other);
          return reject(
              reason::kTargetMoves,
              fmt::format("hand touches the target '{}' after {:.3f} m{}",
                          scene_.objects[sceneTarget_].name, at, sampleSuffix(ref.sample)));
        }
        continue;
      }
      if (!policy_.othersMayMove) {
        const double at = touchOf(other);
        return reject(reason::kTouchesOtherObject,
                      fmt::format("hand touches '{}' after {:.3f} m{}",
                                  scene_.objects[ref.object].name, at, sampleSuffix(ref.sample)),
                      {ref.object});
      }
      touched.emplace_back(ref.object, ref.sample);
    }
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  return false;
}

void GraspEvaluation::predictTouched(
    const std::vector<std::pair<std::size_t, std::size_t>>& touched) {
  touchedToD_.distance = std::max(d_, 1e-6);
  touchedToD_.allowBounded = lookups_.bounded;
  touchedToD_.findGraspableTravel = false;  // step 4c reads their footprints alone
  for (const auto& [object, sample] : touched) {
    MovingSample m{object, sample, {}, {}, {}};
    for (std::size_t p = 0; p < pressures_.size(); ++p) {
      m.admitted.push_back(admits(object, sample, p));
      if (!m.admitted.back()) {
        m.moved.push_back(false);
        m.trajectories.emplace_back(X_WH0_, standingStill(X_H0W_ * sampleOf(object, sample)));
        continue;
      }
      LazyPushResult result = predictPush(context_, e_.counts, object, pressures_[p],
                                          X_H0W_ * sampleOf(object, sample), touchedToD_);
      m.moved.push_back(result.moved);
      m.trajectories.emplace_back(X_WH0_, std::move(result));
    }
    moving_.push_back(std::move(m));
  }
}

bool GraspEvaluation::refine(std::size_t m, std::size_t p) {
  MovingSample& mover = moving_[m];
  if (!mover.trajectories[p].bounded()) return false;
  const Pose2 X_H0O = X_H0W_ * sampleOf(mover.object, mover.sample);
  LazyPushResult result =
      predictPush(context_, e_.counts, mover.object, pressures_[p], X_H0O, exactly(touchedToD_));
  ++e_.counts.refined;
  // A target made again is checked where the fingers close again.
  if (mover.object == targetIndex_ && closeOn(result, mover.sample, p, true)) return true;
  mover.moved[p] = result.moved;
  mover.trajectories[p] = WorldTrack(X_WH0_, std::move(result));
  return false;
}

bool GraspEvaluation::pushedObjectsCollide() {
  MoverSweep sweep(context_, moving_, d_, policy_.trajectoryStep, policy_.pushClearance, ids_);
  while (const auto hit = sweep.firstHit()) {
    const MovingSample& mover = moving_[hit->m];
    const bool moverBounded = mover.trajectories[hit->p].bounded();
    const bool otherBounded =
        hit->mover && moving_[hit->mover->first].trajectories[hit->mover->second].bounded();
    // A bounded prediction that meets something is made again without a bound, and the search
    // repeated.
    if (moverBounded || otherBounded) {
      if (refine(hit->m, hit->p)) return true;
      if (hit->mover && refine(hit->mover->first, hit->mover->second)) return true;
      continue;
    }
    const std::string& name = scene_.objects[mover.object].name;
    if (hit->offSupport) {
      return reject(
          reason::kPushedOffSupport,
          fmt::format("pushed object '{}' is pushed over the support's edge after "
                      "{:.3f} m (pressure {}{})",
                      name, hit->travel, toString(pressures_[hit->p]), sampleSuffix(mover.sample)),
          {mover.object});
    }
    // Within the clearance only: a state that later actions build on would be one where a
    // prediction's error makes them touch.
    const std::string hits =
        hit->touches ? std::string("hits")
                     : fmt::format("comes within {:.1f} mm of", policy_.pushClearance * 1e3);
    if (!hit->mover) {
      return reject(reason::kPushedObjectCollides,
                    fmt::format("pushed object '{}' {} '{}' after {:.3f} m (pressure {}{})", name,
                                hits, hit->other, hit->travel, toString(pressures_[hit->p]),
                                sampleSuffix(mover.sample)),
                    {mover.object, hit->otherObject.value_or(mover.object)});
    }
    // Name the one that moved first (the mover, when both did).
    const auto [n, q] = *hit->mover;
    const std::size_t p = hit->p;
    const bool aMoved = mover.moved[p];
    const auto& first = aMoved ? mover : moving_[n];
    const std::string pressureText =
        pressures_.size() == 1 || p == q
            ? std::string(toString(pressures_[aMoved ? p : q]))
            : fmt::format("{} for '{}', {} for '{}'", toString(pressures_[p]), name,
                          toString(pressures_[q]), scene_.objects[moving_[n].object].name);
    return reject(reason::kPushedObjectCollides,
                  fmt::format("pushed object '{}' {} '{}' after {:.3f} m (pressure {}{})",
                              scene_.objects[first.object].name, hits,
                              scene_.objects[(aMoved ? moving_[n] : mover).object].name,
                              hit->travel, pressureText, sampleSuffix(first.sample)),
                  {mover.object, moving_[n].object});
  }
  return false;
}

}  // namespace clutterplan::detail
