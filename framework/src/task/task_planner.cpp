#include "clutterplan/task/task_planner.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

#include "blocker_order.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/core/seed.hpp"
#include "clutterplan/planning/hand_clearance.hpp"
#include "clutterplan/planning/planner.hpp"
#include "clutterplan/task/transit.hpp"
#include "search_order.hpp"

namespace clutterplan {
namespace {

// The hand may sink this far into a predicted footprint within kTouchingEnd of an action's start
// and while it backs out of a push (predictions and start poses touch within about a tenth of
// this).
constexpr double kSinkTolerance = 1e-3;
constexpr double kStraightStep = 0.002;  // the straight approach and back-out, checked every [m]
constexpr double kMaxApproach = 0.15;    // longest straight approach to a start pose [m]
constexpr double kMaxBackOut = 0.30;     // longest back-out after a push [m]
// Starting an action from outside: a back-off of up to 40 cm, searched every 2 cm, to a pose
// with a free corridor of 10 cm behind it.
constexpr double kMaxBackOffFromOutside = 0.40;
constexpr double kCorridorStep = 0.02;
constexpr double kCorridor = 0.10;
// Blockers tried per one moved: the most blocking are tried first, until blockersPerState of
// them have a successor (many cannot be moved, or not reached).
constexpr int kBlockersTriedPerMoved = 3;
// Rounds of a state's grasp test (each up to graspsPerState feasible grasps the hand is sent to).
constexpr int kGraspRounds = 3;
// Feasible actions on a blocker found per one kept as a successor: the kept ones are those that
// take it farthest from the target.
constexpr int kConsideredPerKept = 3;
// Feasible actions on a blocker kept as successors of the initial state, at least.
constexpr int kRootActionsPerBlocker = 3;

Pose2 advanced(const Pose2& X_WH, double s) { return X_WH.translated(s * X_WH.xAxis()); }

// The first distance s ∈ (0, longest] behind X_WH (along its −x) where the hand keeps the
// clearance, with the hand overlapping nothing on the way but by kSinkTolerance within `sinking`
// of X_WH; nullopt if there is none.
std::optional<double> clearBehind(const PlanningContext& context, const Pose2& X_WH,
                                  double clearance, const WorldRect& bounds, double longest,
                                  double sinking) {
  for (int i = 1; i * kStraightStep <= longest + 1e-12; ++i) {
    const double s = i * kStraightStep;
    const Pose2 X = advanced(X_WH, -s);
    if (handOverlaps(context, X, s <= sinking + 1e-12 ? kSinkTolerance : 0.0)) {
      return std::nullopt;
    }
    if (handIsClear(context, X, clearance, bounds)) return s;
  }
  return std::nullopt;
}

// The objects (scene indices, ascending, the target left out) within `clearance` of the hand
// swept straight back along its approach from X_WH_start until its origin leaves `bounds`: what
// lies between the outside and an action's start. nullopt if an obstacle is in that way.
std::optional<std::vector<std::size_t>> inTheCorridor(const PlanningContext& context,
                                                      const Pose2& X_WH_start, double clearance,
                                                      const WorldRect& bounds) {
  const Vec2 p = X_WH_start.translation();
  const Vec2 back = -X_WH_start.xAxis();
  double exit = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    if (back[axis] > 1e-12) exit = std::min(exit, (bounds.max[axis] - p[axis]) / back[axis]);
    if (back[axis] < -1e-12) exit = std::min(exit, (bounds.min[axis] - p[axis]) / back[axis]);
  }
  // How far back the origin leaves the bounds.
  const double length = std::isfinite(exit) ? std::max(0.0, exit) : 0.0;
  std::vector<RoundedConvex> swept;
  Aabb box;
  for (const auto& part : context.handOutlines()) {
    swept.push_back(
        RoundedConvex::swept(part.outline.placed(X_WH_start * part.X_HS), length * back));
    box.extend(swept.back().bounds());
  }
  box.min -= Vec2::Constant(clearance);
  box.max += Vec2::Constant(clearance);
  // Obstacles (ids below obstacleCount) and the regions around every object's samples, nearby.
  std::vector<int> ids;
  context.objectGrid().query(box, ids);
  std::vector<std::size_t> out;
  for (int id : ids) {
    if (id < context.obstacleCount()) {
      const RoundedConvex& obstacle = context.obstacleRegion(static_cast<std::size_t>(id));
      for (const RoundedConvex& s : swept) {
        if (overlapsDeeperThan(s, obstacle, 1e-3)) return std::nullopt;
      }
      continue;
    }
    const auto i = static_cast<std::size_t>(id - context.obstacleCount());
    if (i == context.targetIndex()) continue;
    for (const RoundedConvex& s : swept) {
      if (separation(s, context.objectHull(i)) < clearance) {
        out.push_back(i);
        break;
      }
    }
  }
  return out;
}

void sortUnique(std::vector<std::size_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

bool samePoses(const std::vector<PoseSample>& a, const std::vector<PoseSample>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if ((a[k].X_WO.translation() - b[k].X_WO.translation()).norm() > 0.0 ||
        a[k].X_WO.yaw() != b[k].X_WO.yaw() || a[k].pressure != b[k].pressure) {
      return false;
    }
  }
  return true;
}

struct Node {
  long id = 0;
  SceneState state;
  std::vector<TaskStep> steps;
  double travel = 0.0;    // hand travel so far [m]
  Pose2 X_WH;             // where the hand is
  bool backedOut = true;  // false: the last push's back-out is still to be found (in `state`)
  /// Objects still to be moved out of the way, estimated (toClear()): orders the search.
  int toClear = 0;
  /// Grasp candidates (by index) the last action's object was blocking: tried first.
  std::vector<int> tryFirst;
  /// Per grasp primitive, candidates (by index, ascending) rejected for reasons of the target and
  /// the obstacles alone: while the target stays where it is, they stay rejected.
  std::map<std::string, std::vector<int>> settled;
};

// The open states' order (detail::expandedAfter).
struct Later {
  static detail::StateRank rank(const Node& n) {
    return {n.toClear, n.steps.size(), n.travel, n.id};
  }
  bool operator()(const std::shared_ptr<Node>& a, const std::shared_ptr<Node>& b) const {
    return detail::expandedAfter(rank(*a), rank(*b));
  }
};

// A grasp of the target tried in a state, with what was in its way.
struct GraspWay {
  Pose2 X_WH_start;
  std::vector<std::size_t> blockers;  // the evaluation's (rejected) or the way's (unreachable)
};

// What one state's grasp test found.
struct GoalTest {
  std::vector<GraspWay> ways;  // the grasps that movable objects block
  std::optional<TaskStep> grasp;
  std::map<std::string, std::vector<int>> settled;  // Node::settled, with this test's
  std::optional<SceneState> predicted;
  std::map<std::size_t, std::vector<int>> blockedBy;  // object → grasp candidates it blocks
  std::map<std::string, int> rejections;
  int candidates = 0;
  int blocked = 0;    // rejected grasps that name a movable object
  int noTransit = 0;  // feasible grasps the hand cannot reach
};

class Search {
 public:
  Search(const Scene& scene, const std::vector<std::shared_ptr<const ActionPrimitive>>& primitives,
         std::shared_ptr<const ObjectPushModel> model, const TaskRequest& request)
      : scene_(scene),
        model_(std::move(model)),
        request_(request),
        stop_(TerminationCondition::either(request.stop,
                                           TerminationCondition::after(request.timeBudgetS))) {
    for (const auto& p : primitives) {
      if (!p || !p->isSetup()) {
        throw InvalidArgument("the task planner's primitives must be set up");
      }
      (p->capabilities().graspsTarget ? grasps_ : movers_).push_back(p);
    }
    if (grasps_.empty()) {
      throw InvalidArgument("the task planner needs a primitive that grasps the target");
    }
    if (request.maxActions < 1) throw InvalidArgument("maxActions must be at least 1");
  }

  TaskResult run() {
    const auto t0 = std::chrono::steady_clock::now();
    auto root = std::make_shared<Node>();
    root->id = nextId_++;
    root->state = SceneState::initial(scene_);
    root->X_WH = request_.X_WH_rest;
    open_.push(root);
    auto seconds = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    while (!open_.empty()) {
      // Refining spends at most as many states again as the first plan took.
      if (best_ && result_.nodesExpanded >= 2 * result_.nodesToFirstPlan) break;
      if (stop_() || result_.nodesExpanded >= request_.nodeBudget) {
        result_.terminated = true;
        break;
      }
      auto node = open_.top();
      open_.pop();
      if (best_ && !mayImprove(*node)) continue;
      ++result_.nodesExpanded;
      const bool hadPlan = best_.has_value();
      expand(node);
      if (best_ && !hadPlan) {
        result_.timeToFirstPlanS = seconds();
        result_.nodesToFirstPlan = result_.nodesExpanded;
      }
      if (best_ && !request_.refineTravel) break;
    }
    result_.plan = std::move(best_);
    if (!result_.plan) explain();
    result_.planningTimeS = seconds();
    return std::move(result_);
  }

 private:
  // A state with fewer actions than the best plan's may still give a plan with fewer actions,
  // one of its depth a plan with less travel.
  bool mayImprove(const Node& node) const {
    return node.steps.size() + 1 < best_->steps.size() ||
           (node.steps.size() + 1 == best_->steps.size() && node.travel < best_->handTravel);
  }

  void expand(const std::shared_ptr<Node>& node) {
    const PlanningContext context(scene_, node->state, model_);
    const WorldRect bounds = transitBounds(context, {request_.X_WH_rest, node->X_WH});
    if (!node->backedOut && !backOut(*node, context, bounds)) return;
    GoalTest goal = testGoal(*node, context, bounds);
    spdlog::debug(
        "task: state {} after {} action{} ({} more estimated), travel {:.3f} m: {}, {} grasps "
        "blocked by {} object{}",
        node->id, node->steps.size(), node->steps.size() == 1 ? "" : "s", node->toClear,
        node->travel,
        goal.grasp ? "a grasp" : fmt::format("no grasp ({} unreachable)", goal.noTransit),
        goal.blocked, goal.blockedBy.size(), goal.blockedBy.size() == 1 ? "" : "s");
    if (node->steps.empty()) root_ = goal;
    if (goal.grasp) {
      TaskPlan plan;
      plan.steps = node->steps;
      plan.steps.push_back(std::move(*goal.grasp));
      plan.handTravel = node->travel + plan.steps.back().travel();
      plan.predicted = std::move(*goal.predicted);
      if (!best_ || plan.steps.size() < best_->steps.size() ||
          (plan.steps.size() == best_->steps.size() && plan.handTravel < best_->handTravel)) {
        best_ = std::move(plan);
      }
      return;
    }
    if (!node->steps.empty() &&
        (!partial_ || goal.blocked < partialBlocked_ ||
         (goal.blocked == partialBlocked_ && node->steps.size() < partial_->size()))) {
      partial_ = node->steps;
      partialBlocked_ = goal.blocked;
    }
    if (best_ || static_cast<int>(node->steps.size()) + 2 > request_.maxActions) return;
    addSuccessors(node, context, bounds, goal);
  }

  // After a push, the hand backs out along its approach until it keeps the clearance.
  bool backOut(Node& node, const PlanningContext& context, const WorldRect& bounds) {
    TaskStep& last = node.steps.back();
    const auto s = clearBehind(context, last.action.X_WH_end(), request_.transitClearance, bounds,
                               kMaxBackOut, kMaxBackOut);
    if (!s) {
      ++reports_[last.action.candidate.object].tried[last.action.primitive].noTransit;
      return false;
    }
    last.backOut = *s;
    node.travel += *s;
    node.X_WH = last.X_WH_after();
    node.backedOut = true;
    return true;
  }

  // The hand's way from where it is to an action's start: a transit to a pose behind the start
  // that keeps the clearance, then straight along the approach. Without one, `blockers` are the
  // objects in the straight line's way.
  struct Way {
    std::optional<std::vector<Pose2>> waypoints;
    std::vector<std::size_t> blockers;
  };
  Way wayTo(const Node& node, const PlanningContext& context, const WorldRect& bounds,
            const Pose2& X_WH_start) {
    Way out;
    const auto approach = clearBehind(context, X_WH_start, request_.transitClearance, bounds,
                                      kMaxApproach, kTouchingEnd);
    const Pose2 X_WH_goal = advanced(X_WH_start, -approach.value_or(0.0));
    if (approach) {
      TransitRequest transit;
      transit.X_WH_from = node.X_WH;
      transit.X_WH_to = X_WH_goal;
      transit.clearance = request_.transitClearance;
      transit.bounds = bounds;
      transit.seed =
          mixSeed(mixSeed(request_.seed, static_cast<std::uint64_t>(node.id)), transitCount_++);
      transit.maxIterations = request_.transitIterations;
      transit.stop = stop_;
      Transit found = planTransit(context, transit);
      if (found.found) {
        found.waypoints.push_back(X_WH_start);
        out.waypoints = std::move(found.waypoints);
        return out;
      }
    }
    out.blockers = objectsInTheWay(context, node.X_WH, X_WH_goal);
    return out;
  }

  // Objects the hand comes within the clearance of on the straight motion between two poses
  // (every centimetre), the target left out.
  std::vector<std::size_t> objectsInTheWay(const PlanningContext& context, const Pose2& from,
                                           const Pose2& to) const {
    std::vector<std::size_t> out;
    const double length = (to.translation() - from.translation()).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.01)));
    const double turn = wrapAngle(to.yaw() - from.yaw());
    for (int i = 0; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      const Pose2 X(from.translation() + t * (to.translation() - from.translation()),
                    from.yaw() + t * turn);
      const HandClearance c = handClearance(context, X, request_.transitClearance);
      if (c.distance < request_.transitClearance && c.nearestObject &&
          *c.nearestObject != context.targetIndex()) {
        out.push_back(*c.nearestObject);
      }
    }
    sortUnique(out);
    return out;
  }

  // The nearest pose behind X_WH_start (every 2 cm, up to kMaxBackOff) that keeps the
  // clearance with a free corridor of kCorridor behind it: where the hand can come from the
  // outside and push through what lies between.
  std::optional<double> freeCorridorBehind(const PlanningContext& context, const Pose2& X_WH_start,
                                           const WorldRect& bounds) const {
    auto clear = [&](double s) {
      return handIsClear(context, advanced(X_WH_start, -s), request_.transitClearance, bounds);
    };
    for (double s = kCorridorStep; s <= kMaxBackOffFromOutside + 1e-12; s += kCorridorStep) {
      if (!bounds.contains(advanced(X_WH_start, -s).translation())) return std::nullopt;
      if (!clear(s)) continue;
      bool corridor = true;
      for (double t = s + kCorridorStep; corridor && t <= s + kCorridor + 1e-12;
           t += kCorridorStep) {
        corridor = clear(t);
      }
      if (corridor) return s;
    }
    return std::nullopt;
  }

  // An action's way from where the hand is: to its start, or, where that cannot be reached,
  // the same action started from farther back along its approach (ActionCandidate::backOff),
  // pushing through what lies between, if that is feasible and reachable.
  struct Reached {
    std::optional<ActionOutcome> outcome;  // the action as reached (with its back-off)
    std::vector<Pose2> waypoints;
    std::vector<std::size_t> blockers;  // without a way: the objects in it
  };
  Reached reach(const Node& node, const PlanningContext& context, const WorldRect& bounds,
                const ActionPrimitive& primitive, const ActionOutcome& outcome) {
    Reached out;
    Way way = wayTo(node, context, bounds, outcome.action.X_WH_start);
    if (way.waypoints) {
      out.outcome = outcome;
      out.waypoints = std::move(*way.waypoints);
      return out;
    }
    out.blockers = std::move(way.blockers);
    const auto backOff = outcome.action.candidate.backOff > 0.0
                             ? std::nullopt
                             : freeCorridorBehind(context, outcome.action.X_WH_start, bounds);
    if (!backOff) return out;
    ActionCandidate farther = outcome.action.candidate;
    farther.backOff = *backOff;
    ActionOutcome again =
        primitive.evaluate(context, farther, {stop_, false, pushClearance(node, primitive)});
    ++result_.evaluations;
    result_.counts += again.counts;
    if (!again.feasible) {
      out.blockers.insert(out.blockers.end(), again.blockers.begin(), again.blockers.end());
      sortUnique(out.blockers);
      return out;
    }
    again.action.primitive = primitive.name();
    Way from = wayTo(node, context, bounds, again.action.X_WH_start);
    if (!from.waypoints) return out;
    out.outcome = std::move(again);
    out.waypoints = std::move(*from.waypoints);
    out.blockers.clear();
    return out;
  }

  // The push clearance an action in `node`'s state keeps (TaskRequest::pushClearance): every
  // action's but a grasp's in the initial state, whose predictions no later action builds on (so
  // a scene that one grasp solves gets the grasp a single plan finds).
  double pushClearance(const Node& node, const ActionPrimitive& primitive) const {
    return node.steps.empty() && primitive.capabilities().graspsTarget ? 0.0
                                                                       : request_.pushClearance;
  }

  PlanResult evaluate(const Node& node, const ActionPrimitive& primitive,
                      const PlanningContext& context, std::vector<ActionCandidate> order,
                      int feasibleLimit) {
    PlanRequest plan;
    plan.feasibleLimit = feasibleLimit;
    plan.pushClearance = pushClearance(node, primitive);
    plan.threads = request_.threads;
    plan.stop = stop_;
    PlanResult r = runPlannerInOrder(primitive, context, std::move(order), plan);
    result_.evaluations += static_cast<long>(r.evaluations.size());
    result_.counts += r.counts;
    if (r.terminated) result_.terminated = true;
    return r;
  }

  // A feasible outcome evaluated again for the state after it (from predictions the model
  // stands by alone, which the search's bounded verdicts may not be); nullopt if that verdict
  // differs.
  std::optional<ActionOutcome> withNextState(const Node& node, const ActionPrimitive& primitive,
                                             const PlanningContext& context,
                                             const ActionOutcome& outcome) {
    ActionOutcome exact = primitive.evaluate(context, outcome.action.candidate,
                                             {stop_, true, pushClearance(node, primitive)});
    ++result_.evaluations;
    result_.counts += exact.counts;
    if (!exact.feasible || !exact.next) return std::nullopt;
    exact.action.primitive = primitive.name();
    return exact;
  }

  GoalTest testGoal(const Node& node, const PlanningContext& context, const WorldRect& bounds) {
    GoalTest goal;
    goal.settled = node.settled;
    for (const auto& primitive : grasps_) {
      // The order a single plan takes, with the grasps the last action may have unblocked
      // first, and without those still settled.
      auto order = shuffledCandidates(primitive->candidates(context), request_.seed);
      goal.candidates += static_cast<int>(order.size());
      std::vector<int>& settled = goal.settled[primitive->name()];
      std::erase_if(order, [&](const ActionCandidate& c) {
        return std::binary_search(settled.begin(), settled.end(), c.index);
      });
      std::stable_partition(order.begin(), order.end(), [&](const ActionCandidate& c) {
        return std::binary_search(node.tryFirst.begin(), node.tryFirst.end(), c.index);
      });
      // In rounds of graspsPerState feasible ones, until one the hand reaches (at most
      // kGraspRounds: reaching is tried for a few only, as transits that fail are slow).
      int rounds = 0;
      for (std::size_t from = 0;
           from < order.size() && !goal.grasp && !stop_() && rounds++ < kGraspRounds;) {
        std::vector<ActionCandidate> round(order.begin() + static_cast<long>(from), order.end());
        PlanResult r =
            evaluate(node, *primitive, context, std::move(round), request_.graspsPerState);
        from += r.evaluations.size();
        if (r.terminated) break;
        testGrasps(node, context, bounds, *primitive, r, goal, settled);
      }
      std::sort(settled.begin(), settled.end());
      if (goal.grasp) break;
    }
    return goal;
  }

  void testGrasps(const Node& node, const PlanningContext& context, const WorldRect& bounds,
                  const ActionPrimitive& primitive, PlanResult& r, GoalTest& goal,
                  std::vector<int>& settled) {
    for (auto& outcome : r.evaluations) {
      if (!outcome.feasible) {
        ++goal.rejections[outcome.reasonCode];
        if (!outcome.blockers.empty()) {
          ++goal.blocked;
          goal.ways.push_back({outcome.action.X_WH_start, outcome.blockers});
        }
        for (std::size_t b : outcome.blockers) {
          goal.blockedBy[b].push_back(outcome.action.candidate.index);
        }
        if (outcome.blockers.empty() && outcome.reasonCode != reason::kNoStartPose &&
            outcome.reasonCode != reason::kBudgetExhausted) {
          settled.push_back(outcome.action.candidate.index);
        }
        continue;
      }
      Reached way = reach(node, context, bounds, primitive, outcome);
      if (!way.outcome) {
        ++goal.noTransit;
        // What lies between the outside and its start is in its way too.
        goal.ways.push_back({outcome.action.X_WH_start, {}});
        if (const auto corridor = inTheCorridor(context, outcome.action.X_WH_start,
                                                request_.transitClearance, bounds)) {
          way.blockers.insert(way.blockers.end(), corridor->begin(), corridor->end());
          sortUnique(way.blockers);
        }
        if (!way.blockers.empty()) ++goal.blocked;
        for (std::size_t b : way.blockers) {
          goal.blockedBy[b].push_back(outcome.action.candidate.index);
        }
        continue;
      }
      TaskStep step{way.outcome->action, std::move(way.waypoints), 0.0, {}};
      if (goal.grasp && step.travel() >= goal.grasp->travel()) continue;
      auto exact = withNextState(node, primitive, context, *way.outcome);
      if (!exact) continue;
      step.action = exact->action;
      goal.grasp = std::move(step);
      goal.predicted = std::move(exact->next);
    }
  }

  // The blockers to move first (laneOrder): those of the lane with the fewest objects, the one
  // nearest the outside first, since the hand can reach it. A grasp's lane is what its
  // evaluation named together with what lies in its corridor (between the outside and its
  // start), ordered back along its approach.
  std::vector<std::size_t> rankedBlockers(const GoalTest& goal, const PlanningContext& context,
                                          const WorldRect& bounds) const {
    std::vector<detail::Lane> lanes;
    for (const GraspWay& way : goal.ways) {
      detail::Lane lane = way.blockers;
      if (const auto corridor =
              inTheCorridor(context, way.X_WH_start, request_.transitClearance, bounds)) {
        lane.insert(lane.end(), corridor->begin(), corridor->end());
      }
      sortUnique(lane);
      const Vec2 back = -way.X_WH_start.xAxis();
      auto behind = [&](std::size_t i) {
        return (context.samplesOf(i)[0].translation() - way.X_WH_start.translation()).dot(back);
      };
      std::stable_sort(lane.begin(), lane.end(),
                       [&](std::size_t a, std::size_t b) { return behind(a) > behind(b); });
      lanes.push_back(std::move(lane));
    }
    std::vector<std::size_t> out = detail::laneOrder(lanes, goal.blockedBy);
    if (static_cast<int>(out.size()) > kBlockersTriedPerMoved * request_.blockersPerState) {
      out.resize(static_cast<std::size_t>(kBlockersTriedPerMoved * request_.blockersPerState));
    }
    return out;
  }

  // An estimate of the objects still to be moved before a grasp in `state`, reached from the
  // state whose grasp test is `goal` by moving `moved`: over the grasps movable objects blocked
  // there, the fewest of those blocking it still (but `moved`) together with those now between
  // the outside and its start. Orders the search (Later); it decides nothing.
  int toClear(const SceneState& state, const WorldRect& bounds, const GoalTest& goal,
              std::size_t moved) const {
    const PlanningContext context(scene_, state, model_);
    std::size_t fewest = static_cast<std::size_t>(request_.maxActions);
    for (const GraspWay& way : goal.ways) {
      auto in = inTheCorridor(context, way.X_WH_start, request_.transitClearance, bounds);
      if (!in) continue;
      for (std::size_t b : way.blockers) {
        if (b != moved) in->push_back(b);
      }
      sortUnique(*in);
      fewest = std::min(fewest, in->size());
    }
    return static_cast<int>(fewest);
  }

  // The objects of `inTheWay` (each with how often it was), most often first, but the target
  // and those in `but`.
  static std::vector<std::size_t> mostOftenFirst(const std::map<std::size_t, int>& inTheWay,
                                                 std::size_t target,
                                                 const std::vector<std::size_t>& but) {
    std::vector<std::pair<std::size_t, int>> ranked;
    for (const auto& [object, count] : inTheWay) {
      if (object == target || std::find(but.begin(), but.end(), object) != but.end()) continue;
      ranked.emplace_back(object, count);
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    std::vector<std::size_t> out;
    for (const auto& entry : ranked) out.push_back(entry.first);
    return out;
  }

  void addSuccessors(const std::shared_ptr<Node>& node, const PlanningContext& context,
                     const WorldRect& bounds, const GoalTest& goal) {
    // Each mover's candidates for this state, made once for all its blockers.
    std::vector<std::optional<std::vector<ActionCandidate>>> candidates(movers_.size());
    // What is in the way of the actions on blockers (what a moved blocker would hit, what lies
    // between the hand and a feasible action's start), with how often.
    std::map<std::size_t, int> inTheWay;
    const std::vector<std::size_t> ranked = rankedBlockers(goal, context, bounds);
    int movable = 0;                  // blockers with a successor
    std::vector<std::size_t> tried;   // objects moveBlocker() was asked to move
    std::map<std::size_t, int> none;  // discarded: what blocks the objects tried next
    for (std::size_t blocker : ranked) {
      if (movable == request_.blockersPerState) break;
      if (std::find(tried.begin(), tried.end(), blocker) != tried.end()) continue;
      tried.push_back(blocker);
      std::map<std::size_t, int> itsWay;
      if (moveBlocker(*node, context, bounds, goal, blocker, goal.blockedBy.at(blocker), candidates,
                      itsWay)) {
        ++movable;
      } else if (blocker == ranked.front()) {
        // The first of the best lane cannot be moved: what keeps it from being moved, next
        // (most often in its way first, at most kBlockersTriedPerMoved of them).
        int behind = 0;
        for (std::size_t object : mostOftenFirst(itsWay, context.targetIndex(), tried)) {
          if (movable == request_.blockersPerState || behind++ == kBlockersTriedPerMoved) break;
          tried.push_back(object);
          if (moveBlocker(*node, context, bounds, goal, object, {}, candidates, none)) ++movable;
        }
      }
      for (const auto& [object, count] : itsWay) inTheWay[object] += count;
    }
    if (movable == request_.blockersPerState) return;
    // Too few blockers could be moved: then what is in their way, most often first, as Dogar
    // and Srinivasa's search goes back over what blocks each action.
    std::vector<std::size_t> but = tried;
    but.insert(but.end(), ranked.begin(), ranked.end());
    int more = 0;
    for (std::size_t object : mostOftenFirst(inTheWay, context.targetIndex(), but)) {
      if (movable == request_.blockersPerState ||
          more++ == kBlockersTriedPerMoved * request_.blockersPerState) {
        break;
      }
      if (moveBlocker(*node, context, bounds, goal, object, {}, candidates, none)) ++movable;
    }
  }

  // New states, each after one of the feasible, reachable actions on `blocker` that take it
  // farthest from the target; true if there is one. `tryFirst`: the grasps it was blocking;
  // `inTheWay` counts what kept its actions from being feasible or reached.
  bool moveBlocker(const Node& node, const PlanningContext& context, const WorldRect& bounds,
                   const GoalTest& goal, std::size_t blocker, const std::vector<int>& tryFirst,
                   std::vector<std::optional<std::vector<ActionCandidate>>>& candidates,
                   std::map<std::size_t, int>& inTheWay) {
    const Vec2 target = context.samplesOf(context.targetIndex())[0].translation();
    const std::size_t before = open_.size();
    const Vec2 away = context.samplesOf(blocker)[0].translation() - target;
    // The first action, which everything after it builds on, gets the widest choice.
    const int keep = node.steps.empty()
                         ? std::max(request_.actionsPerBlocker, kRootActionsPerBlocker)
                         : request_.actionsPerBlocker;
    auto blockedBy = [&](const std::vector<std::size_t>& objects) {
      for (std::size_t b : objects) {
        if (b != blocker) ++inTheWay[b];
      }
    };
    for (std::size_t m = 0; m < movers_.size(); ++m) {
      const auto& primitive = movers_[m];
      if (primitive->capabilities().actsOn != ActsOn::kOtherObject) continue;
      if (!candidates[m]) candidates[m] = primitive->candidates(context);
      std::vector<ActionCandidate> order;
      for (const auto& c : *candidates[m]) {
        if (c.object == blocker) order.push_back(c);
      }
      order = shuffledCandidates(
          std::move(order),
          mixSeed(mixSeed(request_.seed, static_cast<std::uint64_t>(node.id)), blocker));
      // Pushes away from the target first.
      std::stable_partition(order.begin(), order.end(), [&](const ActionCandidate& c) {
        const double a = c.approachDeg * M_PI / 180.0;
        return std::cos(a) * away.x() + std::sin(a) * away.y() > 0.0;
      });
      // After the initial state, a few dozen: in a dense scene most are rejected, and a state
      // that costs less leaves the search more states to go deeper with.
      const auto most = static_cast<std::size_t>(std::max(1, request_.candidatesPerBlocker));
      if (!node.steps.empty() && order.size() > most) order.resize(most);
      PlanResult r =
          evaluate(node, *primitive, context, std::move(order), kConsideredPerKept * keep);
      BlockerReport::Tried& tried = reports_[blocker].tried[primitive->name()];
      record(tried, r);
      // The ones that take the blocker farthest from the target first.
      std::vector<const ActionOutcome*> feasible;
      for (const auto& outcome : r.evaluations) {
        if (outcome.feasible) {
          feasible.push_back(&outcome);
        } else {
          blockedBy(outcome.blockers);
        }
      }
      const SceneObject& moved = scene_.objects[blocker];
      auto clearing = [&](const ActionOutcome* o) {
        double least = std::numeric_limits<double>::infinity();
        for (const auto& p : o->action.predicted) {
          if (p.name != moved.name) continue;
          const Pose2 rests = o->action.X_WH_place ? o->action.placedPose(p.final) : p.final;
          least = std::min(least, (rests.translation() - target).norm());
        }
        return least;
      };
      std::stable_sort(feasible.begin(), feasible.end(),
                       [&](const auto* a, const auto* b) { return clearing(a) > clearing(b); });
      spdlog::trace("task:   state {}: {} '{}': {} evaluated, {} feasible", node.id,
                    primitive->name(), moved.name, r.evaluations.size(), feasible.size());
      int kept = 0;
      for (const ActionOutcome* candidate : feasible) {
        if (kept == keep) break;
        const ActionOutcome& outcome = *candidate;
        Reached way = reach(node, context, bounds, *primitive, outcome);
        if (!way.outcome) {
          ++tried.noTransit;
          blockedBy(way.blockers);
          if (const auto corridor = inTheCorridor(context, outcome.action.X_WH_start,
                                                  request_.transitClearance, bounds)) {
            blockedBy(*corridor);
          }
          continue;
        }
        auto exact = withNextState(node, *primitive, context, *way.outcome);
        if (!exact) continue;
        auto child = std::make_shared<Node>();
        child->id = nextId_++;
        const bool targetStays = samePoses(exact->next->objects[context.targetIndex()],
                                           node.state.objects[context.targetIndex()]);
        if (targetStays) child->settled = goal.settled;
        child->state = std::move(*exact->next);
        child->steps = node.steps;
        TaskStep step{exact->action, std::move(way.waypoints), 0.0, {}};
        if (step.action.X_WH_place) step.carry = {*step.action.X_WH_place, request_.X_WH_rest};
        child->steps.push_back(std::move(step));
        child->travel = node.travel + child->steps.back().travel();
        child->X_WH = child->steps.back().X_WH_after();
        child->backedOut = !child->steps.back().carry.empty();  // a pick needs no back-out
        child->toClear = toClear(child->state, bounds, goal, blocker);
        child->tryFirst = tryFirst;
        std::sort(child->tryFirst.begin(), child->tryFirst.end());
        open_.push(std::move(child));
        ++kept;
      }
    }
    return open_.size() > before;
  }

  static void record(BlockerReport::Tried& tried, const PlanResult& r) {
    tried.evaluated += static_cast<int>(r.evaluations.size());
    tried.feasible += r.feasibleCount;
    std::map<std::string, std::string> sentences;
    for (const auto& outcome : r.evaluations) {
      if (outcome.feasible) continue;
      ++tried.rejections[outcome.reasonCode];
      sentences.emplace(outcome.reasonCode, outcome.reason);
    }
    const auto most =
        std::max_element(tried.rejections.begin(), tried.rejections.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    if (most != tried.rejections.end() && sentences.count(most->first)) {
      tried.example = sentences[most->first];
    }
  }

  void explain() {
    TaskExplanation& e = result_.explanation;
    if (!root_) {
      e.summary = "the search stopped before the initial state was tested";
      return;
    }
    e.graspCandidates = root_->candidates;
    e.graspRejections = root_->rejections;
    for (const auto& [object, blocked] : root_->blockedBy) {
      BlockerReport report = reports_[object];
      report.object = object;
      report.graspsBlocked = static_cast<int>(blocked.size());
      e.blockers.push_back(std::move(report));
    }
    std::stable_sort(e.blockers.begin(), e.blockers.end(), [](const auto& a, const auto& b) {
      return a.graspsBlocked > b.graspsBlocked;
    });
    if (partial_) {
      e.bestPartial = *partial_;
      e.bestPartialBlocked = partialBlocked_;
    }
    std::vector<std::string> names;
    for (const auto& b : e.blockers) {
      names.push_back(fmt::format("'{}' ({})", scene_.objects[b.object].name, b.graspsBlocked));
    }
    const std::string within = result_.terminated
                                   ? "before the budget ran out"
                                   : fmt::format("within {} action{}", request_.maxActions,
                                                 request_.maxActions == 1 ? "" : "s");
    e.summary =
        names.empty()
            ? fmt::format(
                  "no plan {}: none of the {} grasps is blocked by an object that could "
                  "be moved first",
                  within, e.graspCandidates)
            : fmt::format("no plan {}: of {} grasps, {} are blocked by movable objects: {}", within,
                          e.graspCandidates, root_->blocked, fmt::join(names, ", "));
  }

  const Scene& scene_;
  std::shared_ptr<const ObjectPushModel> model_;
  const TaskRequest& request_;
  TerminationCondition stop_;
  std::vector<std::shared_ptr<const ActionPrimitive>> grasps_;
  std::vector<std::shared_ptr<const ActionPrimitive>> movers_;
  std::priority_queue<std::shared_ptr<Node>, std::vector<std::shared_ptr<Node>>, Later> open_;
  long nextId_ = 0;
  std::uint64_t transitCount_ = 0;
  TaskResult result_;
  std::optional<TaskPlan> best_;
  std::optional<GoalTest> root_;
  std::optional<std::vector<TaskStep>> partial_;
  int partialBlocked_ = 0;
  std::map<std::size_t, BlockerReport> reports_;
};

}  // namespace

Pose2 TaskStep::X_WH_after() const {
  return carry.empty() ? advanced(action.X_WH_end(), -backOut) : carry.back();
}

double TaskStep::travel() const {
  auto length = [](const Pose2& a, const Pose2& b) {
    return (b.translation() - a.translation()).norm();
  };
  double total = action.pushDistance + backOut;
  for (std::size_t i = 1; i < transit.size(); ++i) total += length(transit[i - 1], transit[i]);
  Pose2 at = action.X_WH_end();
  for (const Pose2& next : carry) {
    total += length(at, next);
    at = next;
  }
  return total;
}

TaskRequest taskRequestFor(const Scene& scene) {
  const TaskSettings& settings = scene.planner.task;
  TaskRequest request;
  request.maxActions = settings.maxActions;
  request.timeBudgetS = settings.timeBudgetS;
  request.seed = scene.planner.seed;
  request.X_WH_rest = settings.restPose.value_or(defaultRestPose(scene));
  request.transitClearance = settings.transitClearance;
  request.pushClearance = settings.pushClearance;
  return request;
}

TaskResult planTask(const Scene& scene,
                    const std::vector<std::shared_ptr<const ActionPrimitive>>& primitives,
                    std::shared_ptr<const ObjectPushModel> model, const TaskRequest& request) {
  return Search(scene, primitives, std::move(model), request).run();
}

}  // namespace clutterplan
