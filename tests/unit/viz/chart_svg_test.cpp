// The chart module: ticks, log axes, skipped points, legend, and a well-formed document.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "clutterplan/core/error.hpp"
#include "clutterplan/viz/chart_svg.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(ChartTicks, LinearStepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_EQ(chartTicks(0.0, 10.0, false, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(chartTicks(0.0, 1.0, false, 4), (std::vector<double>{0, 0.5, 1.0}));
  const auto ticks = chartTicks(-3.0, 7.0, false, 6);
  EXPECT_DOUBLE_EQ(ticks.front(), -2.0);
  EXPECT_DOUBLE_EQ(ticks.back(), 6.0);
}

TEST(ChartTicks, LogAxesTickDecadesAndFillFewOnes) {
  EXPECT_EQ(chartTicks(1e-2, 1e3, true), (std::vector<double>{1e-2, 1e-1, 1, 10, 100, 1000}));
  const auto few = chartTicks(1.0, 100.0, true);
  EXPECT_EQ(few.size(), 7u);  // 1 2 5 10 20 50 100
  EXPECT_DOUBLE_EQ(few[1], 2.0);
}

TEST(ChartSvg, DrawsEverySeriesWithALegendAndSkipsWhatALogAxisCannotShow) {
  ChartSpec spec;
  spec.title = "t <1>";
  spec.x.label = "x";
  spec.y.label = "y";
  spec.y.log = true;
  spec.series = {{"a", "#ff0000", {{1, 1}, {2, 10}, {3, 0}, {4, std::nan("")}}, true, true, ""},
                 {"b", "#0000ff", {{1, 5}, {4, 50}}, false, true, ""}};
  const std::string svg = renderChartSvg(spec);
  EXPECT_TRUE(svg.starts_with(R"(<?xml version="1.0" encoding="UTF-8"?>)"));
  EXPECT_TRUE(svg.ends_with("</svg>\n"));
  EXPECT_THAT(svg, HasSubstr("<title>t &lt;1&gt;</title>"));
  EXPECT_THAT(svg, HasSubstr(">a</text>"));
  EXPECT_THAT(svg, HasSubstr(">b</text>"));
  EXPECT_EQ(count(svg, "<g "), count(svg, "</g>"));
  // Points: 2 of a (0 and NaN skipped) + 2 of b, plus one legend marker each.
  EXPECT_EQ(count(svg, "<circle "), 6u);
  // One data line (a); b has markers only. The axes are one polyline too.
  EXPECT_EQ(count(svg, "<polyline "), 2u);
}

TEST(ChartSvg, RefusesAChartWithNothingToShow) {
  ChartSpec spec;
  spec.series = {{"a", "#000000", {{1, -1}}, true, true, ""}};
  spec.y.log = true;
  EXPECT_THROW(renderChartSvg(spec), InvalidArgument);
}

}  // namespace
}  // namespace clutterplan
