#pragma once
// The scene as a planner predicts it between actions. Where each object is, is uncertain: its
// pose samples (the nominal pose, then draws from its `uncertainty`), and once an action has moved
// a sample under a pressure distribution, that outcome rests with that distribution for the rest
// of the plan. Each object's distribution is one unknown for the whole plan, so a sample moved
// under P distributions becomes P samples, each committed to one; later actions predict a
// committed sample under its own distribution only, so outcomes do not multiply at every step.
#include <cstddef>
#include <optional>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// One hypothesis of where an object is.
struct PoseSample {
  Pose2 X_WO;  ///< the object's pose in this hypothesis
  /// The distribution an action moved it under, which it keeps; nullopt while it has not been
  /// moved (any of the scene's distributions may hold).
  std::optional<PressureDistribution> pressure;

  /// Whether the object may rest with `p` here: the sample is uncommitted or committed to `p`.
  bool admits(PressureDistribution p) const { return !pressure || *pressure == p; }
};

/// The scene as a planner predicts it between actions: every object's pose samples, and whether
/// the target is held.
struct CLUTTERPLAN_API SceneState {
  /// Per scene object (scene order), its samples; never empty. In the initial state, [0] is the
  /// nominal pose.
  std::vector<std::vector<PoseSample>> objects;
  /// The target is in the hand (after a grasp): the plan is complete.
  bool targetHeld = false;

  /// Before any action: each object's nominal pose, then, for objects with `uncertainty`,
  /// scene.planner.uncertaintySamples draws from N(nominal, σ) with a generator seeded by
  /// (scene seed, object index), so the samples do not depend on thread count or on the other
  /// objects.
  static SceneState initial(const Scene& scene);

  /// The first sample of `object` that `pressure` admits (its nominal pose under that
  /// distribution), or nullopt if every sample is committed to another.
  std::optional<std::size_t> nominalSample(std::size_t object, PressureDistribution pressure) const;
};

/// Why `state` cannot be planned in `scene` (object count, an empty sample list, a non-finite
/// pose, a distribution the scene does not have), or nullopt.
CLUTTERPLAN_API std::optional<std::string> stateProblem(const Scene& scene,
                                                        const SceneState& state);

}  // namespace clutterplan
