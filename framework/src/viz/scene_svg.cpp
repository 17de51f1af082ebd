#include "clutterplan/viz/scene_svg.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace clutterplan {
namespace {

const SvgStyle kObstacleStyle{"#9e9e9e", "#424242", 1.0, 1.0, ""};
const SvgStyle kObjectStyle{"#90caf9", "#1565c0", 1.2, 1.0, ""};
const SvgStyle kTargetStyle{"#a5d6a7", "#1b5e20", 2.0, 1.0, ""};

void growBounds(Vec2& lo, Vec2& hi, const Shape& shape, const Pose2& X_WS) {
  for (const auto& p : shape.polygonApproximation(32)) {
    const Vec2 q = X_WS * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
}

// A short x axis (red) and y axis (green) at the object's frame: the COM and its orientation.
void drawFrame(SvgCanvas& canvas, const Pose2& X_WO, double length) {
  const SvgStyle xStyle{"none", "#c62828", 1.2, 1.0, ""};
  const SvgStyle yStyle{"none", "#2e7d32", 1.2, 1.0, ""};
  canvas.line(X_WO.translation(), X_WO.translation() + length * X_WO.xAxis(), xStyle);
  canvas.line(X_WO.translation(), X_WO.translation() + length * X_WO.yAxis(), yStyle);
}

}  // namespace

std::pair<Vec2, Vec2> sceneBounds(const Scene& scene, double margin) {
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const auto& o : scene.objects) growBounds(lo, hi, o.shape, o.X_WO);
  for (const auto& o : scene.obstacles) growBounds(lo, hi, o.shape, o.X_WO);
  if (const auto& e = scene.support.extent) {
    lo = lo.cwiseMin(e->min);
    hi = hi.cwiseMax(e->max);
  }
  if (!lo.allFinite()) {
    lo = Vec2::Zero();
    hi = Vec2(0.1, 0.1);
  }
  return {lo - Vec2::Constant(margin), hi + Vec2::Constant(margin)};
}

void drawScene(SvgCanvas& canvas, const Scene& scene) {
  if (const auto& e = scene.support.extent) {  // the support's rim, dashed
    canvas.beginGroup("support");
    canvas.polygon({e->min, Vec2(e->max.x(), e->min.y()), e->max, Vec2(e->min.x(), e->max.y())},
                   SvgStyle{"none", "#8d6e63", 1.5, 1.0, "8 4"});
    canvas.endGroup();
  }
  canvas.beginGroup("obstacles");
  for (const auto& o : scene.obstacles) canvas.shape(o.shape, o.X_WO, kObstacleStyle);
  canvas.endGroup();
  canvas.beginGroup("objects");
  for (const auto& o : scene.objects) {
    canvas.shape(o.shape, o.X_WO, o.target ? kTargetStyle : kObjectStyle);
    drawFrame(canvas, o.X_WO, 0.4 * std::min(0.05, o.shape.boundingRadius()));
  }
  canvas.endGroup();
  canvas.beginGroup("labels");
  for (const auto& o : scene.obstacles) canvas.text(o.X_WO.translation(), o.name, 10.0, "middle", "#212121");
  for (const auto& o : scene.objects) {
    const Vec2 below = o.X_WO.translation() - Vec2(0.0, std::min(0.6 * o.shape.boundingRadius(), 0.03));
    canvas.text(below, o.target ? o.name + " (target)" : o.name, 11.0, "middle", "#0d0d0d");
  }
  canvas.endGroup();
}

std::string renderSceneSvg(const Scene& scene) {
  const auto [lo, hi] = sceneBounds(scene);
  SvgCanvas canvas(lo, hi, 1500.0, 56.0);
  drawScene(canvas, scene);
  canvas.textPx(10.0, 22.0, fmt::format("scene '{}': {} objects, {} obstacles", scene.name,
                                        scene.objects.size(), scene.obstacles.size()),
                14.0);
  double x = 10.0;
  x += canvas.legendEntry(x, 40.0, "obstacle", kObstacleStyle);
  x += canvas.legendEntry(x, 40.0, "movable object", kObjectStyle);
  x += canvas.legendEntry(x, 40.0, "target", kTargetStyle);
  x += canvas.legendEntry(x, 40.0, "object frame x", SvgStyle{"none", "#c62828", 1.2, 1.0, ""});
  x += canvas.legendEntry(x, 40.0, "object frame y", SvgStyle{"none", "#2e7d32", 1.2, 1.0, ""});
  if (scene.support.extent) {
    canvas.legendEntry(x, 40.0, "support's edge", SvgStyle{"none", "#8d6e63", 1.5, 1.0, "8 4"});
  }
  canvas.scaleBar(0.1);
  return canvas.str("clutterplan scene " + scene.name);
}

}  // namespace clutterplan
