#include "clutterplan/viz/plan_svg.hpp"

#include <fmt/format.h>

#include <map>

#include "clutterplan/viz/push_svg.hpp"
#include "clutterplan/viz/scene_svg.hpp"

namespace clutterplan {
namespace {

// Length of the arrow drawn for an evaluated candidate [m].
constexpr double kCandidateArrow = 0.06;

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

std::string renderPlanSvg(const Scene& scene, const PlanResult& result) {
  auto [lo, hi] = sceneBounds(scene, 0.12);
  SvgCanvas canvas(lo, hi, 1500.0, 56.0);
  const Pose2& X_WT = scene.target().X_WO;

  canvas.beginGroup("candidates");
  std::map<std::string, int> shown;
  for (const auto& e : result.evaluations) {
    if (result.plan() == &e) continue;
    const double yaw = degToRad(e.action.candidate.approachDeg);
    const Vec2 u(std::cos(yaw), std::sin(yaw));
    const Vec2 tip = X_WT.translation() + e.action.candidate.lateralOffset * perp(u) -
                     0.5 * scene.target().shape.boundingRadius() * u;
    const Vec2 tail =
        e.reasonCode == reason::kNoStartPose || e.action.X_WH_start.translation().isZero()
            ? tip - kCandidateArrow * u
            : e.action.X_WH_start.translation();
    const std::string colour = reasonColour(e.reasonCode);
    canvas.arrow(tail, tip, SvgStyle{"none", colour, 1.0, 0.35, ""}, 5.0);
    ++shown[e.feasible ? "feasible" : e.reasonCode];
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
  double x = 10.0;
  for (const auto& [code, count] : shown) {
    const std::string label = fmt::format("{} ({})", code, count);
    canvas.textPx(x, 40.0, label, 10.0, "start", reasonColour(code == "feasible" ? "" : code));
    x += 7.0 * static_cast<double>(label.size()) + 12.0;
  }
  canvas.scaleBar(0.1);
  return canvas.str("clutterplan plan in " + scene.name);
}

}  // namespace clutterplan
