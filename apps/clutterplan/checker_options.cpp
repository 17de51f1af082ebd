#include "checker_options.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <fmt/ranges.h>

#include <iostream>

#include "clutterplan/io/primitive_parameters.hpp"
#include "clutterplan/viz/check_svg.hpp"

namespace clutterplan::app {

std::shared_ptr<CheckerOptions> addCheckerOptions(CLI::App& command) {
  auto options = std::make_shared<CheckerOptions>();
  command.add_option("--checker", options->checker, "Cross-checker plugin")->capture_default_str();
  command.add_option("--position-tolerance", options->tolerance.position,
                     "Largest predicted-vs-simulated final position error that agrees [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.add_option("--yaw-tolerance", options->tolerance.yawDeg,
                     "Largest predicted-vs-simulated final yaw error that agrees [deg]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return options;
}

bool checkerAvailableReporting(const PluginRegistry& registry, const std::string& name) {
  if (registry.find(kCheckerKind, name)) return true;
  try {
    registry.createChecker(name);  // throws the registry's message: what is available, and why not
  } catch (const PluginError& e) {
    spdlog::error("{}", e.what());
  }
  return false;
}

std::optional<ReadyChecker> prepareCheckerReporting(const PluginRegistry& registry,
                                                    const std::string& name, const Scene& scene) {
  std::shared_ptr<PlanChecker> checker;
  try {
    checker = registry.createChecker(name);
  } catch (const PluginError& e) {
    spdlog::error("{}", e.what());
    return std::nullopt;
  }
  Diagnostics diagnostics;
  auto parameters = resolvePrimitiveParameters(scene, name, checker->parameters(), diagnostics);
  std::cerr << diagnostics.format();
  if (!parameters) return std::nullopt;
  return ReadyChecker{std::move(checker), std::move(*parameters)};
}

void printCheckSummary(const GraspCheck& check) {
  std::cout << fmt::format("{} replay: target {}, {} the plan (tolerance {:g} mm, {:g} deg)\n",
                           check.engine, check.targetGrasped() ? "grasped" : "NOT grasped",
                           check.agrees() ? "agrees with" : "DISAGREES with",
                           check.tolerance.position * 1e3, check.tolerance.yawDeg);
  for (const auto& p : check.pressures) {
    std::cout << fmt::format("{}: target {}, {} contact(s), {} steps\n", replayLabel(p),
                             p.targetGrasped ? "grasped" : "not grasped", p.contacts.size(),
                             p.steps);
    for (const auto& o : p.objects) {
      if (!o.predictedMoved && !o.simulatedMoved) continue;
      std::cout << fmt::format(
          "  {:<14} predicted [{:.4f}, {:.4f}, {:.1f}]  simulated [{:.4f}, {:.4f}, {:.1f}]  error "
          "{:.1f} mm, {:.1f} deg{}\n",
          o.name, o.predictedFinal.x(), o.predictedFinal.y(), o.predictedFinal.yawDegrees(),
          o.simulatedFinal.x(), o.simulatedFinal.y(), o.simulatedFinal.yawDegrees(),
          o.positionError * 1e3, o.yawErrorDeg, o.yawChecked ? "" : " (disc: yaw not checked)");
    }
    for (const auto& why : p.disagreements) std::cout << "  disagrees: " << why << "\n";
  }
}

void printTaskCheck(const TaskPlanCheck& check) {
  int agreeing = 0;
  for (const auto& r : check.replays) agreeing += r.agrees;
  std::cout << fmt::format("check ({}): {} of {} replay{} of the whole plan agree{}\n",
                           check.engine, agreeing, check.replays.size(),
                           check.replays.size() == 1 ? "" : "s",
                           check.agrees() ? "" : "; the plan does not come true");
  for (const auto& r : check.replays) {
    std::vector<std::string> pressures;
    for (auto p : r.objectPressures) pressures.push_back(toString(p));
    for (const auto& why : r.disagreements) {
      std::cout << fmt::format("  [{}] {}\n", fmt::join(pressures, ","), why);
    }
  }
}

}  // namespace clutterplan::app
