#include "clutterplan/viz/check_svg.hpp"

#include <fmt/format.h>

#include <set>
#include <utility>

#include "clutterplan/viz/push_svg.hpp"
#include "clutterplan/viz/scene_svg.hpp"

namespace clutterplan {
namespace {

constexpr const char* kDisagreement = "#d50000";
constexpr std::size_t kListedLines = 3;  // contacts and disagreements listed under the legend

}  // namespace

std::string replayLabel(const PressureCheck& p) {
  if (!p.mixed()) return toString(p.pressure);
  std::string out;
  for (const auto& o : p.objects) {
    if (!o.predictedMoved && !o.simulatedMoved) continue;
    out += fmt::format("{}{} for '{}'", out.empty() ? "" : ", ", toString(o.pressure), o.name);
  }
  return out.empty() ? std::string("mixed") : out;
}

std::string renderCheckSvg(const Scene& scene, const PlannedAction& grasp,
                           const GraspCheck& check) {
  auto [lo, hi] = sceneBounds(scene, 0.08);
  for (const auto& p : check.pressures) {
    for (const auto& o : p.objects) {
      for (const Pose2& X : {o.predictedFinal, o.simulatedFinal}) {
        lo = lo.cwiseMin(X.translation() - Vec2::Constant(0.06));
        hi = hi.cwiseMax(X.translation() + Vec2::Constant(0.06));
      }
    }
  }
  SvgCanvas canvas(lo, hi, 1500.0, 96.0);  // room for the legend and the listed lines
  drawHandPush(canvas, scene.hand, grasp.X_WH_start, grasp.pushDistance);
  drawScene(canvas, scene);
  canvas.beginGroup("replays");
  std::set<PressureDistribution> pressures;
  for (const auto& p : check.pressures) {
    for (const auto& o : p.objects) {
      if (!o.predictedMoved && !o.simulatedMoved) continue;
      const SceneObject* object = scene.findObject(o.name);
      if (object == nullptr) continue;
      const std::string colour = pressureColour(o.pressure);
      pressures.insert(o.pressure);
      canvas.shape(object->replayShape(), o.predictedFinal,
                   SvgStyle{"none", colour, 1.6, 0.9, "5 3"});
      canvas.shape(object->replayShape(), o.simulatedFinal, SvgStyle{"none", colour, 2.0, 1.0, ""});
      const bool off = o.positionError > check.tolerance.position ||
                       (o.yawChecked && o.yawErrorDeg > check.tolerance.yawDeg);
      if (off) {
        canvas.line(o.predictedFinal.translation(), o.simulatedFinal.translation(),
                    SvgStyle{"none", kDisagreement, 2.0, 1.0, ""});
      }
    }
  }
  canvas.endGroup();

  std::size_t agreeing = 0;
  for (const auto& p : check.pressures) agreeing += p.agrees ? 1 : 0;
  canvas.textPx(
      10.0, 22.0,
      fmt::format("{} replay of {} in '{}': target {}, {} the plan ({} of {} replays "
                  "agree; tolerance {:g} mm, {:g} deg)",
                  check.engine, grasp.primitive, scene.name,
                  check.targetGrasped() ? "grasped" : "NOT grasped",
                  check.agrees() ? "agrees with" : "DISAGREES with", agreeing,
                  check.pressures.size(), check.tolerance.position * 1e3, check.tolerance.yawDeg),
      13.0, "start", check.agrees() ? "#000000" : kDisagreement);
  double x = 10.0;
  x += canvas.legendEntry(x, 40.0, "predicted final pose (dashed)",
                          SvgStyle{"none", "#424242", 1.6, 1.0, "5 3"});
  x += canvas.legendEntry(x, 40.0, "simulated final pose",
                          SvgStyle{"none", "#424242", 2.0, 1.0, ""});
  x += canvas.legendEntry(x, 40.0, "outside the tolerance",
                          SvgStyle{"none", kDisagreement, 2.0, 1.0, ""});
  for (auto pressure : pressures) {
    x += canvas.legendEntry(x, 40.0, fmt::format("{} pressure", toString(pressure)),
                            SvgStyle{"none", pressureColour(pressure), 2.0, 1.0, ""});
  }
  x += canvas.legendEntry(x, 40.0, "hand: start (dashed), close",
                          SvgStyle{"#bcaaa4", "#3e2723", 1.0, 0.9, ""});
  // What went wrong, replay by replay, as far as there is room.
  std::vector<std::string> lines;
  for (const auto& p : check.pressures) {
    for (const auto& c : p.contacts) {
      lines.push_back(fmt::format("{}: '{}' touches '{}' at {:.1f} cm{}", replayLabel(p), c.a, c.b,
                                  c.travel * 100, c.whileClosing ? " (while closing)" : ""));
    }
    for (const auto& why : p.disagreements)
      lines.push_back(fmt::format("{}: {}", replayLabel(p), why));
  }
  for (std::size_t i = 0; i < lines.size() && i < kListedLines; ++i) {
    const bool more = i + 1 == kListedLines && lines.size() > kListedLines;
    canvas.textPx(10.0, 56.0 + 12.0 * static_cast<double>(i),
                  more ? fmt::format("... and {} more (check --json lists them)", lines.size() - i)
                       : lines[i],
                  10.0, "start", kDisagreement);
  }
  canvas.scaleBar(0.1);
  return canvas.str("clutterplan check in " + scene.name);
}

}  // namespace clutterplan
