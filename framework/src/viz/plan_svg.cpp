#include "clutterplan/viz/plan_svg.hpp"

#include <fmt/format.h>

#include <map>

#include "clutterplan/viz/push_svg.hpp"
#include "clutterplan/viz/scene_svg.hpp"

namespace clutterplan {
namespace {

// Length of the arrow drawn for an evaluated candidate [m].
constexpr double kCandidateArrow = 0.06;

// What every mark means: the hand, its sweep and the predictions (line 1), the candidates'
// arrows by verdict with their counts (line 2).
void drawPlanLegend(SvgCanvas& canvas, const Scene& scene, const PlanResult& result,
                    const std::map<std::string, int>& shown) {
  double x = 10.0;
  if (result.plan() != nullptr) {
    x += canvas.legendEntry(x, 40.0, "hand where the push starts (dashed)",
                            SvgStyle{"none", "#5d4037", 1.2, 1.0, "4 3"});
    x += canvas.legendEntry(x, 40.0, "hand where the fingers close",
                            SvgStyle{"#bcaaa4", "#3e2723", 1.0, 0.9, ""});
    x += canvas.legendEntry(x, 40.0, "area the hand sweeps",
                            SvgStyle{"#ffd54f", "none", 0.0, 0.5, ""});
    for (auto pressure : scene.physics.pressure) {
      x += canvas.legendEntry(x, 40.0,
                              fmt::format("path and final pose, {} pressure", toString(pressure)),
                              SvgStyle{"none", pressureColour(pressure), 2.0, 1.0, ""});
    }
  }
  x = 10.0;
  const double y = result.plan() != nullptr ? 54.0 : 40.0;
  x += canvas.legendEntry(x, y,
                          "arrows: candidates by verdict:", SvgStyle{"none", "none", 0.0, 0.0, ""});
  for (const auto& [code, count] : shown) {
    const bool feasible = code == "feasible";
    const std::string label =
        feasible && result.plan() != nullptr
            ? fmt::format("feasible ({}, the chosen one drawn as the hand)", count)
            : fmt::format("{} ({})", code, count);
    x += canvas.legendEntry(x, y, label,
                            SvgStyle{"none", reasonColour(feasible ? "" : code), 2.0, 1.0, ""},
                            reasonColour(feasible ? "" : code));
  }
}

}  // namespace

const char* reasonColour(const std::string& code) {
  static const std::map<std::string, const char*> colours = {
      {"", "#2e7d32"},
      {reason::kHandHitsObstacle, "#c62828"},
      {reason::kPushedObjectCollides, "#ef6c00"},
      {reason::kPushedOffSupport, "#8d6e63"},
      {reason::kTargetTooWide, "#9e9d24"},
      {reason::kTargetNotHeld, "#5d4037"},
      {reason::kTargetNotGraspable, "#6a1b9a"},
      {reason::kHandBlocked, "#ad1457"},
      {reason::kTouchesOtherObject, "#1565c0"},
      {reason::kTargetMoves, "#00838f"},
      {reason::kNoStartPose, "#616161"}};
  auto it = colours.find(code);
  return it == colours.end() ? "#424242" : it->second;
}

CandidateArrow candidateArrow(const Scene& scene, const ActionOutcome& e) {
  const double yaw = degToRad(e.action.candidate.approachDeg);
  const Vec2 u(std::cos(yaw), std::sin(yaw));
  const Vec2 tip = scene.target().X_WO.translation() + e.action.candidate.lateralOffset * perp(u) -
                   0.5 * scene.target().shape.boundingRadius() * u;
  const bool noStart =
      e.reasonCode == reason::kNoStartPose || e.action.X_WH_start.translation().isZero();
  return {noStart ? tip - kCandidateArrow * u : e.action.X_WH_start.translation(), tip};
}

std::string renderPlanSvg(const Scene& scene, const PlanResult& result) {
  auto [lo, hi] = sceneBounds(scene, 0.12);
  SvgCanvas canvas(lo, hi, 1500.0, 70.0);  // room for two legend lines

  // Rejected candidates first, feasible ones over them: with --all the many rejections would
  // hide the few that work.
  canvas.beginGroup("candidates");
  std::map<std::string, int> shown;
  for (const bool feasibleLayer : {false, true}) {
    for (const auto& e : result.evaluations) {
      if (e.feasible != feasibleLayer) continue;
      ++shown[e.feasible ? "feasible" : e.reasonCode];
      if (result.plan() == &e) continue;  // the chosen grasp is drawn as the hand below
      const auto [tail, tip] = candidateArrow(scene, e);
      canvas.arrow(tail, tip,
                   SvgStyle{"none", reasonColour(e.reasonCode), e.feasible ? 1.8 : 1.0,
                            e.feasible ? 0.9 : 0.35, ""},
                   e.feasible ? 6.0 : 5.0);
    }
  }
  canvas.endGroup();

  drawScene(canvas, scene);
  if (const ActionOutcome* outcome = result.plan()) {
    const PlannedAction* plan = &outcome->action;
    drawHandPush(canvas, scene.hand, plan->X_WH_start, plan->pushDistance);
    canvas.beginGroup("predicted");
    for (const auto& o : plan->predicted) {
      if (!o.moved) continue;
      const SceneObject* object = scene.findObject(o.name);
      const std::string colour = pressureColour(o.pressure);
      std::vector<Vec2> path;
      for (const auto& X : o.path) path.push_back(X.translation());
      canvas.polyline(path, SvgStyle{"none", colour, 1.5, 0.9, ""});
      canvas.shape(object->shape, o.final, SvgStyle{"none", colour, 2.0, 1.0, ""});
    }
    canvas.endGroup();
    canvas.textPx(10.0, 22.0,
                  fmt::format("{} in '{}': grasp at approach {:g} deg, offset {:.3f} m, push {:.3f} m "
                              "({} evaluated, {} feasible)",
                              result.primitive, scene.name, plan->candidate.approachDeg,
                              plan->candidate.lateralOffset, plan->pushDistance,
                              result.evaluations.size(), result.feasibleCount),
                  13.0);
  } else {
    canvas.textPx(10.0, 22.0,
                  fmt::format("{} in '{}': no feasible grasp among {} candidates", result.primitive,
                              scene.name, result.evaluations.size()),
                  13.0, "start", "#b71c1c");
  }
  drawPlanLegend(canvas, scene, result, shown);
  canvas.scaleBar(0.1);
  return canvas.str("clutterplan plan in " + scene.name);
}

}  // namespace clutterplan
