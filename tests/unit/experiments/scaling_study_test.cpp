// The scaling study's bookkeeping (tiny sizes; the figures themselves are in docs/benchmarks.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "bench_fixture.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/experiments/scaling_study.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

TEST(ScalingStudy, KeepsThePapersDensity) {
  const auto [x6, y6] = scaledArea(6);
  EXPECT_DOUBLE_EQ(x6, 0.4);
  EXPECT_DOUBLE_EQ(y6, 0.5);
  const auto [x24, y24] = scaledArea(24);
  EXPECT_NEAR(x24 * y24 / 24.0, 0.4 * 0.5 / 6.0, 1e-12);
}

TEST(ScalingStudy, HasOneCellPerObjectAndSampleCount) {
  ScalingOptions options;
  options.objects = {2, 4};
  options.samples = {0, 1};
  options.scenesPerCell = 1;
  options.primitive = testing::graspPolicies().front();
  options.pushModel = testing::smallBenchOptions(1).pushModel;
  std::size_t calls = 0;
  options.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, 4u);
    calls = done;
  };
  const ScalingResult r = runScalingStudy(options);
  EXPECT_EQ(calls, 4u);
  ASSERT_EQ(r.cells.size(), 4u);
  EXPECT_EQ(r.cells[0].objects, 2);
  EXPECT_EQ(r.cells[1].samples, 1);
  EXPECT_EQ(r.cells[2].objects, 4);
  for (const auto& c : r.cells) {
    EXPECT_GT(c.evaluations, 0);
    EXPECT_GT(c.medianTimePerEvaluationS, 0.0);
    EXPECT_NEAR(c.areaX * c.areaY / c.objects, 0.4 * 0.5 / 6.0, 1e-12);
  }
  // The same scenes for both sample counts: the candidates are the same.
  EXPECT_EQ(r.cells[0].evaluations, r.cells[1].evaluations);
  const std::string csv = scalingCsv(r);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_THAT(scalingMarkdown(r, "cmd"), HasSubstr("| 4 ("));
  const std::string svg = scalingSvg(r);
  EXPECT_THAT(svg, HasSubstr(">N = 1</text>"));
  EXPECT_TRUE(svg.ends_with("</svg>\n"));
}

TEST(ScalingStudy, RejectsEmptyLists) {
  ScalingOptions options;
  options.primitive = testing::graspPolicies().front();
  options.objects.clear();
  EXPECT_THROW(runScalingStudy(options), InvalidArgument);
}

}  // namespace
}  // namespace clutterplan
