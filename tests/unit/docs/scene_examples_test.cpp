// Every scene under scenes/ loads, and every ```yaml block in docs/ is a scene that loads — or,
// when its first line is "# invalid", a scene that must fail to load. Documentation stays true.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "clutterplan/io/plan_output.hpp"
#include "clutterplan/io/push_file.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

namespace fs = std::filesystem;

struct YamlBlock {
  std::string where;  // file:line
  std::string text;
};

std::vector<YamlBlock> yamlBlocksIn(const fs::path& file) {
  std::ifstream in(file);
  std::vector<YamlBlock> blocks;
  std::string line;
  int number = 0;
  bool inside = false;
  YamlBlock current;
  while (std::getline(in, line)) {
    ++number;
    if (!inside && line == "```yaml") {
      inside = true;
      current = {fs::relative(file, testing::sourceRoot()).string() + ":" + std::to_string(number + 1), ""};
    } else if (inside && line == "```") {
      inside = false;
      blocks.push_back(current);
    } else if (inside) {
      current.text += line + "\n";
    }
  }
  return blocks;
}

std::vector<fs::path> filesUnder(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == extension) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// A document with a top-level `push:` key is a push file, one with `plan:` a plan file, any other
// a scene file.
bool hasTopLevelKey(const std::string& text, const std::string& key) {
  return text.rfind(key + ":", 0) == 0 || text.find("\n" + key + ":") != std::string::npos;
}

struct Loaded {
  bool ok = false;
  Diagnostics diagnostics;
};

Loaded loadDocument(const std::string& text, const std::string& name) {
  if (hasTopLevelKey(text, "push")) {
    auto result = loadPushFileString(text, name);
    return {result.file.has_value(), std::move(result.diagnostics)};
  }
  if (hasTopLevelKey(text, "plan")) {
    auto result = loadPlanFileString(text, name);
    return {result.file.has_value(), std::move(result.diagnostics)};
  }
  auto result = loadSceneString(text, name);
  return {result.scene.has_value(), std::move(result.diagnostics)};
}

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Scenes, EveryBundledSceneAndPushLoadsWithoutDiagnostics) {
  const auto files = filesUnder(testing::sourceRoot() / "scenes", ".yaml");
  ASSERT_GE(files.size(), 3u);
  for (const auto& file : files) {
    const auto result = loadDocument(readText(file), file.string());
    EXPECT_TRUE(result.ok) << result.diagnostics.format();
    EXPECT_TRUE(result.diagnostics.items().empty()) << result.diagnostics.format();
  }
}

TEST(Docs, EveryYamlExampleLoadsOrFailsAsAnnounced) {
  const auto files = filesUnder(testing::sourceRoot() / "docs", ".md");
  int checked = 0;
  for (const auto& file : files) {
    for (const auto& block : yamlBlocksIn(file)) {
      ++checked;
      const bool expectInvalid = block.text.rfind("# invalid", 0) == 0;
      const auto result = loadDocument(block.text, block.where);
      if (expectInvalid) {
        EXPECT_TRUE(result.diagnostics.hasErrors()) << block.where << ": example marked invalid loads";
      } else {
        EXPECT_TRUE(result.ok) << block.where << ":\n" << result.diagnostics.format();
      }
    }
  }
  EXPECT_GE(checked, 3);
}

}  // namespace
}  // namespace clutterplan
