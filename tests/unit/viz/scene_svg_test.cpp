#include "clutterplan/viz/scene_svg.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "clutterplan/io/scene_loader.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

TEST(SceneSvg, DrawsEveryFootprintNameAndAScaleBar) {
  const Scene scene = loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / "shelf.yaml");
  const std::string svg = renderSceneSvg(scene);
  EXPECT_THAT(svg, HasSubstr("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_THAT(svg, HasSubstr(">juice (target)</text>"));
  EXPECT_THAT(svg, HasSubstr(">can</text>"));
  EXPECT_THAT(svg, HasSubstr(">back_wall</text>"));
  EXPECT_THAT(svg, HasSubstr(">10 cm</text>"));
  // One circle per disc object, one polygon per box (target and three walls).
  auto count = [&](const std::string& needle) {
    std::size_t n = 0;
    for (auto at = svg.find(needle); at != std::string::npos; at = svg.find(needle, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<circle "), 2u);
  EXPECT_GE(count("<polygon "), 4u);
  EXPECT_TRUE(svg.ends_with("</svg>\n"));
}

TEST(SvgCanvas, MapsWorldYUpToScreenYDown) {
  SvgCanvas canvas(Vec2(0, 0), Vec2(1, 1), 100.0, 10.0);
  canvas.circle(Vec2(0.0, 1.0), 0.1, SvgStyle{});
  // World (0, 1) is the top-left corner inside the margin: pixel (10, 10).
  EXPECT_THAT(canvas.str(), HasSubstr(R"(<circle cx="10.00" cy="10.00" r="10.00")"));
}

TEST(SvgCanvas, EscapesText) {
  EXPECT_EQ(escapeXml("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
}

}  // namespace
}  // namespace clutterplan
