#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/io/plan_output.hpp"
#include "clutterplan/io/primitive_parameters.hpp"
#include "clutterplan/viz/plan_svg.hpp"
#include "checker_options.hpp"
#include "command.hpp"
#include "plugin_options.hpp"
#include "push_model_options.hpp"
#include "scene_input.hpp"

namespace clutterplan::app {
namespace {

struct PlanOptions {
  std::string scene;
  std::string primitive;
  bool all = false;
  bool json = false;
  std::string svg;
  std::string out;
  std::optional<std::uint64_t> seed;
  int threads = 1;
  bool check = false;
};

void printSummary(const Scene& scene, const PlanResult& result) {
  const CandidateEvaluation* plan = result.plan();
  std::cout << fmt::format("{} in '{}': {} of {} candidates evaluated, {} feasible, {:.3f} ms to "
                           "the first, {:.1f} us per evaluation\n",
                           result.primitive, scene.name, result.evaluations.size(),
                           result.candidates, result.feasibleCount, result.timeToFirstS * 1e3,
                           result.timePerEvaluationS * 1e6);
  if (plan) {
    const Pose2& X = plan->X_WH_start;
    std::cout << fmt::format("grasp: approach {:g} deg, lateral offset {:.3f} m, start [{:.4f}, "
                             "{:.4f}, {:.1f}], push {:.3f} m\n",
                             plan->candidate.approachDeg, plan->candidate.lateralOffset, X.x(), X.y(),
                             X.yawDegrees(), plan->pushDistance);
    for (const auto& o : plan->predicted) {
      if (!o.moved) continue;
      std::cout << fmt::format("  moves '{}' ({}): [{:.4f}, {:.4f}, {:.1f}] -> [{:.4f}, {:.4f}, {:.1f}]\n",
                               o.name, toString(o.pressure), o.initial.x(), o.initial.y(),
                               o.initial.yawDegrees(), o.final.x(), o.final.y(), o.final.yawDegrees());
    }
  } else {
    std::cout << "no feasible grasp\n";
  }
  for (const auto& [code, count] : result.rejections) {
    std::cout << fmt::format("  rejected {:>4}: {}\n", count, code);
  }
}

}  // namespace

void registerPlanCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("plan", "Plan a grasp through clutter with an action primitive");
  addVersionFlag(*command);
  auto options = std::make_shared<PlanOptions>();
  command->add_option("SCENE", options->scene, "Scene file (YAML)")->required();
  command->add_option("--primitive", options->primitive,
                      "Action primitive (default: the scene's planner.primitive, else clutter_grasp)");
  command->add_flag("--all", options->all, "Evaluate every candidate, not only up to the first feasible");
  command->add_flag("--json", options->json, "Print the result as one JSON object");
  command->add_option("--svg", options->svg, "Draw the plan (and with --all every rejection) into this SVG file");
  command->add_option("--out", options->out, "Write the plan (scene + chosen grasp) as YAML for `check`");
  command->add_option("--seed", options->seed, "Seed of the evaluation order (default: the scene's planner.seed)");
  command->add_option("--threads", options->threads, "Worker threads")->check(CLI::Range(1, 256))->capture_default_str();
  command->add_flag("--check", options->check,
                    "Replay the plan with the cross-checker (--checker) and report; exit 5 if it disagrees");
  auto checkerOptions = addCheckerOptions(*command);
  auto plugins = addPluginOptions(*command);
  auto models = addPushModelOptions(*command);
  command->callback([&action, options, checkerOptions, plugins, models] {
    action = [options, checkerOptions, plugins, models] {
      auto scene = loadSceneReporting(options->scene);
      if (!scene) return toInt(ExitCode::kInvalidInput);
      const std::string name = options->primitive.empty() ? scene->planner.primitive : options->primitive;
      const PluginRegistry registry = loadPluginRegistry(*plugins);
      auto primitive = createPrimitiveReporting(registry, name);
      if (!primitive) return toInt(ExitCode::kInvalidInput);
      Diagnostics diagnostics;
      auto parameters = resolvePrimitiveParameters(*scene, name, primitive->parameters(), diagnostics);
      std::cerr << diagnostics.format();
      if (!parameters) return toInt(ExitCode::kInvalidInput);
      std::optional<ReadyChecker> checker;
      if (options->check) {
        if (!checkerAvailableReporting(registry, checkerOptions->checker)) return toInt(ExitCode::kUsageError);
        checker = prepareCheckerReporting(registry, checkerOptions->checker, *scene);
        if (!checker) return toInt(ExitCode::kInvalidInput);
      }
      for (const auto& [other, values] : scene->planner.params) {
        if (!registry.find(kPrimitiveKind, other) && !registry.find(kCheckerKind, other)) {
          spdlog::warn("{}: planner.params.{}: no primitive or checker '{}' is loaded; its values "
                       "are not checked",
                       options->scene, other, other);
        }
      }
      PlanningContext context(*scene, std::move(*parameters), makePushModel(*models, *scene));
      PlanRequest request;
      request.evaluateAll = options->all;
      request.threads = options->threads;
      request.seed = options->seed.value_or(scene->planner.seed);
      const PlanResult result = runPlanner(*primitive, context, request);
      std::optional<GraspCheck> check;
      if (checker && result.plan()) {
        const CandidateEvaluation& plan = *result.plan();
        check = checkGrasp(*checker->checker, checker->parameters, *scene,
                           {plan.X_WH_start, plan.pushDistance, plan.predicted},
                           checkerOptions->tolerance);
      }

      if (options->json) {
        std::cout << planResultToJson(*scene, result, {options->all, -1, check ? &*check : nullptr});
      } else {
        printSummary(*scene, result);
        if (check) printCheckSummary(*check);
      }
      if (!options->svg.empty()) {
        writeOutput(options->svg, renderPlanSvg(*scene, result));
        if (options->svg != "-") spdlog::info("wrote {}", options->svg);
      }
      if (!options->out.empty()) {
        if (result.plan()) {
          writeOutput(options->out, planFileToYaml(*scene, plannedGraspOf(result)));
          if (options->out != "-") spdlog::info("wrote {}", options->out);
        } else {
          spdlog::warn("no plan to write to {}", options->out);
        }
      }
      if (!result.plan()) return toInt(ExitCode::kNoFeasiblePlan);
      return toInt(check && !check->agrees() ? ExitCode::kCheckDisagrees : ExitCode::kSuccess);
    };
  });
}

}  // namespace clutterplan::app
