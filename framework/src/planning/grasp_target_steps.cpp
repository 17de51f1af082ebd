// Step 2 of the grasp evaluation and the closing checks: where the target becomes graspable, and
// whether the fingers, closing at d, hold it.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "clutterplan/mechanics/finger_closing.hpp"
#include "clutterplan/mechanics/limit_surface.hpp"
#include "grasp_evaluation.hpp"

namespace clutterplan::detail {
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
TargetAtClose targetAtClose(const PlanningContext& context, std::size_t held,
                            PressureDistribution pressure, const LazyPushResult& result,
                            const GraspRegion& graspRegion, double fitWidth) {
  const Scene& scene = context.scene();
  const SceneObject& target = scene.objects[held];
  const ShapeOutline& outline = context.objectOutline(held);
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
    pose = pose.translated(-closeTravel);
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

// A bounded prediction is graspable at travel s where every pose of its bound is (the grasp
// region is convex).
bool boundGraspableAt(const LazyPushResult& result, const GraspRegion& region, double s) {
  BoundPoses bound;
  const int n = result.boundsAt(s, bound);
  return std::all_of(bound.begin(), bound.begin() + n, [&](const Pose2& X_H0O) {
    return inGraspRegion(region, X_H0O.translated(Vec2(-s, 0.0)));
  });
}

// Why a pushed target never became graspable, where its last pose says: its centre of mass
// ends between the fingers but ahead of their tips (the target is too long along the approach to
// be held, however far it is pushed). Empty otherwise.
std::string notGraspableDetail(const LazyPushResult& result, const GraspRegion& region) {
  if (!result.moved || result.size() == 0) return "";
  const Pose2 X_H0O = result.pose(result.size() - 1);
  const double ahead = X_H0O.x() - result.finalTravel();  // of the palm's front face
  if (std::abs(X_H0O.y()) >= region.halfOpening || ahead <= region.fingertipX) return "";
  return fmt::format(
      "; its centre of mass stays {:.3f} m ahead of the palm, beyond the {:.3f} m "
      "the fingers reach: too long to hold along this approach",
      ahead, region.fingertipX);
}

}  // namespace

bool GraspEvaluation::closeOn(LazyPushResult& result, std::size_t k, std::size_t p, bool refined) {
  auto fails = [&](const TargetAtClose& a) { return !a.held || a.width > fitWidth_ || !a.closes; };
  TargetAtClose at =
      targetAtClose(context_, targetIndex_, pressures_[p], result, graspRegion_, fitWidth_);
  if (result.bounded && fails(at)) {
    result = predictPush(context_, e_.counts, targetIndex_, pressures_[p],
                         X_H0W_ * sampleOf(targetIndex_, k), exactly(toD_));
    ++e_.counts.refined;
    refined = true;
    at = targetAtClose(context_, targetIndex_, pressures_[p], result, graspRegion_, fitWidth_);
  }
  if (refined && fails(at) && dFromBounds_) {
    redo_ = true;
    return true;
  }
  e_.action.pushDistance = d_;  // where the fingers would have closed
  if (!at.held) {
    return reject(reason::kTargetNotGraspable,
                  fmt::format("target '{}' leaves the grasp region again before the fingers "
                              "close at {:.3f} m (pressure {}{})",
                              target_.name, d_, toString(pressures_[p]), sampleSuffix(k)));
  }
  if (at.width > fitWidth_) {
    return reject(reason::kTargetTooWide,
                  fmt::format("target '{}' is {:.3f} m across the fingers where they close, more "
                              "than the {:.3f} m opening less a {:.0f} mm margin (pressure {}{})",
                              target_.name, at.width, scene_.hand.gripper()->opening,
                              kClosingFitMargin * 1e3, toString(pressures_[p]), sampleSuffix(k)));
  }
  if (!at.closes) {
    return reject(
        reason::kTargetNotHeld,
        fmt::format("target '{}' is not held when the fingers close at {:.3f} m: {} "
                    "(pressure {}{})",
                    target_.name, d_, at.notHeld, toString(pressures_[p]), sampleSuffix(k)));
  }
  return false;
}

bool GraspEvaluation::pushDistanceToGrasp() {
  const std::size_t sampleCount = context_.samplesOf(targetIndex_).size();
  const std::size_t pressureCount = pressures_.size();
  // First where each sample becomes graspable under each pressure distribution (a push that
  // stops there is short and cheap); then the target's trajectory up to the longest of them.
  PushOptions untilGraspable;
  untilGraspable.distance = policy_.maxPushDistance;
  untilGraspable.stopWhenGraspable = true;
  untilGraspable.allowBounded = lookups_.bounded && !lookups_.exactTravels;
  std::vector<LazyPushResult> firstPass(sampleCount * pressureCount);
  for (std::size_t k = 0; k < sampleCount; ++k) {
    const Pose2 X_H0O = X_H0W_ * sampleOf(targetIndex_, k);
    for (std::size_t p = 0; p < pressureCount; ++p) {
      if (!admits(targetIndex_, k, p)) continue;
      const PressureDistribution pressure = pressures_[p];
      const std::size_t slot = k * pressureCount + p;
      auto& travels = *lookups_.travels;
      LazyPushResult result =
          lookups_.exactTravels && slot < travels.size() && travels[slot]
              ? *travels[slot]
              : predictPush(context_, e_.counts, targetIndex_, pressure, X_H0O, untilGraspable);
      std::optional<double> graspable = result.graspableTravel;
      if (result.bounded && graspable) {
        if (!boundGraspableAt(result, graspRegion_, *graspable)) {
          result = predictPush(context_, e_.counts, targetIndex_, pressure, X_H0O,
                               exactly(untilGraspable));
          ++e_.counts.refined;
          graspable = result.graspableTravel;
        }
      }
      if (!lookups_.exactTravels && !result.bounded && result.fallbackReason != nullptr) {
        travels.resize(sampleCount * pressureCount);
        travels[slot] = result;
      }
      if (!graspable) {
        return reject(reason::kTargetNotGraspable,
                      fmt::format("target '{}' does not become graspable within {:.2f} m "
                                  "(pressure {}{}){}",
                                  target_.name, policy_.maxPushDistance, toString(pressure),
                                  sampleSuffix(k), notGraspableDetail(result, graspRegion_)));
      }
      // A bound's travel is where the last of its rows becomes graspable, so the engine's is
      // no later: d is the engine's unless a bound alone sets it.
      if (*graspable > d_) {
        dFromBounds_ = result.bounded;
      } else if (*graspable == d_) {
        dFromBounds_ = dFromBounds_ && result.bounded;
      }
      d_ = std::max(d_, *graspable);
      firstPass[slot] = std::move(result);
    }
  }
  toD_.distance = std::max(d_, 1e-6);
  toD_.allowBounded = lookups_.bounded;
  toD_.findGraspableTravel = false;  // the fingers close at d: the pose there is what counts
  for (std::size_t k = 0; k < sampleCount; ++k) {
    MovingSample m{targetIndex_, k, {}, {}, {}};
    for (std::size_t p = 0; p < pressureCount; ++p) {
      m.admitted.push_back(admits(targetIndex_, k, p));
      if (!m.admitted.back()) {
        m.moved.push_back(false);
        m.trajectories.emplace_back(X_WH0_, standingStill(X_H0W_ * sampleOf(targetIndex_, k)));
        continue;
      }
      LazyPushResult& result = firstPass[k * pressureCount + p];
      // Graspable once is not enough: pushed on to d (for another sample or pressure) the
      // target may slide or turn out past the fingertips again; the fingers close at d. The
      // predictions that set d are checked too: a lookup's graspable travel is where its own
      // pose is graspable, so they pass unless the model is inconsistent.
      if (result.finalTravel() < d_) {
        result = predictPush(context_, e_.counts, targetIndex_, pressures_[p],
                             X_H0W_ * sampleOf(targetIndex_, k), toD_);
      }
      if (closeOn(result, k, p, false)) return true;
      m.moved.push_back(result.moved);
      m.trajectories.emplace_back(X_WH0_, std::move(result));
    }
    moving_.push_back(std::move(m));
  }
  return false;
}

bool GraspEvaluation::distanceToStandingTarget() {
  for (const auto& sample : context_.samplesOf(targetIndex_)) {
    const Vec2 com_H = X_H0W_ * sample.translation();
    if (std::abs(com_H.y()) >= graspRegion_.halfOpening) {
      return reject(reason::kTargetNotGraspable,
                    fmt::format("target '{}' is not between the fingers ({:.3f} m off the hand's "
                                "axis, the opening allows {:.3f} m)",
                                target_.name, std::abs(com_H.y()), graspRegion_.halfOpening));
    }
    d_ = std::max(d_, com_H.x() - graspRegion_.fingertipX + kPredictionOverlapTolerance);
  }
  d_ = std::max(d_, 0.0);
  return false;
}

bool GraspEvaluation::standingTargetNotHeld() {
  for (std::size_t k = 0; k < context_.samplesOf(targetIndex_).size(); ++k) {
    const Pose2 X_HO = X_H0W_ * sampleOf(targetIndex_, k);
    const double width = widthAcrossFingers(context_.objectOutline(targetIndex_), X_HO);
    if (width > fitWidth_) {
      return reject(
          reason::kTargetTooWide,
          fmt::format("target '{}' is {:.3f} m across the fingers where they close, "
                      "more than the {:.3f} m opening less a {:.0f} mm margin "
                      "(pressure {}{})",
                      target_.name, width, scene_.hand.gripper()->opening, kClosingFitMargin * 1e3,
                      toString(pressures_.front()), sampleSuffix(k)));
    }
    for (std::size_t p = 0; p < pressures_.size(); ++p) {
      if (!admits(targetIndex_, k, p)) continue;
      const PressureDistribution pressure = pressures_[p];
      const FingerClosing closing =
          closeFingersOn(scene_.hand, target_.shape, limitSurfaceRadius(target_.shape, pressure),
                         scene_.frictionFor(target_), X_HO.translated(Vec2(-d_, 0.0)));
      if (!closing.held) {
        return reject(reason::kTargetNotHeld,
                      fmt::format("target '{}' is not held when the fingers close: {} "
                                  "(pressure {}{})",
                                  target_.name, closing.why, toString(pressure), sampleSuffix(k)));
      }
    }
  }
  return false;
}

}  // namespace clutterplan::detail
