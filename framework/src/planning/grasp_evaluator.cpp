// The grasp evaluation's public face: its parameters and policy, the start pose (step 1), and
// evaluateGrasp, which runs one or two passes of steps 2 to 5 (grasp_evaluation.hpp).
#include "clutterplan/planning/grasp_evaluator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/core/error.hpp"
#include "grasp_evaluation.hpp"

namespace clutterplan {
namespace {

using detail::advanced;

// The hand's parts at one yaw, to be placed at many translations along the approach (the
// back-up search): each part's rotation and offset are composed once, with the numbers that
// composing X_WH * X_HS at every step would give. What a part can meet anywhere along the
// searched stretch is gathered from the broad phase once, each with the translations of the hand
// (from the stretch's start) at which the part's box can meet its box, so each step places and
// tests only the parts and footprints that may meet there.
class HandAtYaw {
 public:
  /// The parts along p_WH from `from` to `to` (the back-up search's two ends).
  HandAtYaw(const PlanningContext& context, const Pose2& X_WH, const Vec2& from, const Vec2& to)
      : context_(context), from_(from) {
    std::vector<int> ids;
    RoundedConvex region;
    for (const auto& part : context.handOutlines()) {
      Part& p = parts_[static_cast<std::size_t>(count_++)];
      p = {&part.outline,
           X_WH.rotate(part.X_HS.translation()),
           Pose2(0.0, 0.0, wrapAngle(X_WH.yaw() + part.X_HS.yaw())),
           {}};
      Aabb stretch;
      Aabb atFrom;
      for (const Vec2& end : {from, to}) {
        p.outline->placeInto(p.rotation, p.offset + end, region);
        stretch.extend(region.bounds());
        if (end == from) atFrom = region.bounds();
      }
      context.staticGrid().query(stretch, ids);
      for (int id : ids) {
        // The part's box moved by δ from `from` meets the other's for δ in this box (grown by
        // far more than rounding moves a placed vertex, so that it never leaves a meeting out).
        const Aabb& other = regionOf(id).bounds();
        constexpr double kSlack = 1e-9;
        Aabb shifts{other.min - atFrom.max - Vec2::Constant(kSlack),
                    other.max - atFrom.min + Vec2::Constant(kSlack)};
        p.candidates.push_back({shifts, id});
      }
    }
  }

  /// True if some part with the hand at p_WH overlaps an obstacle or an object sample. The last
  /// meeting found is tried first: the search steps through poses that overlap the same thing.
  /// A hand within the depth of the last meeting found (less the tolerance) of where it was
  /// found still overlaps it (overlapDepth), so is answered without a test.
  bool overlapsAnything(const Vec2& p_WH) const {
    if ((p_WH - metAt_).norm() < metReach_) return true;
    const Vec2 shift = p_WH - from_;
    placedPart_ = nullptr;
    if (last_ &&
        meets(parts_[last_->first], parts_[last_->first].candidates[last_->second], p_WH, shift)) {
      return remember(p_WH);
    }
    for (int p = 0; p < count_; ++p) {
      const Part& part = parts_[static_cast<std::size_t>(p)];
      for (std::size_t c = 0; c < part.candidates.size(); ++c) {
        if (meets(part, part.candidates[c], p_WH, shift)) {
          last_ = {static_cast<std::size_t>(p), c};
          return remember(p_WH);
        }
      }
    }
    return false;
  }

 private:
  struct Candidate {
    Aabb shifts;  // translations of the hand from `from` at which the boxes can meet
    int id;       // staticGrid() id
    // The direction that last showed the part apart from it (NaN: none yet), and what that
    // test found along it: the gap between their cores is margin − shift · axis at any shift
    // (the part's core moves with the hand), and they are shown apart while it exceeds their
    // rounding less the tolerance (apartAlong). The search steps by less than most gaps.
    mutable Vec2 axis = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
    mutable double margin = 0.0;
    mutable double rounding = 0.0;
  };
  struct Part {
    const ShapeOutline* outline;
    Vec2 offset;                        // R_WH · p_HS
    Pose2 rotation;                     // yaw of X_WS
    std::vector<Candidate> candidates;  // what the part's broad phase finds along the stretch
  };

  // The meeting just found (last_, with region_ placed at p_WH): how far the hand may move from
  // there and still overlap it deeper than the tolerance. Returns true.
  bool remember(const Vec2& p_WH) const {
    // Far more than rounding moves a placed vertex, so that no pose answered so overlaps less.
    constexpr double kSlack = 1e-9;
    const RoundedConvex& other = regionOf(parts_[last_->first].candidates[last_->second].id);
    metAt_ = p_WH;
    metReach_ = overlapDepth(region_, other) - kContactTolerance - kSlack;
    return true;
  }

  const RoundedConvex& regionOf(int id) const {
    return id < context_.obstacleCount() ? context_.obstacleRegion(static_cast<std::size_t>(id))
                                         : context_.objectRegion(context_.sampleOfId(id).object,
                                                                 context_.sampleOfId(id).sample);
  }

  // Whether `part` with the hand at p_WH overlaps candidate `c`; the part is placed on first
  // need (placedPart_ is reset for each p_WH by the caller).
  bool meets(const Part& part, const Candidate& c, const Vec2& p_WH, const Vec2& shift) const {
    if (shift.x() < c.shifts.min.x() || shift.x() > c.shifts.max.x() ||
        shift.y() < c.shifts.min.y() || shift.y() > c.shifts.max.y()) {
      return false;
    }
    // Shown apart along the kept direction, with room for the placement's rounding (far more
    // than it moves a projection, so that no pose so answered overlaps).
    constexpr double kSlack = 1e-9;
    if (!std::isnan(c.axis.x())) {
      const double gap = c.margin - shift.dot(c.axis) - kSlack;
      if (gap > 0.0 && gap >= c.rounding - kContactTolerance) return false;
    }
    if (&part != placedPart_) {
      part.outline->placeInto(part.rotation, part.offset + p_WH, region_);
      placedPart_ = &part;
    }
    const RoundedConvex& other = regionOf(c.id);
    if (!region_.bounds().overlaps(other.bounds())) return false;
    Vec2 axis = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
    if (overlapsDeeperThan(region_, other, kContactTolerance, axis)) return true;
    if (!std::isnan(axis.x())) {
      c.axis = axis;
      c.margin = spanAlong(other.vertices(), axis).lo - spanAlong(region_.vertices(), axis).hi +
                 shift.dot(axis);
      c.rounding = region_.radius() + other.radius();
    }
    return false;
  }

  const PlanningContext& context_;
  Vec2 from_;
  std::array<Part, kMaxHandParts> parts_{};
  int count_ = 0;
  mutable std::optional<std::pair<std::size_t, std::size_t>> last_;  // (part, candidate)
  mutable Vec2 metAt_ = Vec2::Zero();         // where the hand was when last_ was found to overlap
  mutable double metReach_ = 0.0;             // how far from metAt_ it still overlaps (remember())
  mutable RoundedConvex region_;              // placedPart_ at the pose being tested
  mutable const Part* placedPart_ = nullptr;  // the part region_ holds, if any
};

}  // namespace

void boundedFootprint(const ShapeOutline& outline, const Pose2* poses, int count,
                      RoundedConvex& out) {
  if (count < 1 || count > kMaxBoundPoses + 1) {
    throw InvalidArgument(
        fmt::format("a bounded footprint needs 1 to {} poses, got {}", kMaxBoundPoses + 1, count));
  }
  detail::FootprintSpan span;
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

GraspPolicy graspPolicyFrom(const ParameterSet& parameters, bool targetMayMove,
                            bool othersMayMove) {
  GraspPolicy policy;
  policy.targetMayMove = targetMayMove;
  policy.othersMayMove = othersMayMove;
  policy.maxPushDistance = parameters.getDouble("max_push_distance");
  policy.boundedLookups = parameters.getBool("bounded_lookups");
  return policy;
}

std::optional<Pose2> graspStartPose(const PlanningContext& context,
                                    const ActionCandidate& candidate, double maxBackup) {
  return startPoseOn(context, context.targetIndex(), candidate, maxBackup);
}

std::optional<Pose2> startPoseOn(const PlanningContext& context, std::size_t object,
                                 const ActionCandidate& candidate, double maxBackup) {
  const double yaw = degToRad(candidate.approachDeg);
  const Pose2 onTarget(context.samplesOf(object).front().translation() +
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
  if (candidate.backOff > 0.0) {  // farther back, then free again
    backup += candidate.backOff;
    const HandAtYaw behind(context, onTarget, at(-backup), at(-(backup + limit + kBackupStep)));
    const double most = backup + limit;
    while (behind.overlapsAnything(at(-backup))) {
      backup += kBackupStep;
      if (backup > most) return std::nullopt;
    }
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

namespace detail {

ActionOutcome evaluateGraspOf(const PlanningContext& context, const ActionCandidate& candidate,
                              const GraspPolicy& requested, const EvaluationRequest& request,
                              ActionKind kind, std::size_t held) {
  const TerminationCondition& stop = request.stop;
  // A state is built on: its poses must be predictions the model stands by alone.
  GraspPolicy policy = requested;
  if (request.predictNextState) policy.boundedLookups = false;
  policy.pushClearance = std::max(policy.pushClearance, request.pushClearance);
  ActionOutcome e;
  e.action.candidate = candidate;
  if (stop()) return budgetExhausted(std::move(e));
  // Step 1: the start pose.
  const auto start = startPoseOn(context, held, candidate, policy.maxPushDistance);
  if (!start) {
    return rejected(std::move(e), reason::kNoStartPose,
                    held == context.targetIndex()
                        ? fmt::format("no collision-free start pose within {:.2f} m of the target",
                                      policy.maxPushDistance)
                        : fmt::format("no collision-free start pose within {:.2f} m of '{}'",
                                      policy.maxPushDistance, context.scene().objects[held].name));
  }
  e.action.X_WH_start = *start;
  const auto region = graspRegionOf(context.scene().hand);
  if (!region)
    return rejected(std::move(e), reason::kTargetNotGraspable, "the hand is not a gripper");
  std::vector<std::optional<LazyPushResult>> travels;  // no allocation unless the engine answers
  PassLookups lookups{policy.boundedLookups, false, &travels};
  GraspEvaluation firstPass(kind, context, policy, *region, lookups, request.predictNextState,
                            held);
  ActionOutcome first = firstPass.run(e);
  if (!firstPass.redo()) return first;
  if (stop()) return budgetExhausted(std::move(e));
  lookups.exactTravels = true;
  ActionOutcome exact =
      GraspEvaluation(kind, context, policy, *region, lookups, request.predictNextState, held)
          .run(std::move(e));
  exact.counts += first.counts;
  return exact;
}

}  // namespace detail

ActionOutcome evaluateGrasp(const PlanningContext& context, const ActionCandidate& candidate,
                            const GraspPolicy& policy, const EvaluationRequest& request) {
  return detail::evaluateGraspOf(context, candidate, policy, request, detail::ActionKind::kGrasp,
                                 context.targetIndex());
}

}  // namespace clutterplan
