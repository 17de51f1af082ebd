#include "bench_check.hpp"

#include "clutterplan/core/seed.hpp"
#include "clutterplan/planning/grasp_check.hpp"

namespace clutterplan::app {

std::optional<BenchCheck> benchCheckFrom(const PluginRegistry& registry, const std::string& name,
                                         const CheckTolerance& tolerance,
                                         const PerturbationOptions& perturbation) {
  if (!registry.find(kCheckerKind, name)) return std::nullopt;
  std::shared_ptr<const PlanChecker> checker = registry.createChecker(name);
  // Generated scenes carry no planner.params: the checker's declared defaults.
  auto parameters = std::make_shared<const ParameterSet>(checker->parameters());
  return BenchCheck([checker, parameters, tolerance, perturbation](
                        const Scene& scene,
                        const PlanResult& result) -> std::optional<BenchCheckVerdict> {
    const ActionOutcome& plan = *result.plan();
    const GraspCheck check = checkGrasp(*checker, *parameters, scene, plan.action, tolerance);
    BenchCheckVerdict verdict;
    verdict.targetGrasped = check.targetGrasped();
    verdict.agrees = check.agrees();
    if (perturbation.draws > 0) {
      PerturbationOptions options = perturbation;
      options.seed = mixSeed(perturbation.seed, scene.planner.seed);
      const PerturbationCheck perturbed =
          checkUnderPerturbation(*checker, *parameters, scene, plan.action, options);
      verdict.perturbedDraws = static_cast<int>(perturbed.replays.size());
      verdict.perturbedSucceeded = perturbed.succeeded();
    }
    for (const auto& pressure : check.pressures) {
      verdict.contacts += static_cast<int>(pressure.contacts.size());
      for (const auto& object : pressure.objects) {
        if (!object.predictedMoved && !object.simulatedMoved) continue;
        const SceneObject* source = scene.findObject(object.name);
        verdict.movedObjects.push_back({object.name, object.pressure, source && source->target,
                                        object.positionError, object.yawErrorDeg,
                                        object.yawChecked});
      }
    }
    return verdict;
  });
}

}  // namespace clutterplan::app
