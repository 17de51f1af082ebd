#pragma once
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/scene/scene.hpp"
#include "clutterplan/viz/svg_canvas.hpp"

namespace clutterplan {

/// World rectangle that holds every footprint of the scene, grown by `margin` metres.
CLUTTERPLAN_API std::pair<Vec2, Vec2> sceneBounds(const Scene& scene, double margin = 0.03);

/// Draws obstacles (grey), movable objects (blue) and the target (green) with their names and
/// COM frames onto `canvas`.
CLUTTERPLAN_API void drawScene(SvgCanvas& canvas, const Scene& scene);

/// A top-down picture of the scene with a title, a legend and a scale bar.
CLUTTERPLAN_API std::string renderSceneSvg(const Scene& scene);

}  // namespace clutterplan
