#pragma once
// Replaying a plan where the objects are not where the planner was told: each replay draws the
// true poses from the scene's stated uncertainty (and each object's pressure distribution from
// the scene's list), and asks whether the plan still works (docs/validation.md, "Perturbed
// replays"). This measures what planning with uncertainty samples buys.
#include <cstdint>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/grasp_check.hpp"

namespace clutterplan {

/// How many perturbed replays checkUnderPerturbation() makes, and how it draws them.
struct PerturbationOptions {
  int draws = 10;          ///< replays, each on its own draw of the true poses
  std::uint64_t seed = 1;  ///< independent of the planner's seed (planner.seed)
  int maxRedraws = 100;    ///< draws whose objects overlap are redrawn, at most this often each
};

/// One replay of the plan in a drawn world.
struct PerturbedReplay {
  std::vector<Pose2> X_WO;                      ///< the true poses drawn, scene order
  std::vector<PressureDistribution> pressures;  ///< each object's distribution, scene order
  int redraws = 0;                              ///< draws thrown away because objects overlapped
  bool success = false;  ///< the plan works there (as checkUnderPerturbation() defines)
  std::string failure;  ///< why not, one sentence (empty on success)
};

/// The perturbed replays of one plan.
struct CLUTTERPLAN_API PerturbationCheck {
  PerturbationOptions options;           ///< what the worlds were drawn with
  std::vector<PerturbedReplay> replays;  ///< one per draw, in draw order
  int succeeded() const;                 ///< how many replays succeeded
};

/// Draws `options.draws` worlds: every object with an `uncertainty` displaced by a normal draw
/// of its σx, σy, σyaw (others exactly where the scene says), redrawn while two objects, or an
/// object and an obstacle, overlap; each object's pressure distribution drawn uniformly from
/// physics.pressure. Each is replayed with `grasp`'s hand start and push distance, closing the
/// fingers. A replay succeeds when the target is grasped, no object touches an obstacle, no two
/// objects the plan moves touch each other, and no object other than the target that the plan
/// leaves alone moves (by more than kReplayMovedTolerance, whatever moved it). Throws
/// InvalidArgument when no object states an uncertainty, or a draw still overlaps after
/// options.maxRedraws redraws. Deterministic in options.seed.
CLUTTERPLAN_API PerturbationCheck checkUnderPerturbation(const PlanChecker& checker,
                                                         const ParameterSet& parameters,
                                                         const Scene& scene,
                                                         const PlannedAction& grasp,
                                                         const PerturbationOptions& options);

}  // namespace clutterplan
