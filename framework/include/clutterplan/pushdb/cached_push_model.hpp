#pragma once
// The push database as an ObjectPushModel: planners and `simulate` ask it exactly what they would
// ask the engine, and get answers by lookup (the paper's Section II-B).
#include <map>
#include <utility>

#include "clutterplan/core/export.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/pushdb/push_database.hpp"

namespace clutterplan {

class CLUTTERPLAN_API CachedPushModel final : public ObjectPushModel {
 public:
  /// Loads or builds, through `database`, the table of every object × pressure distribution of
  /// `scene`; predictions are then for that scene's objects (by index).
  CachedPushModel(const Scene& scene, PushDatabase& database);

  std::string name() const override { return "pushdb"; }
  /// A lookup. Pushes longer than the table, and start poses that overlap the hand (which the
  /// table does not hold), fall back to the engine.
  PushResult predict(const Scene& scene, std::size_t objectIndex, PressureDistribution pressure,
                     const Pose2& X_H0O, const PushOptions& options) const override;

  /// What loading the tables did (built, reused, rebuilt…), in scene order.
  const ScenePushTables& tables() const { return tables_; }

 private:
  ScenePushTables tables_;
  std::map<std::pair<std::size_t, PressureDistribution>, PushPredictor> predictors_;
  DirectPushModel fallback_;
};

}  // namespace clutterplan
