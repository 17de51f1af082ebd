#include "clutterplan/planning/planner.hpp"

#include <algorithm>
#include <chrono>
#include <random>

#include "clutterplan/core/error.hpp"
#include "core/parallel_for.hpp"

namespace clutterplan {
namespace {

// The 128-bit product Lemire's method needs (a GCC and Clang extension, marked as one).
__extension__ typedef unsigned __int128 Uint128;

// Unbiased draw in [0, bound) (Lemire's multiply-and-reject).
std::uint64_t boundedDraw(std::mt19937_64& rng, std::uint64_t bound) {
  Uint128 m = static_cast<Uint128>(rng()) * bound;
  auto low = static_cast<std::uint64_t>(m);
  if (low < bound) {
    const std::uint64_t threshold = -bound % bound;
    while (low < threshold) {
      m = static_cast<Uint128>(rng()) * bound;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

// Candidates per parallel batch and thread: large enough to keep threads busy, small enough not
// to evaluate much past the first feasible candidate.
constexpr int kBatchPerThread = 4;

}  // namespace

std::vector<ActionCandidate> shuffledCandidates(std::vector<ActionCandidate> candidates,
                                                std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (std::size_t i = candidates.size(); i > 1; --i) {
    std::swap(candidates[i - 1], candidates[boundedDraw(rng, i)]);
  }
  return candidates;
}

PlanResult runPlanner(const ActionPrimitive& primitive, const PlanningContext& context,
                      const PlanRequest& request) {
  if (!primitive.isSetup()) {
    throw InvalidArgument("primitive '" + primitive.name() + "' was not set up before planning");
  }
  return runPlannerInOrder(
      primitive, context, shuffledCandidates(primitive.candidates(context), request.seed), request);
}

PlanResult runPlannerInOrder(const ActionPrimitive& primitive, const PlanningContext& context,
                             std::vector<ActionCandidate> order, const PlanRequest& request) {
  if (request.threads < 1) throw InvalidArgument("threads must be at least 1");
  if (request.feasibleLimit < 1) throw InvalidArgument("feasibleLimit must be at least 1");
  if (!primitive.isSetup()) {
    throw InvalidArgument("primitive '" + primitive.name() + "' was not set up before planning");
  }
  PlanResult result;
  result.primitive = primitive.name();
  result.candidates = static_cast<int>(order.size());

  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const EvaluationRequest evaluationRequest{request.stop, request.predictNextStates,
                                            request.pushClearance};
  auto enough = [&] {
    return !request.evaluateAll && result.feasibleCount >= request.feasibleLimit;
  };
  detail::ParallelLoop loop(request.threads);
  const std::size_t batch = static_cast<std::size_t>(request.threads * kBatchPerThread);
  std::size_t done = 0;
  double evaluationSeconds = 0.0;  // summed over the evaluations kept in the result
  while (done < order.size()) {
    if (request.stop()) {
      result.terminated = true;
      break;
    }
    const std::size_t end =
        request.evaluateAll ? order.size() : std::min(order.size(), done + batch);
    std::vector<ActionOutcome> evaluations(end - done);
    std::vector<double> durations(end - done, 0.0);
    std::vector<double> finishedAt(end - done, 0.0);  // seconds since t0
    loop.run(evaluations.size(), 1, [&](std::size_t begin, std::size_t stop) {
      for (std::size_t i = begin; i < stop; ++i) {
        const auto start = std::chrono::steady_clock::now();
        evaluations[i] = primitive.evaluate(context, order[done + i], evaluationRequest);
        const auto finish = std::chrono::steady_clock::now();
        durations[i] = std::chrono::duration<double>(finish - start).count();
        finishedAt[i] = std::chrono::duration<double>(finish - t0).count();
      }
    });
    // The first feasible one is known once it and every candidate before it have finished; the
    // rest of its batch (evaluated only to keep threads busy) does not count.
    double knownAt = 0.0;
    for (std::size_t i = 0; i < evaluations.size(); ++i) {
      knownAt = std::max(knownAt, finishedAt[i]);
      auto& evaluation = evaluations[i];
      if (enough()) break;  // evaluated past the last feasible one asked for: not in the result
      if (evaluation.reasonCode == reason::kBudgetExhausted) {
        result.terminated = true;  // this one and the rest of its batch have no verdict
        break;
      }
      evaluation.action.primitive = result.primitive;
      if (evaluation.feasible) {
        ++result.feasibleCount;
        if (!result.firstFeasible) {
          result.firstFeasible = result.evaluations.size();
          result.timeToFirstS = knownAt;
        }
      } else {
        ++result.rejections[evaluation.reasonCode];
      }
      evaluationSeconds += durations[i];
      result.counts += evaluation.counts;
      result.evaluations.push_back(std::move(evaluation));
    }
    done = end;
    if (result.terminated || enough()) break;
  }
  if (!result.firstFeasible) result.timeToFirstS = seconds();
  // Each evaluation timed on its own thread: the cost of one evaluation, without the batching
  // and thread start-up that time-to-first includes.
  result.timePerEvaluationS =
      evaluationSeconds / static_cast<double>(std::max<std::size_t>(1, result.evaluations.size()));
  return result;
}

}  // namespace clutterplan
