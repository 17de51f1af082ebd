#include "uncertainty_option.hpp"

#include <fmt/format.h>

#include "clutterplan/io/scene_limits.hpp"

namespace clutterplan::app {

void UncertaintyOption::applyTo(SceneGeneratorOptions& generator) const {
  if (sigmas.empty()) return;
  generator.uncertainty = PoseUncertainty{sigmas[0], sigmas[1], degToRad(sigmas[2])};
  generator.uncertaintySamples = samples;
}

std::string UncertaintyOption::commandLine() const {
  if (sigmas.empty()) return {};
  return fmt::format(" --uncertainty {},{},{} --samples {}", sigmas[0], sigmas[1], sigmas[2],
                     samples);
}

std::shared_ptr<UncertaintyOption> addUncertaintyOption(CLI::App& command) {
  auto option = std::make_shared<UncertaintyOption>();
  auto* uncertainty =
      command
          .add_option("--uncertainty", option->sigmas,
                      "Every object's pose uncertain by these standard deviations: σx,σy in "
                      "metres, σyaw in degrees")
          ->delimiter(',')
          ->expected(3)
          ->check(CLI::Validator(
              [](std::string& text) -> std::string {
                double value = 0.0;
                if (!CLI::detail::lexical_cast(text, value) || !(value >= 0.0 && value < 1e6)) {
                  return fmt::format("'{}' is not a standard deviation (a number >= 0)", text);
                }
                return {};
              },
              "σ >= 0"));
  command
      .add_option("--samples", option->samples,
                  "Uncertainty samples the scene is planned with (planner.uncertainty_samples)")
      ->check(CLI::Range(0, limits::kMaxUncertaintySamples))
      ->needs(uncertainty)
      ->capture_default_str();
  return option;
}

}  // namespace clutterplan::app
