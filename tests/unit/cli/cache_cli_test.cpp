// `clutterplan cache`: the push database's folder is shown and cleaned by age of last use, and
// nothing but its own files is removed. `validate` on files that extend a scene.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "clutterplan/pushdb/push_cache_files.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

testing::CommandResult run(const std::string& arguments) {
  return testing::runShell((testing::binaryDir() / "bin" / "clutterplan").string() + " " +
                           arguments + " 2>&1");
}

void write(const fs::path& file, std::size_t bytes) {
  std::ofstream(file) << std::string(bytes, 'x');
}

void age(const fs::path& file, std::chrono::hours hours) {
  fs::last_write_time(file, fs::file_time_type::clock::now() - hours);
}

TEST(CliCache, InfoCountsTablesAndCleanRemovesOnlyOldOnes) {
  const fs::path dir = testing::scratchDir("cli_cache");
  write(dir / "box-center-0123.cpdb", 1000);
  write(dir / "circle-center-4567.cpdb", 2000);
  write(dir / ".box-center-0123.cpdb.tmp.999999999.1", 10);  // no such process
  write(dir / "notes.txt", 10);                              // not the database's
  age(dir / "box-center-0123.cpdb", std::chrono::hours(24 * 40));

  const auto info = run("cache info --cache " + dir.string());
  ASSERT_EQ(info.exitCode, 0) << info.output;
  EXPECT_THAT(info.output, HasSubstr("2 tables, 0.0 MB"));
  EXPECT_THAT(info.output, HasSubstr("1 temporary file of unfinished writes"));

  const auto old = run("cache clean --older-than 30 --cache " + dir.string());
  ASSERT_EQ(old.exitCode, 0) << old.output;
  EXPECT_THAT(old.output,
              HasSubstr("removed 1 table (0.0 MB), kept 1 table used in the last 30 days, "
                        "and 1 stale temporary file"));
  EXPECT_FALSE(fs::exists(dir / "box-center-0123.cpdb"));
  EXPECT_TRUE(fs::exists(dir / "circle-center-4567.cpdb"));

  const auto all = run("cache clean --cache " + dir.string());
  EXPECT_THAT(all.output, HasSubstr("removed 1 table"));
  EXPECT_FALSE(fs::exists(dir / "circle-center-4567.cpdb"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));

  EXPECT_EQ(run("cache").exitCode, 2);  // info or clean
  EXPECT_THAT(run("cache info --cache " + (dir / "none").string()).output,
              HasSubstr("empty (the folder does not exist yet"));
}

TEST(CliCache, UsingATableMakesItYoungAgain) {
  const fs::path dir = testing::scratchDir("cli_cache_use");
  // Plan the shelf once (tables built into dir), age every table, plan again: loaded, touched.
  const std::string plan = "plan " + (testing::sourceRoot() / "scenes" / "shelf.yaml").string() +
                           " --cache " + dir.string();
  ASSERT_EQ(run(plan).exitCode, 0);
  for (const auto& entry : fs::directory_iterator(dir))
    age(entry.path(), std::chrono::hours(24 * 90));
  ASSERT_EQ(run(plan).exitCode, 0);
  const PushCacheCleaning done = cleanPushCache(dir, std::chrono::hours(24 * 30));
  EXPECT_EQ(done.removed, 0);
  EXPECT_GT(done.kept, 0);
}

TEST(CliValidate, FilesThatExtendASceneAreValidatedWhole) {
  const fs::path dir = testing::scratchDir("cli_validate_kinds");
  const auto push = run(
      "validate " + (testing::sourceRoot() / "scenes" / "pushes" / "box_off_centre.yaml").string());
  EXPECT_EQ(push.exitCode, 0) << push.output;
  EXPECT_THAT(push.output, HasSubstr("valid push file, scene 'box_off_centre'"));
  const fs::path planFile = dir / "plan.yaml";
  const std::string shelf = (testing::sourceRoot() / "scenes" / "shelf.yaml").string();
  ASSERT_EQ(run("plan " + shelf + " --out " + planFile.string()).exitCode, 0);
  EXPECT_THAT(run("validate " + planFile.string()).output,
              HasSubstr("valid plan file, scene 'shelf'"));
  EXPECT_EQ(run("render " + planFile.string() + " --svg " + (dir / "plan.svg").string()).exitCode,
            0);
  // The section is validated too: a broken plan section is an error of `validate`.
  std::ifstream in(planFile);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("  push_distance: "), 17, "  push_distance: far #");
  std::ofstream(dir / "broken.yaml") << text;
  const auto broken = run("validate " + (dir / "broken.yaml").string());
  EXPECT_EQ(broken.exitCode, 3);
  EXPECT_THAT(broken.output, HasSubstr("error: plan.push_distance: expected a number"));
}

}  // namespace
}  // namespace clutterplan
