#include "clutterplan/viz/push_svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "clutterplan/geometry/convex_hull.hpp"
#include "clutterplan/viz/scene_svg.hpp"

namespace clutterplan {
namespace {

// Spacing of the ghosted poses drawn along a trajectory [m of hand travel].
constexpr double kGhostSpacing = 0.01;

std::vector<Vec2> placedOutline(const Shape& shape, const Pose2& X_WS) {
  std::vector<Vec2> out;
  for (const auto& p : shape.polygonApproximation(48)) out.push_back(X_WS * p);
  return out;
}

}  // namespace

const char* pressureColour(PressureDistribution pressure) {
  switch (pressure) {
    // Far from every rejection reason's colour (reasonColour), so that a plan's predictions
    // and its candidates' arrows cannot be mistaken for each other (a test checks the distance).
    case PressureDistribution::kCenter:
      return "#d500f9";
    case PressureDistribution::kPeriphery:
      return "#64dd17";
    case PressureDistribution::kUniform:
      return "#00b0ff";
  }
  return "#000000";
}

void drawHandPush(SvgCanvas& canvas, const Hand& hand, const Pose2& X_WH0, double distance) {
  const Vec2 displacement = distance * X_WH0.xAxis();
  const Pose2 X_WH1(X_WH0.translation() + displacement, X_WH0.yaw());
  canvas.beginGroup("hand");
  for (const auto& part : hand.parts()) {
    const auto start = placedOutline(part.placed.shape, X_WH0 * part.placed.X_PS);
    std::vector<Vec2> swept = start;
    for (const auto& p : start) swept.push_back(p + displacement);
    canvas.polygon(convexHull(swept), SvgStyle{"#ffd54f", "none", 0.0, 0.25, ""});
  }
  for (const auto& part : hand.parts()) {
    canvas.shape(part.placed.shape, X_WH0 * part.placed.X_PS, SvgStyle{"none", "#5d4037", 1.2, 1.0, "4 3"});
    canvas.shape(part.placed.shape, X_WH1 * part.placed.X_PS, SvgStyle{"#bcaaa4", "#3e2723", 1.5, 0.9, ""});
  }
  canvas.arrow(X_WH0.translation(), X_WH1.translation(), SvgStyle{"none", "#3e2723", 1.2, 1.0, "2 2"});
  canvas.endGroup();
}

// `isolated`: the quasi-static engine's objects-in-isolation prediction, whose collisions are
// predicted; otherwise a full-contact replay, whose collisions are contacts that happened.
void drawPrediction(SvgCanvas& canvas, const Scene& scene, const ScenePushPrediction& prediction,
                    bool isolated) {
  canvas.beginGroup("predictions");
  for (const auto& object : prediction.objects) {
    if (!object.result.moved) continue;
    const auto& shape = scene.objects[object.objectIndex].shape;
    const std::string colour = pressureColour(object.pressure);
    double nextGhost = 0.0;
    std::vector<Vec2> path;
    for (const auto& sample : object.trajectory_W) {
      path.push_back(sample.X_H0O.translation());
      if (sample.travel + 1e-12 >= nextGhost) {
        canvas.shape(shape, sample.X_H0O, SvgStyle{"none", colour, 0.6, 0.25, ""});
        nextGhost += kGhostSpacing;
      }
    }
    canvas.polyline(path, SvgStyle{"none", colour, 1.5, 0.9, ""});
    canvas.shape(shape, object.trajectory_W.back().X_H0O, SvgStyle{"none", colour, 2.0, 1.0, ""});
  }
  canvas.endGroup();
  // One label per pair that meets (the pressure distributions it happens under listed in it),
  // each below the previous one near it, so that labels never overlap.
  canvas.beginGroup("collisions");
  struct Label {
    Vec2 at;
    double travel;
    std::string pressures;
  };
  std::map<std::pair<std::string, std::string>, Label> labels;
  for (const auto& c : prediction.collisions) {
    Vec2 at = Vec2::Zero();
    if (const auto* mover = scene.findObject(c.a)) {
      for (const auto& object : prediction.objects) {
        if (scene.objects[object.objectIndex].name == mover->name && object.pressure == c.pressure) {
          at = poseAtTravel(object.trajectory_W, c.travel).translation();
        }
      }
    } else if (const auto* obstacle = scene.findObstacle(c.b)) {
      at = obstacle->X_WO.translation();
    }
    const SvgStyle red{"none", "#d50000", 2.5, 1.0, ""};
    const double r = 0.006;
    canvas.line(at - Vec2(r, r), at + Vec2(r, r), red);
    canvas.line(at - Vec2(r, -r), at + Vec2(r, -r), red);
    auto [it, fresh] = labels.try_emplace({c.a, c.b}, Label{at, c.travel, toString(c.pressure)});
    if (!fresh) {
      it->second.travel = std::min(it->second.travel, c.travel);
      it->second.pressures += std::string(", ") + toString(c.pressure);
    }
  }
  std::vector<Vec2> placed;
  for (const auto& [pair, label] : labels) {
    Vec2 at = label.at + Vec2(0.0, 0.012);
    for (const Vec2& other : placed) {
      if ((other - at).norm() < 0.012) at = other - Vec2(0.0, 0.012);
    }
    placed.push_back(at);
    canvas.text(
        at,
        fmt::format("{} {} {} from {:.1f} cm ({})", pair.first, isolated ? "hits" : "touches",
                    pair.second, label.travel * 100, label.pressures),
        10.0, "middle", "#d50000");
  }
  canvas.endGroup();
}

std::string renderPushSvg(const Scene& scene, const ScenePushRequest& request,
                          const ScenePushPrediction& prediction, const std::string& engine) {
  auto [lo, hi] = sceneBounds(scene);
  const Vec2 end = request.X_WH0.translation() + prediction.distance * request.X_WH0.xAxis();
  for (const auto& part : scene.hand.parts()) {
    for (const Pose2& X : {request.X_WH0, Pose2(end, request.X_WH0.yaw())}) {
      for (const auto& p : placedOutline(part.placed.shape, X * part.placed.X_PS)) {
        lo = lo.cwiseMin(p - Vec2::Constant(0.02));
        hi = hi.cwiseMax(p + Vec2::Constant(0.02));
      }
    }
  }
  for (const auto& object : prediction.objects) {
    for (const auto& sample : object.trajectory_W) {
      const double r = scene.objects[object.objectIndex].shape.boundingRadius() + 0.01;
      lo = lo.cwiseMin(sample.X_H0O.translation() - Vec2::Constant(r));
      hi = hi.cwiseMax(sample.X_H0O.translation() + Vec2::Constant(r));
    }
  }
  SvgCanvas canvas(lo, hi, 1500.0, 56.0);
  drawHandPush(canvas, scene.hand, request.X_WH0, prediction.distance);
  drawScene(canvas, scene);
  const bool isolated = engine == "quasistatic";
  drawPrediction(canvas, scene, prediction, isolated);
  canvas.textPx(10.0, 22.0,
                fmt::format("push of {:.1f} cm in '{}' ({}): {} {}", prediction.distance * 100,
                            scene.name, engine, prediction.collisions.size(),
                            isolated ? "predicted collision(s)" : "contact(s)"),
                14.0);
  double x = 10.0;
  x += canvas.legendEntry(x, 40.0, "hand at the start (dashed)",
                          SvgStyle{"none", "#5d4037", 1.2, 1.0, "4 3"});
  x += canvas.legendEntry(x, 40.0, "hand at the end", SvgStyle{"#bcaaa4", "#3e2723", 1.0, 0.9, ""});
  x += canvas.legendEntry(x, 40.0, "area it sweeps", SvgStyle{"#ffd54f", "none", 0.0, 0.5, ""});
  for (auto pressure : scene.physics.pressure) {
    x += canvas.legendEntry(
        x, 40.0, fmt::format("{} pressure: poses every cm, path, final pose", toString(pressure)),
        SvgStyle{"none", pressureColour(pressure), 2.0, 1.0, ""});
  }
  x += canvas.legendEntry(x, 40.0, isolated ? "predicted collision" : "contact",
                          SvgStyle{"none", "#d50000", 2.5, 1.0, ""});
  canvas.scaleBar(0.1);
  return canvas.str("clutterplan push in " + scene.name);
}

}  // namespace clutterplan
