#include "clutterplan/planning/pick_place_evaluator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "clutterplan/core/error.hpp"
#include "clutterplan/planning/hand_clearance.hpp"
#include "clutterplan/planning/push_evaluator.hpp"
#include "clutterplan/scene/task_defaults.hpp"
#include "grasp_evaluation.hpp"

namespace clutterplan {
namespace {

// The termination condition is polled every this many place positions.
constexpr std::size_t kPositionsPerPoll = 32;

// The centres of a grid of `step` over [lo, hi], centred in it (one at the middle if it is
// narrower than a step).
std::vector<double> gridOver(double lo, double hi, double step) {
  const int n = static_cast<int>(std::floor((hi - lo) / step + 1e-9)) + 1;
  const double first = lo + 0.5 * ((hi - lo) - (n - 1) * step);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(first + i * step);
  return out;
}

// Where the held object's samples (X_HO, in the hand frame) may be set down with the hand at
// yaw `yaw`: the first of the region's grid positions, nearest to `from` first, at which every
// sample lies inside the region keeping the clearance from everything, and the open hand around
// it keeps it too. Returns the hand pose, or nullopt.
std::optional<Pose2> freePlacePose(const PlanningContext& after, std::size_t held,
                                   const std::vector<Pose2>& X_HO, double yaw,
                                   const WorldRect& region, const Vec2& from,
                                   const PickPlacePolicy& policy,
                                   const TerminationCondition& stop) {
  std::vector<Vec2> positions;
  for (double x : gridOver(region.min.x(), region.max.x(), policy.placeStep)) {
    for (double y : gridOver(region.min.y(), region.max.y(), policy.placeStep)) {
      positions.emplace_back(x, y);
    }
  }
  std::stable_sort(positions.begin(), positions.end(), [&](const Vec2& a, const Vec2& b) {
    return (a - from).squaredNorm() < (b - from).squaredNorm();
  });
  const ShapeOutline& outline = after.objectOutline(held);
  const Pose2 turn(0.0, 0.0, yaw);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (i % kPositionsPerPoll == 0 && stop()) return std::nullopt;
    // The nominal sample's centre of mass on the position.
    const Pose2 X_WH(positions[i] - turn.rotate(X_HO.front().translation()), yaw);
    const bool fits = std::all_of(X_HO.begin(), X_HO.end(), [&](const Pose2& X) {
      const RoundedConvex placed = outline.placed(X_WH * X);
      const Aabb box = placed.bounds();
      return region.contains(box.min) && region.contains(box.max) &&
             footprintClearance(after, placed, policy.placeClearance, held).distance >=
                 policy.placeClearance;
    });
    if (fits &&
        handClearance(after, X_WH, policy.placeClearance, held).distance >= policy.placeClearance) {
      return X_WH;
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<ParameterDecl> pickPlaceParameters() {
  return {
      ParameterDecl::real("max_push_distance", 0.5, 0.01, 2.0,
                          "longest push of the pick, and longest back-up to its start pose [m]"),
      ParameterDecl::real("place_step", 0.02, 0.005, 0.2,
                          "grid over the place region on which set-down positions are tried "
                          "[m]"),
      ParameterDecl::real("place_clearance", 0.005, 0.0, 0.05,
                          "distance the set-down object and the open hand keep from "
                          "everything [m]")};
}

PickPlacePolicy pickPlacePolicyFrom(const ParameterSet& parameters) {
  PickPlacePolicy policy;
  policy.grasp.targetMayMove = true;  // the object picked is pushed into the hand
  policy.grasp.othersMayMove = true;
  policy.grasp.maxPushDistance = parameters.getDouble("max_push_distance");
  policy.grasp.boundedLookups = false;
  policy.placeStep = parameters.getDouble("place_step");
  policy.placeClearance = parameters.getDouble("place_clearance");
  return policy;
}

std::vector<ActionCandidate> pickCandidates(const Scene& scene) {
  return pushCandidates(scene, {0.0});
}

ActionOutcome evaluatePickPlace(const PlanningContext& context, const ActionCandidate& candidate,
                                const PickPlacePolicy& policy, const EvaluationRequest& request) {
  const Scene& scene = context.scene();
  const std::size_t held = candidate.object;
  if (held >= scene.objects.size() || held == context.targetIndex()) {
    throw InvalidArgument(fmt::format(
        "a pick-and-place acts on an object other than the target, not on object {}", held));
  }
  // Where the object is set down rests on the pick's predictions: always exact ones.
  const EvaluationRequest exact{request.stop, true, request.pushClearance};
  ActionOutcome e = detail::evaluateGraspOf(context, candidate, policy.grasp, exact,
                                            detail::ActionKind::kPickUp, held);
  if (!e.feasible) {
    e.next.reset();
    return e;
  }
  SceneState next = std::move(*e.next);
  e.next.reset();
  // The held object's samples in the hand where the fingers close; it leaves the plane.
  const Pose2 X_H1W = e.action.X_WH_end().inverse();
  std::vector<Pose2> X_HO;
  for (const auto& sample : next.objects[held]) X_HO.push_back(X_H1W * sample.X_WO);
  const PlanningContext after(scene, next, context.sharedPushModel());
  const WorldRect region = placeRegionOf(scene);
  const auto X_WH_place =
      freePlacePose(after, held, X_HO, e.action.X_WH_end().yaw(), region,
                    next.objects[held].front().X_WO.translation(), policy, request.stop);
  if (request.stop()) return detail::budgetExhausted(std::move(e));
  if (!X_WH_place) {
    return detail::rejected(
        std::move(e), reason::kNoPlacePose,
        fmt::format("no free pose for '{}' in the place region [{:.3f}, {:.3f}]–[{:.3f}, {:.3f}] "
                    "(every sample, with the open hand around it, {:.0f} mm clear)",
                    scene.objects[held].name, region.min.x(), region.min.y(), region.max.x(),
                    region.max.y(), policy.placeClearance * 1e3));
  }
  e.action.X_WH_place = *X_WH_place;
  if (request.predictNextState) {
    for (std::size_t k = 0; k < X_HO.size(); ++k) {
      next.objects[held][k].X_WO = *X_WH_place * X_HO[k];
    }
    e.next = std::move(next);
  }
  return e;
}

PickPlacePrimitive::PickPlacePrimitive(const PrimitiveInfo& info) : ActionPrimitive(info) {
  const PrimitiveCapabilities& c = info.capabilities;
  if (c.graspsTarget || c.actsOn != ActsOn::kOtherObject || !c.placesObject) {
    throw InvalidArgument(
        "a pick-and-place primitive's capabilities must say it acts on other objects and places "
        "them");
  }
  setup(ParameterSet(pickPlaceParameters()));  // ready with the defaults
}

PickPlacePrimitive::~PickPlacePrimitive() = default;

std::vector<ParameterDecl> PickPlacePrimitive::parameters() const { return pickPlaceParameters(); }

std::vector<ActionCandidate> PickPlacePrimitive::candidates(const PlanningContext& context) const {
  return pickCandidates(context.scene());
}

ActionOutcome PickPlacePrimitive::evaluate(const PlanningContext& context,
                                           const ActionCandidate& candidate,
                                           const EvaluationRequest& request) const {
  return evaluatePickPlace(context, candidate, policy_, request);
}

void PickPlacePrimitive::configure(const ParameterSet& values) {
  policy_ = pickPlacePolicyFrom(values);
  policy_.grasp.othersMayMove = capabilities().movesOthers;
}

}  // namespace clutterplan
