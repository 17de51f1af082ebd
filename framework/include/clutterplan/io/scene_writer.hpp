#pragma once
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// The scene as a scene file (docs/scene-format.md) that loadSceneString reads back to an equal
/// scene. Numbers are written in their shortest round-trip form; angles in degrees.
CLUTTERPLAN_API std::string sceneToYaml(const Scene& scene);

}  // namespace clutterplan
