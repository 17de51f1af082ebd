#pragma once
// `--uncertainty σx,σy,σyaw_deg [--samples N]` of the scene-generating commands (generate, bench).
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "clutterplan/scene/scene_generator.hpp"

namespace clutterplan::app {

struct UncertaintyOption {
  std::vector<double> sigmas;  // σx [m], σy [m], σyaw [deg]; empty without --uncertainty
  int samples = 10;            // planner.uncertainty_samples, with --uncertainty

  /// Sets generator.uncertainty and uncertaintySamples when --uncertainty was given.
  void applyTo(SceneGeneratorOptions& generator) const;
  /// " --uncertainty a,b,c --samples N", or empty: for the command lines written into outputs.
  std::string commandLine() const;
};

/// Adds both options to `command` (--samples needs --uncertainty).
std::shared_ptr<UncertaintyOption> addUncertaintyOption(CLI::App& command);

}  // namespace clutterplan::app
