#include "clutterplan/viz/task_plan_svg.hpp"

#include <fmt/format.h>

#include "clutterplan/viz/push_svg.hpp"
#include "clutterplan/viz/scene_svg.hpp"

namespace clutterplan {
namespace {

// One colour per step, repeating.
const char* stepColour(std::size_t step) {
  static const char* const colours[] = {"#1565c0", "#ef6c00", "#6a1b9a", "#00838f", "#ad1457"};
  return colours[step % (sizeof(colours) / sizeof(colours[0]))];
}

}  // namespace

std::string renderTaskPlanSvg(const Scene& scene, const TaskResult& result) {
  const std::vector<TaskStep>& steps =
      result.plan ? result.plan->steps : result.explanation.bestPartial;
  auto [lo, hi] = sceneBounds(scene, 0.12);
  for (const auto& step : steps) {
    for (const auto* poses : {&step.transit, &step.carry}) {
      for (const Pose2& X : *poses) {
        lo = lo.cwiseMin(X.translation() - Vec2::Constant(0.1));
        hi = hi.cwiseMax(X.translation() + Vec2::Constant(0.1));
      }
    }
  }
  SvgCanvas canvas(lo, hi, 1500.0, 56.0);
  drawScene(canvas, scene);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const TaskStep& step = steps[i];
    const std::string colour = stepColour(i);
    canvas.beginGroup(fmt::format("step_{}", i + 1));
    std::vector<Vec2> path;
    for (const Pose2& X : step.transit) path.push_back(X.translation());
    canvas.polyline(path, SvgStyle{"none", colour, 1.5, 0.9, "6 3"});
    drawHandPush(canvas, scene.hand, step.action.X_WH_start, step.action.pushDistance);
    std::vector<bool> drawn(scene.objects.size(), false);
    const bool places = step.action.X_WH_place.has_value();
    for (const auto& o : step.action.predicted) {
      const SceneObject* object = scene.findObject(o.name);
      const auto index = static_cast<std::size_t>(object - scene.objects.data());
      const bool lifted = places && index == step.action.candidate.object;
      if ((!o.moved && !lifted) || drawn[index]) continue;
      drawn[index] = true;
      canvas.shape(object->shape, lifted ? step.action.placedPose(o.final) : o.final,
                   SvgStyle{"none", colour, 2.0, 1.0, ""});
    }
    if (places) {  // carried above the scene: a dotted line to where it is set down
      canvas.polyline({step.action.X_WH_end().translation(), step.action.X_WH_place->translation()},
                      SvgStyle{"none", colour, 1.2, 0.9, "1 3"});
      canvas.text(step.action.X_WH_place->translation(), fmt::format("{} set down", i + 1), 11.0,
                  "middle", colour);
    }
    canvas.text(step.action.X_WH_start.translation() - 0.03 * step.action.X_WH_start.xAxis(),
                fmt::format("{}", i + 1), 16.0, "middle", colour);
    canvas.endGroup();
  }
  const std::string title =
      result.plan ? fmt::format("task plan in '{}': {} action{}, hand travel {:.3f} m", scene.name,
                                steps.size(), steps.size() == 1 ? "" : "s", result.plan->handTravel)
                  : fmt::format("task plan in '{}': none; closest sequence ({} action{}) shown",
                                scene.name, steps.size(), steps.size() == 1 ? "" : "s");
  canvas.textPx(10.0, 22.0, title, 13.0, "start", result.plan ? "#000000" : "#b71c1c");
  double x = 10.0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string label = fmt::format("{}. {} '{}'", i + 1, steps[i].action.primitive,
                                          scene.objects[steps[i].action.candidate.object].name);
    canvas.textPx(x, 40.0, label, 10.0, "start", stepColour(i));
    x += 6.5 * static_cast<double>(label.size()) + 14.0;
  }
  canvas.textPx(10.0, 54.0,
                "dashed path: transit; dashed hand: push start; solid hand: push end; dotted: "
                "carried above the scene; coloured outlines: where the step leaves what it moves",
                9.0, "start", "#424242");
  canvas.scaleBar(0.1);
  return canvas.str("clutterplan task plan in " + scene.name);
}

}  // namespace clutterplan
