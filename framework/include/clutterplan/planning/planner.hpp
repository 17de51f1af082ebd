#pragma once
// Runs an action primitive over its candidates the paper's way: in a seeded random order until
// the first feasible one, or over all of them. Parallel, with results that do not depend on the
// thread count: evaluations are made in order-preserving batches.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/termination.hpp"

namespace clutterplan {

/// How runPlanner() searches: when it stops, on how many threads, in which order.
struct PlanRequest {
  bool evaluateAll = false;  ///< false: stop at the first feasible candidates (in random order)
  /// Without evaluateAll, how many feasible candidates to find before stopping (≥ 1).
  int feasibleLimit = 1;
  int threads = 1;         ///< worker threads (≥ 1)
  std::uint64_t seed = 1;  ///< order of evaluation
  /// Checked before each batch of candidates and by the evaluations themselves; once true, the
  /// result holds the candidates finished before it (PlanResult::terminated).
  TerminationCondition stop;
  /// Feasible outcomes carry their predicted next state (EvaluationRequest::predictNextState).
  bool predictNextStates = false;
  /// Every evaluation's EvaluationRequest::pushClearance [m].
  double pushClearance = 0.0;
};

/// What one planner run evaluated and found.
struct CLUTTERPLAN_API PlanResult {
  std::string primitive;  ///< name of the primitive run
  /// Evaluations in evaluation order: up to and including the last feasible one asked for
  /// (PlanRequest::feasibleLimit, the first by default), or all.
  std::vector<ActionOutcome> evaluations;    ///< each action's `primitive` is this one's
  std::optional<std::size_t> firstFeasible;  ///< index into evaluations
  int candidates = 0;                        ///< size of the search space
  int feasibleCount = 0;                     ///< feasible outcomes in `evaluations`
  /// Wall time from the start until the first feasible candidate and every one before it in the
  /// order had been evaluated (candidates evaluated after it in the same parallel batch do not
  /// count); without a feasible one, until every candidate had been. With --all and 1 thread this
  /// is the serial time to the first, as if the planner had stopped there.
  double timeToFirstS = 0.0;
  double timePerEvaluationS = 0.0;  ///< mean time of one evaluation (each timed on its thread)
  std::map<std::string, int> rejections;  ///< reason code → count, over `evaluations`
  /// How the push model answered the predictions of `evaluations`, summed.
  PredictionCounts counts;
  /// The request's termination condition stopped the search before it was done.
  bool terminated = false;

  /// The first feasible outcome, or nullptr without one.
  const ActionOutcome* plan() const {
    return firstFeasible ? &evaluations[*firstFeasible] : nullptr;
  }
};

/// The candidates in the seeded random order (Fisher–Yates with a 64-bit Mersenne Twister and
/// unbiased bounded draws, so the order is the same on every platform).
CLUTTERPLAN_API std::vector<ActionCandidate> shuffledCandidates(
    std::vector<ActionCandidate> candidates, std::uint64_t seed);

/// Evaluates `primitive`'s candidates (it must be set up) in `context`, in the order
/// shuffledCandidates gives with request.seed.
CLUTTERPLAN_API PlanResult runPlanner(const ActionPrimitive& primitive,
                                      const PlanningContext& context, const PlanRequest& request);

/// As runPlanner, over `order` as given (request.seed unused): for planners that choose which
/// candidates to try first, such as a task planner trying first the grasps an action unblocked.
CLUTTERPLAN_API PlanResult runPlannerInOrder(const ActionPrimitive& primitive,
                                             const PlanningContext& context,
                                             std::vector<ActionCandidate> order,
                                             const PlanRequest& request);

}  // namespace clutterplan
