#include "clutterplan/planning/scene_state.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "clutterplan/core/seed.hpp"

namespace clutterplan {

SceneState SceneState::initial(const Scene& scene) {
  SceneState state;
  state.objects.resize(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& object = scene.objects[i];
    auto& samples = state.objects[i];
    samples.push_back({object.X_WO, std::nullopt});
    if (!object.uncertainty || scene.planner.uncertaintySamples <= 0) continue;
    std::mt19937_64 rng(mixSeed(scene.planner.seed, i));
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int k = 0; k < scene.planner.uncertaintySamples; ++k) {
      const double dx = object.uncertainty->sigmaX * normal(rng);
      const double dy = object.uncertainty->sigmaY * normal(rng);
      const double dyaw = object.uncertainty->sigmaYaw * normal(rng);
      samples.push_back(
          {Pose2(object.X_WO.x() + dx, object.X_WO.y() + dy, wrapAngle(object.X_WO.yaw() + dyaw)),
           std::nullopt});
    }
  }
  return state;
}

std::optional<std::size_t> SceneState::nominalSample(std::size_t object,
                                                     PressureDistribution pressure) const {
  const auto& samples = objects.at(object);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (samples[k].admits(pressure)) return k;
  }
  return std::nullopt;
}

std::optional<std::string> stateProblem(const Scene& scene, const SceneState& state) {
  if (state.objects.size() != scene.objects.size()) {
    return fmt::format("the state has {} objects, the scene {}", state.objects.size(),
                       scene.objects.size());
  }
  for (std::size_t i = 0; i < state.objects.size(); ++i) {
    const std::string& name = scene.objects[i].name;
    if (state.objects[i].empty()) return fmt::format("object '{}' has no pose sample", name);
    for (const auto& sample : state.objects[i]) {
      const Pose2& X = sample.X_WO;
      if (!std::isfinite(X.x()) || !std::isfinite(X.y()) || !std::isfinite(X.yaw())) {
        return fmt::format("object '{}' has a pose sample that is not finite", name);
      }
      const auto& pressures = scene.physics.pressure;
      if (sample.pressure &&
          std::find(pressures.begin(), pressures.end(), *sample.pressure) == pressures.end()) {
        return fmt::format(
            "object '{}' has a sample committed to pressure {}, which the scene's "
            "physics.pressure does not list",
            name, toString(*sample.pressure));
      }
    }
  }
  return std::nullopt;
}

}  // namespace clutterplan
