#pragma once
// The push database as an ObjectPushModel: planners and `simulate` ask it exactly what they would
// ask the engine, and get answers by lookup (the paper's Section II-B).
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/pushdb/push_database.hpp"

namespace clutterplan {

/// Answers push predictions for one scene's objects from the push database, by table lookup,
/// and asks the engine where a lookup cannot be trusted.
class CLUTTERPLAN_API CachedPushModel final : public ObjectPushModel {
 public:
  /// Loads or builds, through `database`, the table of every object × pressure distribution of
  /// `scene`; predictions are then for that scene's objects (by index). A lookup in doubt is
  /// asked again of the refined grids down to level `refinement` (0 to
  /// PushTable::kMaxRefinement; 0: the table's rows only) before the engine is (docs/pushdb.md,
  /// "Refined rows"). Throws InvalidArgument for a level out of that range.
  CachedPushModel(const Scene& scene, PushDatabase& database, int refinement);
  /// The same with every refinement level (PushTable::kMaxRefinement).
  CachedPushModel(const Scene& scene, PushDatabase& database);

  std::string name() const override { return "pushdb"; }
  /// A lookup. The engine answers instead where the table cannot or should not: pushes longer
  /// than the table, start poses that overlap the hand (which the table does not hold), and
  /// lookups with a doubt (PushLookupDoubt: grazes, rows that disagree; docs/pushdb.md).
  PushResult predict(const Scene& scene, std::size_t objectIndex, PressureDistribution pressure,
                     const Pose2& X_H0O, const PushOptions& options) const override;

  /// predict(), with the trajectory looked up sample by sample when asked for (the engine's
  /// answer is computed whole, as predict() does); fallbackReason says when and why the engine
  /// answered. A doubt is first asked of the refined grids, and the last one's doubt is acted
  /// on. With options.allowBounded, a lookup in doubt about the pose only (a graze, rows
  /// touching different parts or far apart, rows that spread, a blend inside the hand), or about
  /// where it becomes graspable when every row does, is answered with a bound over the rows
  /// instead (LazyPushResult::bounded).
  LazyPushResult predictLazy(const Scene& scene, std::size_t objectIndex,
                             PressureDistribution pressure, const Pose2& X_H0O,
                             const PushOptions& options) const override;

  /// What loading the tables did (built, reused, rebuilt…), in scene order.
  const ScenePushTables& tables() const { return tables_; }

 private:
  ScenePushTables tables_;
  const PushPredictor& predictorFor(std::size_t objectIndex, PressureDistribution pressure) const;

  /// The lookup's decision for one prediction: the query and the distance it answers for, or
  /// why the engine must answer.
  struct Decision {
    std::shared_ptr<const PushQuery> query;
    double distance = 0.0;
    std::optional<double> graspableTravel;
    const char* fallbackReason = nullptr;
    const char* boundReason = nullptr;  ///< set for a bounded answer (PushOptions::allowBounded)
  };
  Decision decide(const PushPredictor& predictor, const Pose2& X_H0O,
                  const PushOptions& options) const;

  std::map<std::pair<std::size_t, PressureDistribution>, PushPredictor> predictors_;
  DirectPushModel fallback_;
  int refinement_;  ///< the deepest level of refined rows asked for
};

}  // namespace clutterplan
