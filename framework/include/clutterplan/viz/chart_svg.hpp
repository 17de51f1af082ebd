#pragma once
// Small line and scatter charts (axes with ticks, series, legend) drawn on an SvgCanvas: the
// benchmark's figures and the scaling plot.
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"

namespace clutterplan {

/// One data series: its points, how they are drawn, and its legend entry.
struct ChartSeries {
  std::string name;              ///< legend entry
  std::string colour = "#1f77b4";  ///< of the line, the markers and the legend swatch
  std::vector<Vec2> points;      ///< data coordinates; points a log axis cannot show are skipped
  bool line = true;              ///< join the points in order
  bool markers = true;           ///< a dot at every point
  std::string dash;              ///< SVG dash pattern of the line, e.g. "4 2"
};

/// One axis: label, scale and range. A log axis widens its range to whole powers of ten.
struct ChartAxis {
  std::string label;             ///< written along the axis
  bool log = false;              ///< base-10 logarithmic scale (positive values only)
  std::optional<double> min;     ///< default: from the data
  std::optional<double> max;     ///< default: from the data
};

/// A whole chart, as renderChartSvg draws it.
struct ChartSpec {
  std::string title;                ///< above the plot, and the document's title
  ChartAxis x;                      ///< horizontal axis
  ChartAxis y;                      ///< vertical axis
  std::vector<ChartSeries> series;  ///< drawn in order, each with a legend entry
  double widthPx = 760.0;           ///< document width [px]
  double heightPx = 440.0;          ///< document height [px]
};

/// Tick positions covering [lo, hi]: 1-2-5 steps on a linear axis (about `target` of them),
/// powers of ten on a log axis (with 2 and 5 between them when there are few decades).
CLUTTERPLAN_API std::vector<double> chartTicks(double lo, double hi, bool log, int target = 6);

/// The chart as a complete SVG document. Throws InvalidArgument when no series has a point the
/// axes can show.
CLUTTERPLAN_API std::string renderChartSvg(const ChartSpec& spec);

}  // namespace clutterplan
