#include "clutterplan/planning/push_evaluator.hpp"

#include <fmt/format.h>

#include <cmath>

#include "clutterplan/core/error.hpp"
#include "grasp_evaluation.hpp"

namespace clutterplan {

std::vector<ParameterDecl> pushParameters() {
  return {ParameterDecl::real("min_distance", 0.05, 0.005, 1.0, "shortest push [m]"),
          ParameterDecl::real("max_distance", 0.15, 0.005, 1.0, "longest push [m]"),
          ParameterDecl::real("distance_step", 0.05, 0.005, 1.0,
                              "step between the push distances tried [m]"),
          ParameterDecl::real("max_backup", 0.5, 0.01, 2.0,
                              "longest back-up from the object to a start pose [m]"),
          ParameterDecl::boolean("bounded_lookups", true,
                                 "as clutter_grasp's: decide with a bound over the push "
                                 "database's rows where a lookup is in doubt about a pose only")};
}

PushPolicy pushPolicyFrom(const ParameterSet& parameters) {
  PushPolicy policy;
  policy.maxBackup = parameters.getDouble("max_backup");
  policy.boundedLookups = parameters.getBool("bounded_lookups");
  return policy;
}

std::vector<double> pushDistancesFrom(const ParameterSet& parameters) {
  const double from = parameters.getDouble("min_distance");
  const double to = parameters.getDouble("max_distance");
  const double step = parameters.getDouble("distance_step");
  if (to < from) {
    throw InvalidArgument(
        fmt::format("push max_distance ({:g} m) is shorter than min_distance ({:g} m)", to, from));
  }
  // Each value computed from its index (not by accumulating), so 0.15 is 0.15.
  std::vector<double> out;
  const int count = static_cast<int>(std::floor((to - from) / step + 1e-9)) + 1;
  for (int i = 0; i < count; ++i) out.push_back(std::round((from + i * step) * 1e9) / 1e9);
  return out;
}

std::vector<ActionCandidate> pushCandidates(const Scene& scene,
                                            const std::vector<double>& distances) {
  std::vector<ActionCandidate> out;
  const std::size_t target = scene.targetIndex();
  const auto approaches = scene.planner.approachDeg.values();
  const auto offsets = scene.planner.lateralOffset.values();
  for (std::size_t object = 0; object < scene.objects.size(); ++object) {
    if (object == target) continue;
    for (double approach : approaches) {
      for (double offset : offsets) {
        for (double distance : distances) {
          out.push_back({static_cast<int>(out.size()), approach, offset, object, distance});
        }
      }
    }
  }
  return out;
}

ActionOutcome evaluatePush(const PlanningContext& context, const ActionCandidate& candidate,
                           const PushPolicy& policy, const EvaluationRequest& request) {
  ActionOutcome e;
  e.action.candidate = candidate;
  const Scene& scene = context.scene();
  if (candidate.object >= scene.objects.size() || candidate.object == context.targetIndex()) {
    throw InvalidArgument(
        fmt::format("a push acts on an object other than the target, not on "
                    "object {}",
                    candidate.object));
  }
  if (!(candidate.distance > 0.0) || !std::isfinite(candidate.distance)) {
    throw InvalidArgument(fmt::format("a push needs a distance > 0, got {}", candidate.distance));
  }
  if (request.stop()) return detail::budgetExhausted(std::move(e));
  const auto start = startPoseOn(context, candidate.object, candidate, policy.maxBackup);
  if (!start) {
    return detail::rejected(std::move(e), reason::kNoStartPose,
                            fmt::format("no collision-free start pose within {:.2f} m of '{}'",
                                        policy.maxBackup, scene.objects[candidate.object].name));
  }
  e.action.X_WH_start = *start;
  if (candidate.backOff > 0.0) {  // the hand travels as far as it started behind the contact
    ActionCandidate atContact = candidate;
    atContact.backOff = 0.0;
    if (const auto contact = startPoseOn(context, candidate.object, atContact, policy.maxBackup)) {
      e.action.candidate.backOff = (contact->translation() - start->translation()).norm();
    }
  }
  // The grasp's checks with what a push lets move: other objects, never the target.
  GraspPolicy checks;
  checks.targetMayMove = false;
  checks.othersMayMove = true;
  checks.maxPushDistance = policy.maxBackup;
  checks.trajectoryStep = policy.trajectoryStep;
  checks.boundedLookups = policy.boundedLookups && !request.predictNextState;
  checks.pushClearance = request.pushClearance;
  std::vector<std::optional<LazyPushResult>> travels;
  const detail::PassLookups lookups{checks.boundedLookups, false, &travels};
  const GraspRegion none{0.0, 0.0};  // a push never asks where the fingers would hold
  return detail::GraspEvaluation(detail::ActionKind::kPush, context, checks, none, lookups,
                                 request.predictNextState)
      .run(std::move(e));
}

PushPrimitive::PushPrimitive(const PrimitiveInfo& info) : ActionPrimitive(info) {
  if (info.capabilities.graspsTarget || info.capabilities.actsOn != ActsOn::kOtherObject) {
    throw InvalidArgument("a push primitive's capabilities must say it acts on other objects");
  }
  setup(ParameterSet(pushParameters()));  // ready with the defaults
}

PushPrimitive::~PushPrimitive() = default;

std::vector<ParameterDecl> PushPrimitive::parameters() const { return pushParameters(); }

std::vector<ActionCandidate> PushPrimitive::candidates(const PlanningContext& context) const {
  return pushCandidates(context.scene(), distances_);
}

ActionOutcome PushPrimitive::evaluate(const PlanningContext& context,
                                      const ActionCandidate& candidate,
                                      const EvaluationRequest& request) const {
  return evaluatePush(context, candidate, policy_, request);
}

void PushPrimitive::configure(const ParameterSet& values) {
  policy_ = pushPolicyFrom(values);
  distances_ = pushDistancesFrom(values);
}

}  // namespace clutterplan
