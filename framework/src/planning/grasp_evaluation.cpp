// The order of the grasp evaluation's steps, and its last two: nothing else between the fingers
// where they close (4d), and the nominal predictions of a feasible grasp (5).
#include "grasp_evaluation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "clutterplan/collision/collision.hpp"

namespace clutterplan::detail {

int handRegions(const PlanningContext& context, const Pose2& X_WH, Regions& out) {
  int n = 0;
  for (const auto& part : context.handOutlines()) {
    part.outline.placeInto(X_WH * part.X_HS, out[static_cast<std::size_t>(n++)]);
  }
  return n;
}

std::string sampleSuffix(std::size_t sample) {
  return sample == 0 ? std::string() : fmt::format(", sample {}", sample);
}

double firstTouch(const RoundedConvex& part, const Vec2& direction, double d,
                  const RoundedConvex& other, double tolerance) {
  // The bisection's tests, each answered without making the sweep where what earlier tests
  // found settles it. Far more than rounding moves a vertex or a projection, so that no travel
  // so answered would be answered otherwise by its test.
  constexpr double kSlack = 1e-9;
  const double rounding = part.radius() + other.radius();
  // A direction that showed a sweep apart from `other`, with the part's core span along it and
  // other's least projection: the sweep of travel s spans the part's and the part's moved by
  // s·(direction · axis), so it is still shown apart where the gap after that exceeds the
  // rounding less the tolerance (apartAlong).
  Vec2 axis = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  AxisSpan partSpan;
  double otherLo = 0.0;
  // Every sweep of at least this travel overlaps deeper than the tolerance: a longer sweep holds
  // a shorter one, and one shorter by δ lies within δ of it, so overlaps at most δ less deep.
  double overlapsFrom = std::numeric_limits<double>::infinity();
  auto overlapsAt = [&](double s) {
    if (!std::isnan(axis.x())) {
      const double moved = s * direction.dot(axis);
      const double gap = otherLo - std::max(partSpan.hi, partSpan.hi + moved) - kSlack;
      if (gap > 0.0 && gap >= rounding - tolerance) return false;
    }
    if (s >= overlapsFrom) return true;
    const RoundedConvex swept = RoundedConvex::swept(part, s * direction);
    Vec2 apart = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
    if (overlapsDeeperThan(swept, other, tolerance, apart)) {
      const double margin = overlapDepth(swept, other) - tolerance - kSlack;
      if (margin > 0.0) overlapsFrom = std::min(overlapsFrom, s - margin);
      return true;
    }
    if (!std::isnan(apart.x())) {
      axis = apart;
      partSpan = spanAlong(part.vertices(), apart);
      otherLo = spanAlong(other.vertices(), apart).lo;
    }
    return false;
  };
  double lo = 0.0;
  double hi = d;
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (overlapsAt(mid)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

LazyPushResult predictPush(const PlanningContext& context, PredictionCounts& counts,
                           std::size_t object, PressureDistribution pressure, const Pose2& X_H0O,
                           const PushOptions& options) {
  LazyPushResult result =
      context.pushModel().predictLazy(context.scene(), object, pressure, X_H0O, options);
  ++counts.predictions;
  if (result.fallbackReason != nullptr) {
    ++counts.fallbacks;
    ++counts.fallbackReasons[result.fallbackReason];
  }
  if (result.bounded) ++counts.bounded;
  return result;
}

ActionOutcome rejected(ActionOutcome e, const char* code, std::string sentence) {
  e.feasible = false;
  e.reasonCode = code;
  e.reason = std::move(sentence);
  return e;
}

ActionOutcome budgetExhausted(ActionOutcome e) {
  return rejected(std::move(e), reason::kBudgetExhausted,
                  "the evaluation was stopped: the planning budget ran out");
}

LazyPushResult standingStill(const Pose2& X_H0O) {
  PushResult still;
  still.trajectory.push_back({0.0, X_H0O});
  return LazyPushResult(std::move(still));
}

double widthAcrossFingers(const ShapeOutline& outline, const Pose2& X_HO) {
  const RoundedConvex placed = outline.placed(X_HO);
  return placed.bounds().max.y() - placed.bounds().min.y();
}

GraspEvaluation::GraspEvaluation(ActionKind kind, const PlanningContext& context,
                                 const GraspPolicy& policy, const GraspRegion& graspRegion,
                                 const PassLookups& lookups, bool predictNextState,
                                 std::optional<std::size_t> held)
    : kind_(kind),
      context_(context),
      scene_(context.scene()),
      pressures_(context.scene().physics.pressure),
      targetIndex_(held.value_or(context.targetIndex())),
      target_(context.scene().objects[held.value_or(context.targetIndex())]),
      sceneTarget_(context.targetIndex()),
      policy_(policy),
      graspRegion_(graspRegion),
      lookups_(lookups),
      fitWidth_(context.scene().hand.gripper() != nullptr
                    ? context.scene().hand.gripper()->opening - kClosingFitMargin
                    : 0.0),
      predictNextState_(predictNextState) {}

ActionOutcome GraspEvaluation::run(ActionOutcome e) {
  e_ = std::move(e);
  X_WH0_ = e_.action.X_WH_start;
  X_H0W_ = X_WH0_.inverse();
  const bool grasp = kind_ != ActionKind::kPush;
  // Step 2 (a push travels as far as its candidate says).
  if (!grasp) {
    d_ = e_.action.candidate.distance + e_.action.candidate.backOff;
  } else if (policy_.targetMayMove ? pushDistanceToGrasp() : distanceToStandingTarget()) {
    return std::move(e_);
  }
  e_.action.pushDistance = d_;
  // Steps 3 and 4a, 4b, 4c.
  std::vector<std::pair<std::size_t, std::size_t>> touched;  // (object, sample), not the target
  if (handSweep(touched)) return std::move(e_);
  predictTouched(touched);
  if (!grasp && objectNotMoved()) return std::move(e_);
  if (pushedObjectsCollide()) return std::move(e_);
  if (grasp) {
    // A target that stands still must fit between the fingers where it stands (checked after
    // the sweep: a target the fingers run into is `target_moves`).
    if (!policy_.targetMayMove && standingTargetNotHeld()) return std::move(e_);
    // Step 4d.
    if (somethingBetweenFingers()) return std::move(e_);
  }
  // Step 5.
  reportPredictions();
  if (predictNextState_) predictNextState();
  e_.feasible = true;
  return std::move(e_);
}

bool GraspEvaluation::reject(const char* code, std::string sentence) {
  e_ = rejected(std::move(e_), code, std::move(sentence));
  return true;
}

bool GraspEvaluation::reject(const char* code, std::string sentence,
                             std::initializer_list<std::size_t> blockers) {
  for (std::size_t object : blockers) {
    if (object != targetIndex_ && object != sceneTarget_) e_.blockers.push_back(object);
  }
  std::sort(e_.blockers.begin(), e_.blockers.end());
  e_.blockers.erase(std::unique(e_.blockers.begin(), e_.blockers.end()), e_.blockers.end());
  return reject(code, std::move(sentence));
}

bool GraspEvaluation::objectNotMoved() {
  const std::size_t object = e_.action.candidate.object;
  const std::string& name = scene_.objects[object].name;
  for (std::size_t k = 0; k < context_.samplesOf(object).size(); ++k) {
    const MovingSample* m = findMoving(object, k);
    for (std::size_t p = 0; p < pressures_.size(); ++p) {
      if (!admits(object, k, p)) continue;
      if (m == nullptr) {
        return reject(reason::kObjectNotMoved,
                      fmt::format("the hand does not touch '{}' within {:.3f} m{}", name, d_,
                                  sampleSuffix(k)));
      }
      if (!m->moved[p]) {
        return reject(reason::kObjectNotMoved,
                      fmt::format("'{}' does not move within {:.3f} m (pressure {}{})", name, d_,
                                  toString(pressures_[p]), sampleSuffix(k)));
      }
    }
  }
  return false;
}

bool GraspEvaluation::somethingBetweenFingers() {
  const Pose2 X_WH1 = advanced(X_WH0_, d_);
  const auto* g = scene_.hand.gripper();
  const RoundedConvex closing = RoundedConvex::fromShape(
      Box(Vec2(g->fingerLength, g->opening)), X_WH1 * Pose2(0.5 * g->fingerLength, 0.0, 0.0));
  context_.staticGrid().query(closing.bounds(), ids_);
  for (int id : ids_) {
    if (id >= context_.obstacleCount()) continue;
    if (overlapsDeeperThan(context_.obstacleRegion(static_cast<std::size_t>(id)), closing,
                           kPredictionOverlapTolerance)) {
      return reject(reason::kHandBlocked,
                    fmt::format("'{}' stands between the fingers where they close",
                                scene_.obstacles[static_cast<std::size_t>(id)].name));
    }
  }
  RoundedConvex movedRegion;  // reused: a region is 1 kB
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    if (i == targetIndex_) continue;
    for (std::size_t k = 0; k < context_.samplesOf(i).size(); ++k) {
      for (std::size_t p = 0; p < pressures_.size(); ++p) {
        if (!admits(i, k, p)) continue;
        auto mover = std::find_if(moving_.begin(), moving_.end(), [&](const MovingSample& m) {
          return m.object == i && m.sample == k;
        });
        auto endsBetween = [&]() {
          if (mover == moving_.end()) {
            return overlapsDeeperThan(context_.objectRegion(i, k), closing,
                                      kPredictionOverlapTolerance);
          }
          mover->trajectories[p].regionAt(d_, context_.objectOutline(i), movedRegion);
          return overlapsDeeperThan(movedRegion, closing, kPredictionOverlapTolerance);
        };
        bool between = endsBetween();
        if (between && mover != moving_.end() && mover->trajectories[p].bounded()) {
          if (refine(static_cast<std::size_t>(mover - moving_.begin()), p)) return true;
          between = endsBetween();
        }
        if (between) {
          return reject(
              reason::kHandBlocked,
              fmt::format("'{}' ends between the fingers with the target (pressure {}{})",
                          scene_.objects[i].name, toString(pressures_[p]), sampleSuffix(k)),
              {i});
        }
      }
    }
  }
  return false;
}

const MovingSample* GraspEvaluation::findMoving(std::size_t object, std::size_t sample) const {
  for (const auto& m : moving_) {
    if (m.object == object && m.sample == sample) return &m;
  }
  return nullptr;
}

void GraspEvaluation::predictNextState() {
  const SceneState& now = context_.state();
  SceneState next;
  next.targetHeld = kind_ == ActionKind::kGrasp;
  next.objects.resize(now.objects.size());
  for (std::size_t i = 0; i < now.objects.size(); ++i) {
    for (std::size_t k = 0; k < now.objects[i].size(); ++k) {
      const PoseSample& sample = now.objects[i][k];
      const MovingSample* m = findMoving(i, k);
      const bool moves =
          m != nullptr && std::find(m->moved.begin(), m->moved.end(), true) != m->moved.end();
      if (!moves) {  // stays where it is, under whichever distribution holds
        next.objects[i].push_back(sample);
        continue;
      }
      // One outcome per distribution it admits, committed to it.
      for (std::size_t p = 0; p < pressures_.size(); ++p) {
        if (!m->admitted[p]) continue;
        next.objects[i].push_back({m->trajectories[p].at(d_), pressures_[p]});
      }
    }
  }
  e_.next = std::move(next);
}

void GraspEvaluation::reportPredictions() {
  const double step = policy_.trajectoryStep;
  const int steps = static_cast<int>(std::ceil(d_ / step - 1e-9));
  const SceneState& state = context_.state();
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    for (std::size_t p = 0; p < pressures_.size(); ++p) {
      // The object's nominal pose under this distribution (none: every sample rests with another).
      const auto nominal = state.nominalSample(i, pressures_[p]);
      if (!nominal) continue;
      const MovingSample* m = findMoving(i, *nominal);
      ObjectOutcome outcome;
      outcome.name = scene_.objects[i].name;
      outcome.pressure = pressures_[p];
      outcome.initial = sampleOf(i, *nominal);
      outcome.final = m ? m->trajectories[p].at(d_) : outcome.initial;
      outcome.moved =
          m != nullptr &&
          ((outcome.final.translation() - outcome.initial.translation()).norm() > 1e-9 ||
           std::abs(wrapAngle(outcome.final.yaw() - outcome.initial.yaw())) > 1e-9);
      if (outcome.moved) {
        for (int k = 0; k <= steps; ++k) {
          outcome.path.push_back(m->trajectories[p].at(std::min(d_, k * step)));
        }
      }
      e_.action.predicted.push_back(std::move(outcome));
    }
  }
}

}  // namespace clutterplan::detail
