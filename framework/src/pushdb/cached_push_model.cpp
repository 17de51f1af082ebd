#include "clutterplan/pushdb/cached_push_model.hpp"

#include <fmt/format.h>

#include <cmath>

#include "clutterplan/core/error.hpp"

namespace clutterplan {

namespace {

// Rows around a push that stops at graspable which become graspable further apart than this are
// refined (decide()) [m].
constexpr double kGraspableSpread = 5e-3;

}  // namespace

CachedPushModel::CachedPushModel(const Scene& scene, PushDatabase& database)
    : CachedPushModel(scene, database, PushTable::kMaxRefinement) {}

CachedPushModel::CachedPushModel(const Scene& scene, PushDatabase& database, int refinement)
    : tables_(pushTablesForScene(scene, database)), refinement_(refinement) {
  if (refinement < 0 || refinement > PushTable::kMaxRefinement) {
    throw InvalidArgument(
        fmt::format("push lookups: the refinement level must be in [0, {}], got {}",
                    PushTable::kMaxRefinement, refinement));
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    for (auto pressure : scene.physics.pressure) {
      predictors_.emplace(std::make_pair(i, pressure),
                          database.predictor(scene.hand, scene.objects[i].shape, pressure,
                                             scene.frictionFor(scene.objects[i])));
    }
  }
}

const PushPredictor& CachedPushModel::predictorFor(std::size_t objectIndex,
                                                   PressureDistribution pressure) const {
  const auto it = predictors_.find({objectIndex, pressure});
  if (it == predictors_.end()) {
    throw InvalidArgument(fmt::format("no push table for object {} under pressure '{}'",
                                      objectIndex, toString(pressure)));
  }
  return it->second;
}

CachedPushModel::Decision CachedPushModel::decide(const PushPredictor& predictor,
                                                  const Pose2& X_H0O,
                                                  const PushOptions& options) const {
  Decision decision;
  const PushTable& table = predictor.table();
  auto query = std::make_shared<const PushQuery>(table.query(X_H0O));
  const PushOutcome outcome = query->outcomeAt(options.distance);
  if (outcome == PushOutcome::kBeyondTable || outcome == PushOutcome::kOverlapping) {
    decision.fallbackReason = toString(outcome);
    return decision;
  }
  // The doubt a query leaves (its graspable travel's where the push stops there, else its pose's
  // at the distance), and that distance. Where there is one, the query is made again from a
  // finer grid (refined rows), down to the deepest level; the doubt of the last is acted on.
  PushLookupDoubt doubt = PushLookupDoubt::kNone;
  auto assess = [&](const PushQuery& q) {
    doubt = PushLookupDoubt::kNone;
    decision.distance = options.distance;
    decision.graspableTravel = options.stopWhenGraspable || options.findGraspableTravel
                                   ? q.graspableTravel(options.distance, doubt)
                                   : std::nullopt;
    if (options.stopWhenGraspable) {
      if (decision.graspableTravel) decision.distance = *decision.graspableTravel;
    } else {
      // Where the push goes on regardless, the graspable travel is information, not a decision
      // (the grasp evaluator judges the target by its pose where the fingers close): the rows'
      // disagreement about it is no reason to ask the engine.
      doubt = PushLookupDoubt::kNone;
    }
    return doubt != PushLookupDoubt::kNone ? doubt : q.doubtAt(decision.distance);
  };
  // A push that stops where the object becomes graspable is refined too where its rows become
  // graspable more than kGraspableSpread apart: the blend's crossing is then the least sure part
  // of the answer (a few millimetres off on a coarse grid), and it sets the push's length.
  auto spread = [&] {
    if (!options.stopWhenGraspable) return false;
    const PushQuery::RowGraspability r = query->rowGraspability(options.distance);
    return r.rows > 0 && r.graspable == r.rows && r.lastTravel - r.firstTravel > kGraspableSpread;
  };
  // Assesses the current level and says whether a finer one is asked next: where its doubt or
  // its rows' spread call for it. Where the rows spread so and a finer level is left, that one is
  // asked whatever this one's answer would be (a crossing, or a doubt about it), so this one is
  // not worked out: the finer level's answer replaces it.
  PushLookupDoubt last = PushLookupDoubt::kNone;
  auto assessLevel = [&](int level) {
    const bool spreads = spread();
    if (level < refinement_ && spreads) return true;
    last = assess(*query);
    return last != PushLookupDoubt::kNone || (decision.graspableTravel && spreads);
  };
  bool finer = assessLevel(0);
  for (int level = 1; level <= refinement_ && finer; ++level) {
    query = std::make_shared<const PushQuery>(
        table.query(X_H0O, PushLookupMethod::kBilinearBodyOffset, level));
    finer = assessLevel(level);
  }
  // What the rows say about graspability matters only to a bounded answer.
  const PushQuery::RowGraspability rows = options.allowBounded
                                              ? query->rowGraspability(options.distance)
                                              : PushQuery::RowGraspability{};
  if (doubt == PushLookupDoubt::kGraspability && options.allowBounded && rows.rows > 0 &&
      rows.graspable == rows.rows) {
    // Every row becomes graspable but the blend's crossing is in doubt: a bound over the rows
    // from where the last of them is graspable (the caller checks each of the bound's poses).
    decision.graspableTravel = rows.lastTravel;
    decision.distance = rows.lastTravel;
    decision.boundReason = toString(doubt);
    decision.query = std::move(query);
    return decision;
  }
  doubt = last;
  if (doubt != PushLookupDoubt::kNone) {
    // A doubt about where the rows put the object, not about whether it becomes graspable, can
    // be answered by bounding the object with the rows themselves; where the push stops at
    // graspable, "never graspable" is then trusted only if no row becomes graspable.
    const bool graspabilitySettled = !options.stopWhenGraspable || decision.graspableTravel ||
                                     (rows.rows > 0 && rows.graspable == 0);
    if (options.allowBounded && doubt != PushLookupDoubt::kGraspability && query->boundable() &&
        graspabilitySettled) {
      decision.boundReason = toString(doubt);
      decision.query = std::move(query);
      return decision;
    }
    decision.fallbackReason = toString(doubt);
    return decision;
  }
  decision.query = std::move(query);
  return decision;
}

namespace {

bool displaced(const Pose2& a, const Pose2& b) {
  return (a.translation() - b.translation()).norm() > 1e-9 ||
         std::abs(wrapAngle(a.yaw() - b.yaw())) > 1e-9;
}

}  // namespace

LazyPushResult CachedPushModel::predictLazy(const Scene& scene, std::size_t objectIndex,
                                            PressureDistribution pressure, const Pose2& X_H0O,
                                            const PushOptions& options) const {
  const PushPredictor& predictor = predictorFor(objectIndex, pressure);
  Decision decision = decide(predictor, X_H0O, options);
  if (!decision.query) {
    LazyPushResult result(fallback_.predict(scene, objectIndex, pressure, X_H0O, options));
    result.fallbackReason = decision.fallbackReason;
    return result;
  }
  const PushQuery& query = *decision.query;
  const bool pushed = query.outcomeAt(decision.distance) == PushOutcome::kPushed;
  const double spacing = predictor.table().inputs().grid.sampleSpacing;
  LazyPushResult result(std::move(decision.query), decision.distance, spacing);
  result.graspableTravel = decision.graspableTravel;
  result.bounded = decision.boundReason != nullptr;
  result.boundReason = decision.boundReason;
  // A bounded object that the hand reaches counts as moved: some row it is bounded by may move.
  result.moved = pushed && (result.bounded || displaced(result.pose(result.size() - 1), X_H0O));
  return result;
}

PushResult CachedPushModel::predict(const Scene& scene, std::size_t objectIndex,
                                    PressureDistribution pressure, const Pose2& X_H0O,
                                    const PushOptions& options) const {
  const PushPredictor& predictor = predictorFor(objectIndex, pressure);
  PushOptions whole = options;
  whole.allowBounded = false;  // a PushResult has no room for a bound
  const Decision decision = decide(predictor, X_H0O, whole);
  if (!decision.query) return fallback_.predict(scene, objectIndex, pressure, X_H0O, options);
  PushResult result;
  result.graspableTravel = decision.graspableTravel;
  result.trajectory = decision.query->trajectory(decision.distance);
  result.moved = decision.query->outcomeAt(decision.distance) == PushOutcome::kPushed &&
                 displaced(result.trajectory.back().X_H0O, X_H0O);
  return result;
}

}  // namespace clutterplan
