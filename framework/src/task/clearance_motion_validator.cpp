#include "clearance_motion_validator.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>

#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/planning/hand_clearance.hpp"

namespace ob = ompl::base;

namespace clutterplan::detail {
namespace {

// Distances this close to the clearance are decided by handKeepsClearance itself, so that the
// answer never rests on rounding.
constexpr double kTie = 1e-9;
// The farthest handClearance looks beyond the clearance [m]: a larger excess would skip more
// states but costs more footprints to measure.
constexpr double kMostExcess = 0.05;

struct Planar {
  double x, y, yaw;
};

Planar planarOf(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return {s->getX(), s->getY(), s->getYaw()};
}

}  // namespace

double handReach(const PlanningContext& context) {
  double reach = 0.0;
  for (const auto& part : context.handOutlines()) {
    const Aabb b = part.outline.placed(part.X_HS).bounds();
    reach = std::max({reach, b.min.norm(), b.max.norm(), Vec2(b.min.x(), b.max.y()).norm(),
                      Vec2(b.max.x(), b.min.y()).norm()});
  }
  return reach;
}

ClearanceMotionValidator::ClearanceMotionValidator(const ob::SpaceInformationPtr& si,
                                                   const PlanningContext& context, double clearance,
                                                   const WorldRect& bounds, double reach)
    : ob::MotionValidator(si),
      context_(context),
      clearance_(clearance),
      bounds_(bounds),
      reach_(reach),
      discrete_(si) {}

bool ClearanceMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  if (!si_->isValid(s2)) {
    ++invalid_;
    return false;
  }
  const ob::StateSpace& space = *si_->getStateSpace();
  const int n = static_cast<int>(space.validSegmentCount(s1, s2));
  // How far any point of the hand moves between two poses: the translation, plus the reach
  // times the turn (the way SE(2) interpolates: straight, and the shorter turn).
  auto moved = [&](const Planar& a, const Planar& b) {
    return std::hypot(b.x - a.x, b.y - a.y) + reach_ * std::abs(wrapAngle(b.yaw - a.yaw));
  };
  const Planar last = planarOf(s2);
  // The last pose measured and how far beyond the clearance the hand is there (none yet: s1 is
  // only assumed valid, so it is measured like the others).
  Planar anchor = planarOf(s1);
  double excess = -1.0;
  auto measure = [&](const Planar& at) {
    const Pose2 X(at.x, at.y, at.yaw);
    const double upTo = clearance_ + std::min(moved(at, last), kMostExcess);
    const double d = handClearance(context_, X, upTo).distance;
    if (std::abs(d - clearance_) <= kTie) {
      return handKeepsClearance(context_, X, clearance_) ? 0.0 : -1.0;
    }
    return d - clearance_;
  };
  if (bounds_.contains(Vec2(anchor.x, anchor.y))) excess = measure(anchor);
  bool result = true;
  if (n >= 2) {
    ob::State* test = si_->allocState();
    for (int j = 1; j < n && result; ++j) {
      space.interpolate(s1, s2, static_cast<double>(j) / static_cast<double>(n), test);
      const Planar at = planarOf(test);
      if (!bounds_.contains(Vec2(at.x, at.y))) {
        result = false;
        break;
      }
      if (excess > 0.0 && moved(anchor, at) < excess - kTie) continue;  // cannot come closer
      excess = measure(at);
      if (excess < 0.0) result = false;
      anchor = at;
    }
    si_->freeState(test);
  }
  if (result) {
    ++valid_;
  } else {
    ++invalid_;
  }
  return result;
}

bool ClearanceMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                           std::pair<ob::State*, double>& lastValid) const {
  return discrete_.checkMotion(s1, s2, lastValid);
}

}  // namespace clutterplan::detail
