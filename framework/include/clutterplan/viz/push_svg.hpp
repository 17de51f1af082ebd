#pragma once
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/viz/svg_canvas.hpp"

namespace clutterplan {

/// Colour used for one pressure distribution in every picture.
CLUTTERPLAN_API const char* pressureColour(PressureDistribution pressure);

/// Draws the hand at the start (dashed) and the end (solid) of a push and the region each hand
/// part sweeps.
CLUTTERPLAN_API void drawHandPush(SvgCanvas& canvas, const Hand& hand, const Pose2& X_WH0,
                                  double distance);

/// Draws each moved object's predicted trajectory (ghosted poses, COM path, final pose) per
/// pressure distribution, and marks predicted collisions.
CLUTTERPLAN_API void drawPrediction(SvgCanvas& canvas, const Scene& scene,
                                    const ScenePushPrediction& prediction);

/// The whole picture of a push: scene, hand start/end and sweep, predictions, collisions, legend.
CLUTTERPLAN_API std::string renderPushSvg(const Scene& scene, const ScenePushRequest& request,
                                          const ScenePushPrediction& prediction,
                                          const std::string& engine);

}  // namespace clutterplan
