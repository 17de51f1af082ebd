// `clutterplan view`: one self-contained page, loaded in a real headless browser (Debian's
// chromium): the objects are there and move when the slider moves; the Box2D replay is beside.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_paths.hpp"

namespace clutterplan {
namespace {

namespace fs = std::filesystem;
using ::testing::Contains;
using ::testing::HasSubstr;

testing::CommandResult app(const std::string& arguments) {
  return testing::runShell((testing::binaryDir() / "bin" / "clutterplan").string() + " " +
                           arguments + " 2>&1");
}

std::string scene(const std::string& name) {
  return (testing::sourceRoot() / "scenes" / name).string();
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool haveChromium() {
  return testing::runShell("command -v chromium >/dev/null 2>&1").exitCode == 0;
}

// What the page reports after drawing its first and last frames (`#selftest`).
nlohmann::json selfTest(const fs::path& page) {
  const auto r = testing::runShell(
      "timeout 120 chromium --headless --no-sandbox --disable-gpu "
      "--dump-dom 'file://" +
      page.string() + "#selftest' 2>/dev/null");
  const auto begin = r.output.find("<pre id=\"selftest\">");
  const auto end = r.output.find("</pre>", begin);
  if (begin == std::string::npos || end == std::string::npos) return nullptr;
  std::string text = r.output.substr(begin + 19, end - begin - 19);
  for (auto at = text.find("&quot;"); at != std::string::npos; at = text.find("&quot;"))
    text.replace(at, 6, "\"");
  return nlohmann::json::parse(text, nullptr, false);
}

void screenshot(const fs::path& page, const fs::path& png) {
  testing::runShell(
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
      "--window-size=1340,800 --screenshot='" +
      png.string() + "' 'file://" + page.string() + "#t=0.6&candidates' >/dev/null 2>&1");
}

TEST(CliView, ThePageIsOneFileThatNeedsNothingElse) {
  const fs::path dir = testing::scratchDir("cli_view_file");
  const auto r = app("view " + scene("shelf.yaml") + " --html " + (dir / "shelf.html").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string html = readText(dir / "shelf.html");
  EXPECT_THAT(html, HasSubstr("<script id=\"data\" type=\"application/json\">"));
  for (const char* external : {"http://", "https://", " src=", "@import", "url("}) {
    EXPECT_THAT(html, ::testing::Not(HasSubstr(external))) << external;
  }
  EXPECT_EQ(app("view " + scene("shelf.yaml")).exitCode, 2);  // --html is required
}

TEST(CliView, TheShelfPlanPlaysInABrowserBesideItsBox2dReplay) {
  if (!haveChromium()) GTEST_SKIP() << "no chromium";
  const fs::path dir = testing::scratchDir("cli_view_shelf");
  const fs::path page = dir / "shelf.html";
  const auto r = app("view " + scene("shelf.yaml") + " --html " + page.string() + " --check");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto report = selfTest(page);
  ASSERT_TRUE(report.is_object()) << "the page reported nothing";
  EXPECT_EQ(report["objects"], nlohmann::json({"juice", "can", "bottle"}));
  EXPECT_EQ(report["listed"], 3);
  EXPECT_THAT(report["movedObjects"].get<std::vector<std::string>>(), Contains("bottle"));
  EXPECT_TRUE(report["pixelsChanged"]);
  EXPECT_THAT(report["tracks"].get<std::vector<std::string>>(), Contains("box2d replay, center"));
  EXPECT_GT(report["candidates"], 100);  // the rejection map: every candidate
  EXPECT_GE(report["legend"], 10);
  screenshot(page, dir / "shelf.png");
  EXPECT_GT(fs::file_size(dir / "shelf.png"), 10000u);
}

TEST(CliView, ATaskPlanPlaysStepByStep) {
  if (!haveChromium()) GTEST_SKIP() << "no chromium";
  const fs::path dir = testing::scratchDir("cli_view_task");
  const fs::path plan = dir / "task.yaml";
  ASSERT_EQ(
      app("plan " + scene("task_pick_place.yaml") + " --task --out " + plan.string()).exitCode, 0);
  const fs::path page = dir / "task.html";
  const auto r = app("view " + plan.string() + " --html " + page.string() + " --check");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto report = selfTest(page);
  ASSERT_TRUE(report.is_object()) << "the page reported nothing";
  EXPECT_THAT(report["movedObjects"].get<std::vector<std::string>>(), Contains("can"));  // picked
  EXPECT_TRUE(report["pixelsChanged"]);
  EXPECT_GE(report["steps"], 6);  // transits, pushes, the pick, its carry, the grasp
  screenshot(page, dir / "task.png");
  EXPECT_GT(fs::file_size(dir / "task.png"), 10000u);
}

}  // namespace
}  // namespace clutterplan
