#include "clutterplan/viz/chart_svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "clutterplan/core/error.hpp"
#include "clutterplan/viz/svg_canvas.hpp"

namespace clutterplan {
namespace {

// Plot area inside the document, in pixels: room on the left for tick labels and the y label,
// at the bottom for the x label, on the right for the legend.
constexpr double kLeftPx = 70.0;
constexpr double kRightPx = 170.0;
constexpr double kTopPx = 50.0;
constexpr double kBottomPx = 55.0;

bool showable(double v, bool log) { return std::isfinite(v) && (!log || v > 0.0); }

struct Range {
  double lo;
  double hi;
};

// The data range of one axis, widened so a single value still spans something.
Range rangeOf(const ChartSpec& spec, bool xAxis) {
  const ChartAxis& axis = xAxis ? spec.x : spec.y;
  const ChartAxis& other = xAxis ? spec.y : spec.x;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const auto& series : spec.series) {
    for (const Vec2& p : series.points) {
      const double v = xAxis ? p.x() : p.y();
      const double w = xAxis ? p.y() : p.x();
      if (!showable(v, axis.log) || !showable(w, other.log)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (lo > hi) throw InvalidArgument(fmt::format("chart '{}' has no point to show", spec.title));
  if (axis.min) lo = *axis.min;
  if (axis.max) hi = *axis.max;
  if (axis.log) {
    lo = std::pow(10.0, std::floor(std::log10(lo)));
    hi = std::pow(10.0, std::ceil(std::log10(hi)));
    if (hi <= lo) hi = lo * 10.0;
  } else if (hi <= lo) {
    hi = lo + 1.0;
  }
  return {lo, hi};
}

double toUnit(double v, const Range& r, bool log) {
  return log ? (std::log10(v) - std::log10(r.lo)) / (std::log10(r.hi) - std::log10(r.lo))
             : (v - r.lo) / (r.hi - r.lo);
}

std::string tickLabel(double v) {
  if (v == 0.0) return "0";
  const double a = std::abs(v);
  if (a >= 1e5 || a < 1e-3) return fmt::format("{:.0e}", v);
  return fmt::format("{:g}", v);
}

}  // namespace

std::vector<double> chartTicks(double lo, double hi, bool log, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || target < 1) return {lo};
  if (log) {
    const int first = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    const int last = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    const bool fill = last - first <= 2;  // few decades: 1, 2, 5 in each
    for (int e = first; e <= last; ++e) {
      for (double m : {1.0, 2.0, 5.0}) {
        if (m != 1.0 && !fill) continue;
        const double v = m * std::pow(10.0, e);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back(v);
      }
    }
    return ticks;
  }
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) {
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  return ticks;
}

std::string renderChartSvg(const ChartSpec& spec) {
  const Range xr = rangeOf(spec, true);
  const Range yr = rangeOf(spec, false);
  // The canvas's world is the document in pixels with y up, so data maps to pixels directly.
  const double w = spec.widthPx;
  const double h = spec.heightPx;
  SvgCanvas canvas(Vec2(0, 0), Vec2(w, h), 1.0, 0.0);
  const double plotW = w - kLeftPx - kRightPx;
  const double plotH = h - kTopPx - kBottomPx;
  auto at = [&](double x, double y) {
    return Vec2(kLeftPx + toUnit(x, xr, spec.x.log) * plotW,
                kBottomPx + toUnit(y, yr, spec.y.log) * plotH);
  };

  SvgStyle grid{"none", "#dddddd", 1.0, 1.0, ""};
  SvgStyle axis{"none", "#000000", 1.2, 1.0, ""};
  canvas.beginGroup("axes");
  for (double t : chartTicks(xr.lo, xr.hi, spec.x.log)) {
    const Vec2 p = at(t, yr.lo);
    canvas.line(p, Vec2(p.x(), kBottomPx + plotH), grid);
    canvas.textPx(p.x(), h - kBottomPx + 16.0, tickLabel(t), 11.0, "middle");
  }
  for (double t : chartTicks(yr.lo, yr.hi, spec.y.log)) {
    const Vec2 p = at(xr.lo, t);
    canvas.line(p, Vec2(kLeftPx + plotW, p.y()), grid);
    canvas.textPx(kLeftPx - 6.0, h - p.y() + 4.0, tickLabel(t), 11.0, "end");
  }
  canvas.polyline({Vec2(kLeftPx, kBottomPx + plotH), Vec2(kLeftPx, kBottomPx),
                   Vec2(kLeftPx + plotW, kBottomPx)},
                  axis);
  canvas.textPx(kLeftPx + 0.5 * plotW, h - 12.0, spec.x.label, 13.0, "middle");
  // The y label, rotated: SvgCanvas has no rotation, so the label goes above the axis instead.
  canvas.textPx(10.0, kTopPx - 12.0, spec.y.label, 13.0, "start");
  canvas.textPx(0.5 * w, 20.0, spec.title, 15.0, "middle");
  canvas.endGroup();

  double legendY = kTopPx + 10.0;
  for (const auto& series : spec.series) {
    canvas.beginGroup("series-" + series.name);
    SvgStyle stroke{"none", series.colour, 1.8, 1.0, series.dash};
    SvgStyle dot{series.colour, series.colour, 1.0, 1.0, ""};
    std::vector<Vec2> shown;
    for (const Vec2& p : series.points) {
      if (showable(p.x(), spec.x.log) && showable(p.y(), spec.y.log)) shown.push_back(at(p.x(), p.y()));
    }
    if (series.line && shown.size() > 1) canvas.polyline(shown, stroke);
    if (series.markers) {
      for (const Vec2& p : shown) canvas.circle(p, 2.8, dot);
    }
    const double lx = kLeftPx + plotW + 15.0;
    canvas.line(Vec2(lx, h - legendY), Vec2(lx + 22.0, h - legendY), stroke);
    if (series.markers) canvas.circle(Vec2(lx + 11.0, h - legendY), 2.8, dot);
    canvas.textPx(lx + 28.0, legendY + 4.0, series.name, 12.0, "start");
    legendY += 20.0;
    canvas.endGroup();
  }
  return canvas.str(spec.title);
}

}  // namespace clutterplan
