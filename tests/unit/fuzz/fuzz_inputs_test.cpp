// The fuzz targets' code (fuzz/fuzz_targets.hpp) in the normal build: every seed input and every
// kept regression input (tests/fuzz/) goes through the loader it was found with, and must
// neither crash nor throw. The fuzzers themselves run with CLUTTERPLAN_FUZZ (docs/hardening.md).
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <vector>

#include "fuzz_targets.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

namespace fs = std::filesystem;

using Target = std::function<void(const std::uint8_t*, std::size_t)>;

const std::map<std::string, Target>& targets() {
  static const std::map<std::string, Target> all{
      {"scene_loader", fuzz::sceneLoader},
      {"push_file_loader", fuzz::pushFileLoader},
      {"plan_file_loaders", fuzz::planFileLoaders},
      {"push_table_reader", fuzz::pushTableReader},
      {"refined_rows_reader", fuzz::refinedRowsReader},
  };
  return all;
}

// Every file of `dir` (none if it does not exist), sorted.
std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().filename() != "README.md")
      out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void runEach(const std::string& target, const std::vector<fs::path>& inputs) {
  for (const auto& file : inputs) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NO_THROW(
        targets().at(target)(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()))
        << target << ": " << file;
  }
}

TEST(FuzzInputs, KeptRegressionsNeitherCrashNorThrow) {
  const fs::path root = testing::sourceRoot() / "tests" / "fuzz" / "regressions";
  for (const auto& dir : filesIn(root)) ADD_FAILURE() << "not a target folder: " << dir;
  if (!fs::is_directory(root)) return;
  for (const auto& entry : fs::directory_iterator(root)) {
    if (!entry.is_directory()) continue;
    const std::string target = entry.path().filename().string();
    ASSERT_TRUE(targets().count(target)) << "no fuzz target '" << target << "'";
    runEach(target, filesIn(entry.path()));
  }
}

TEST(FuzzInputs, TheSeedsGoThroughEveryTarget) {
  const fs::path root = testing::sourceRoot();
  runEach("scene_loader", filesIn(root / "scenes"));
  runEach("push_file_loader", filesIn(root / "scenes" / "pushes"));
  const auto plans = filesIn(root / "tests" / "fuzz" / "seeds" / "plan_files");
  ASSERT_GE(plans.size(), 2u);
  runEach("plan_file_loaders", plans);
  // The plan seeds are valid files of their kinds.
  for (const auto& file : plans) {
    const bool task = isTaskPlanFile(file);
    if (task) {
      EXPECT_TRUE(loadTaskPlanFile(file).file) << file;
    } else {
      EXPECT_TRUE(loadPlanFile(file).file) << file;
    }
  }
  runEach("push_table_reader", filesIn(root / "tests" / "fuzz" / "seeds" / "push_table"));
  runEach("refined_rows_reader", filesIn(root / "tests" / "fuzz" / "seeds" / "push_table"));
}

// The push-table target starts from a valid table: undamaged, it loads.
TEST(FuzzInputs, ThePushTableTargetDamagesAValidTable) {
  const auto inputs = fuzz::fuzzTableInputs();
  const auto table = PushTable::build(inputs);
  const auto dir = testing::scratchDir("fuzz_inputs_table");
  table->save(dir / "t.cpdb");
  EXPECT_TRUE(PushTable::load(dir / "t.cpdb", inputs).table);
}

}  // namespace
}  // namespace clutterplan
