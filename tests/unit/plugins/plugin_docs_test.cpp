// docs/plugins.md shows the out-of-tree example verbatim: the code built and loaded by the test
// plugins.out_of_tree is the code in the documentation.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_paths.hpp"

namespace clutterplan {
namespace {

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void expectShownVerbatim(const std::string& relativePath, const std::string& language) {
  const auto docs = readFile(testing::sourceRoot() / "docs" / "plugins.md");
  const auto code = readFile(testing::sourceRoot() / relativePath);
  ASSERT_FALSE(code.empty()) << relativePath;
  EXPECT_NE(docs.find("```" + language + "\n" + code + "```\n"), std::string::npos)
      << "docs/plugins.md does not show " << relativePath << " verbatim";
}

TEST(PluginDocs, ShowTheOutOfTreeCMakeListsVerbatim) {
  expectShownVerbatim("tests/out_of_tree_plugin/CMakeLists.txt", "cmake");
}

TEST(PluginDocs, ShowTheOutOfTreePluginSourceVerbatim) {
  expectShownVerbatim("tests/out_of_tree_plugin/sample_reject.cpp", "cpp");
}

}  // namespace
}  // namespace clutterplan
