// Runs every tutorial under docs/tutorials/ as its reader would (see docs/tutorials/README.md).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>

#include "test_paths.hpp"

namespace clutterplan {
namespace {

namespace fs = std::filesystem;

struct ConsoleCommand {
  int line = 0;
  std::string command;
  std::vector<std::string> expected;  // lines that must appear in the output
  int exitCode = 0;
};

struct Tutorial {
  std::vector<std::pair<std::string, std::string>> files;  // name, content
  std::vector<ConsoleCommand> commands;
};

Tutorial parseTutorial(const fs::path& file) {
  std::ifstream in(file);
  Tutorial tutorial;
  std::string line;
  int number = 0;
  enum class Block { kNone, kYaml, kConsole, kOther } block = Block::kNone;
  std::string yaml;
  int exitCode = 0;
  while (std::getline(in, line)) {
    ++number;
    if (block == Block::kNone && line.rfind("```", 0) == 0) {
      const std::string info = line.substr(3);
      if (info == "yaml" || info == "cpp" || info == "cmake" ||
          info == "python") {  // a file when it names one
        block = Block::kYaml;
        yaml.clear();
      } else if (info.rfind("console", 0) == 0) {
        block = Block::kConsole;
        exitCode = 0;
        if (auto at = info.find("exit="); at != std::string::npos) exitCode = std::stoi(info.substr(at + 5));
      } else {
        block = Block::kOther;
      }
      continue;
    }
    if (block != Block::kNone && line == "```") {
      if (block == Block::kYaml) {
        std::istringstream lines(yaml);
        std::string first;
        while (std::getline(lines, first)) {
          if (first.rfind("# file: ", 0) == 0 || first.rfind("// file: ", 0) == 0) {
            tutorial.files.emplace_back(first.substr(first.find(": ") + 2), yaml);
            break;
          }
          if (first.rfind("#", 0) != 0 && first.rfind("//", 0) != 0) break;
        }
      }
      block = Block::kNone;
      continue;
    }
    if (block == Block::kYaml) {
      yaml += line + "\n";
    } else if (block == Block::kConsole) {
      if (line.rfind("$ ", 0) == 0) {
        tutorial.commands.push_back({number, line.substr(2), {}, exitCode});
      } else if (!tutorial.commands.empty() && !line.empty()) {
        tutorial.commands.back().expected.push_back(line);
      }
    }
  }
  return tutorial;
}

std::pair<int, std::string> runIn(const fs::path& dir, const std::string& command) {
  const std::string app = (testing::binaryDir() / "bin" / "clutterplan").string();
  std::string shell = command;
  if (shell.rfind("clutterplan ", 0) == 0) shell = app + shell.substr(11);
  // `python3` is the interpreter the Python module was built for (tutorial 7).
  if (shell.rfind("python3 ", 0) == 0)
    shell = std::string(CLUTTERPLAN_TUTORIAL_PYTHON) + shell.substr(7);
  // $CLUTTERPLAN_BUILD is the reader's clutterplan build folder (tutorial 6 installs it); the
  // Python package is in its python/ folder, as the README's line sets it.
  const std::string full = "cd '" + dir.string() + "' && export CLUTTERPLAN_BUILD='" +
                           testing::binaryDir().string() + "' && export PYTHONPATH='" +
                           (testing::binaryDir() / "python").string() + "' && " + shell + " 2>&1";
  const auto result = testing::runShell(full);
  return {result.exitCode, result.output};
}

class Tutorials : public ::testing::TestWithParam<std::string> {};

TEST_P(Tutorials, EveryCommandRunsAsShown) {
  const fs::path file = testing::sourceRoot() / "docs" / "tutorials" / GetParam();
  const Tutorial tutorial = parseTutorial(file);
  ASSERT_FALSE(tutorial.commands.empty()) << file << " has no console commands";
  const bool python =
      std::any_of(tutorial.commands.begin(), tutorial.commands.end(),
                  [](const ConsoleCommand& c) { return c.command.rfind("python3 ", 0) == 0; });
  if (python && std::string(CLUTTERPLAN_TUTORIAL_PYTHON).empty()) {
    GTEST_SKIP() << "the Python module is not built (no pybind11)";
  }
  const fs::path dir = testing::scratchDir("tutorial_" + fs::path(GetParam()).stem().string());
  // The reader runs the commands from the repository root: its scenes and docs are there.
  fs::create_directory_symlink(testing::sourceRoot() / "scenes", dir / "scenes");
  fs::create_directory_symlink(testing::sourceRoot() / "docs", dir / "docs");
  for (const auto& [name, content] : tutorial.files) std::ofstream(dir / name) << content;
  for (const auto& command : tutorial.commands) {
    const auto [code, output] = runIn(dir, command.command);
    EXPECT_EQ(code, command.exitCode) << GetParam() << ":" << command.line << ": " << command.command
                                      << "\n" << output;
    for (const auto& expected : command.expected) {
      EXPECT_NE(output.find(expected), std::string::npos)
          << GetParam() << ":" << command.line << ": output lacks\n  " << expected << "\ngot\n" << output;
    }
  }
}

std::vector<std::string> tutorialFiles() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(testing::sourceRoot() / "docs" / "tutorials")) {
    const auto name = entry.path().filename().string();
    if (entry.path().extension() == ".md" && name != "README.md") names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Docs, Tutorials, ::testing::ValuesIn(tutorialFiles()),
                         [](const auto& info) {
                           std::string name = fs::path(info.param).stem().string();
                           for (auto& c : name) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace clutterplan
