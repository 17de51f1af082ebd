#include "clutterplan/experiments/task_study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>

#include "clutterplan/core/error.hpp"
#include "clutterplan/experiments/bench_statistics.hpp"
#include "clutterplan/planning/planner.hpp"
#include "clutterplan/scene/scene_generator.hpp"

namespace clutterplan {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TaskStudyRun runScene(const TaskStudyOptions& o, int cylinders, std::uint64_t seed) {
  DenseShelfOptions shelf;
  shelf.cylinders = cylinders;
  shelf.seed = seed;
  const Scene scene = generateDenseShelf(shelf);
  const auto model = o.pushModel ? o.pushModel(scene) : std::make_shared<const DirectPushModel>();
  TaskStudyRun run;
  run.cylinders = cylinders;
  run.seed = seed;

  auto t0 = std::chrono::steady_clock::now();
  PlanRequest single;
  single.threads = o.threads;
  single.seed = scene.planner.seed;
  const PlanResult alone = runPlanner(*o.single, PlanningContext(scene, model), single);
  run.singleTimeS = secondsSince(t0);
  run.singleSolved = alone.plan() != nullptr;

  TaskRequest request = taskRequestFor(scene);
  request.timeBudgetS = o.timeBudgetS;
  request.nodeBudget = o.nodeBudget;
  request.threads = o.threads;
  request.pushClearance = o.pushClearance;
  // The same grasp, but the hand must get to its start: the paper's planner puts it there.
  request.maxActions = 1;
  run.singleReached = planTask(scene, {o.single}, model, request).plan.has_value();

  request.maxActions = o.maxActions;
  t0 = std::chrono::steady_clock::now();
  const TaskResult task = planTask(scene, o.primitives, model, request);
  run.taskTimeS = secondsSince(t0);
  run.taskSolved = task.plan.has_value();
  run.actions = task.plan ? static_cast<int>(task.plan->steps.size()) : 0;
  run.taskFirstPlanS = task.timeToFirstPlanS;
  run.handTravel = task.plan ? task.plan->handTravel : 0.0;
  run.nodesExpanded = task.nodesExpanded;
  run.terminated = task.terminated;
  if (o.check && task.plan) run.agrees = o.check(scene, *task.plan);
  run.fallbackShare = task.counts.fallbackShare();
  return run;
}

}  // namespace

TaskStudyResult runTaskStudy(const TaskStudyOptions& o) {
  if (o.cylinders.empty()) throw InvalidArgument("the task study needs cylinder counts");
  for (int n : o.cylinders) {
    if (n < 1) throw InvalidArgument(fmt::format("a shelf needs at least one cylinder, got {}", n));
  }
  if (o.scenesPerCount < 1) throw InvalidArgument("the task study needs at least one scene");
  if (!o.single || o.primitives.empty()) {
    throw InvalidArgument("the task study needs its primitives and a single-grasp baseline");
  }
  const auto t0 = std::chrono::steady_clock::now();
  TaskStudyResult result;
  result.single = o.single->name();
  result.checked = static_cast<bool>(o.check);
  for (const auto& p : o.primitives) result.primitives.push_back(p->name());
  const std::size_t total = o.cylinders.size() * static_cast<std::size_t>(o.scenesPerCount);
  for (int n : o.cylinders) {
    TaskStudyRow row;
    row.cylinders = n;
    std::vector<double> times;
    std::vector<double> firstPlans;
    double actions = 0.0;
    for (int k = 0; k < o.scenesPerCount; ++k) {
      const TaskStudyRun run = runScene(o, n, o.seed + static_cast<std::uint64_t>(k));
      ++row.scenes;
      row.singleSolved += run.singleSolved;
      row.singleReached += run.singleReached;
      row.taskSolved += run.taskSolved;
      row.terminated += run.terminated;
      row.checked += run.agrees.has_value();
      row.agreed += run.agrees.value_or(false);
      times.push_back(run.taskTimeS);
      if (run.taskSolved) firstPlans.push_back(run.taskFirstPlanS);
      actions += run.actions;
      result.runs.push_back(run);
      if (o.progress) o.progress(result.runs.size(), total);
    }
    row.medianTaskTimeS = median(times);
    row.p90TaskTimeS = percentile(times, 90.0);
    row.medianFirstPlanS = firstPlans.empty() ? 0.0 : median(firstPlans);
    row.meanActions = row.taskSolved > 0 ? actions / row.taskSolved : 0.0;
    result.rows.push_back(row);
  }
  result.seconds = secondsSince(t0);
  return result;
}

std::string taskStudyCsv(const TaskStudyResult& result) {
  std::string out =
      "cylinders,seed,single_solved,single_time_s,single_reached,task_solved,actions,task_time_s,"
      "first_plan_s,nodes_expanded,terminated,hand_travel_m,fallback_share,agrees\n";
  for (const auto& r : result.runs) {
    out += fmt::format("{},{},{},{:.6f},{},{},{},{:.6f},{:.6f},{},{},{:.4f},{:.4f},{}\n",
                       r.cylinders, r.seed, r.singleSolved ? 1 : 0, r.singleTimeS,
                       r.singleReached ? 1 : 0, r.taskSolved ? 1 : 0, r.actions, r.taskTimeS,
                       r.taskFirstPlanS, r.nodesExpanded, r.terminated ? 1 : 0, r.handTravel,
                       r.fallbackShare, r.agrees ? (*r.agrees ? "1" : "0") : "");
  }
  return out;
}

std::string taskStudyMarkdown(const TaskStudyResult& result, const std::string& command) {
  std::string out = fmt::format(
      "# The task planner on dense shelves\n\n`{}` ({:.0f} s). Task planner: {}; baseline: {} "
      "alone, its hand put at its start as in the paper, and reached from the rest pose as the "
      "task planner's must be.\n\n| cylinders | scenes | {} alone | of them reached | task "
      "planner | median time [s] | 90th pct. [s] | first plan, median of solved [s] | actions "
      "per plan | budget cut |{}\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|{}\n",
      command, result.seconds, fmt::join(result.primitives, " + "), result.single, result.single,
      result.checked ? " agree in the replay |" : "", result.checked ? "---:|" : "");
  auto share = [](int k, int n) {
    return fmt::format("{} ({:.0f} %)", k, 100.0 * k / std::max(1, n));
  };
  for (const auto& r : result.rows) {
    out += fmt::format("| {} | {} | {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.2f} | {} |{}\n",
                       r.cylinders, r.scenes, share(r.singleSolved, r.scenes),
                       share(r.singleReached, r.scenes), share(r.taskSolved, r.scenes),
                       r.medianTaskTimeS, r.p90TaskTimeS, r.medianFirstPlanS, r.meanActions,
                       r.terminated, result.checked ? " " + share(r.agreed, r.checked) + " |" : "");
  }
  return out;
}

}  // namespace clutterplan
