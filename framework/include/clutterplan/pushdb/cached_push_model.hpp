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

/// A prediction whose trajectory samples are looked up only when asked for, with the same numbers
/// as ObjectPushModel::predict's trajectory: for callers that check a few samples of a long
/// trajectory (the grasp evaluator looks at every fifth). Holds the table it reads from.
class CLUTTERPLAN_API LazyPushResult {
 public:
  LazyPushResult() = default;
  /// Wraps a complete prediction (from any model).
  explicit LazyPushResult(PushResult result);

  bool moved = false;
  std::optional<double> graspableTravel;

  std::size_t size() const { return count_; }
  /// Hand travel of sample i, as in PushResult::trajectory[i].travel.
  double travel(std::size_t i) const {
    if (!eager_.empty()) return eager_[i].travel;
    return hasEnd_ && i + 1 == count_ ? distance_ : static_cast<double>(i) * spacing_;
  }
  /// Object pose of sample i in H0, as in PushResult::trajectory[i].X_H0O.
  Pose2 pose(std::size_t i) const {
    return eager_.empty() ? table_->predict(X_H0O_, travel(i)).X_H0O : eager_[i].X_H0O;
  }
  double finalTravel() const { return travel(count_ - 1); }

 private:
  friend class CachedPushModel;
  std::vector<PushSample> eager_;  // the whole trajectory, when not looked up lazily
  const PushTable* table_ = nullptr;
  Pose2 X_H0O_;
  double distance_ = 0.0;
  double spacing_ = 0.0;
  std::size_t count_ = 0;
  bool hasEnd_ = false;  // a last sample at `distance_`, off the spacing
};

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

  /// predict(), with the trajectory looked up sample by sample when asked for (the engine's
  /// fallback is computed whole, as predict() does).
  LazyPushResult predictLazy(const Scene& scene, std::size_t objectIndex,
                             PressureDistribution pressure, const Pose2& X_H0O,
                             const PushOptions& options) const;

  /// What loading the tables did (built, reused, rebuilt…), in scene order.
  const ScenePushTables& tables() const { return tables_; }

 private:
  ScenePushTables tables_;
  const PushPredictor& predictorFor(std::size_t objectIndex, PressureDistribution pressure) const;

  std::map<std::pair<std::size_t, PressureDistribution>, PushPredictor> predictors_;
  DirectPushModel fallback_;
};

}  // namespace clutterplan
