#include "clutterplan/core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <system_error>
#include <thread>

#include "test_paths.hpp"

namespace clutterplan {
namespace {

std::string readAll(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(AtomicFile, WritesAndReplacesLeavingNoTemporary) {
  const auto dir = testing::scratchDir("atomic_file");
  const auto path = dir / "out.txt";
  writeFileAtomically(path, "first");
  EXPECT_EQ(readAll(path), "first");
  writeFileAtomically(path, "second, longer");
  EXPECT_EQ(readAll(path), "second, longer");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(AtomicFile, FailureLeavesTheOldFileIntact) {
  const auto dir = testing::scratchDir("atomic_file_fail");
  const auto path = dir / "out.txt";
  writeFileAtomically(path, "kept");
  // Renaming over a directory fails: the original file must stay and no temporary remain.
  const auto directoryTarget = dir / "subdir";
  std::filesystem::create_directories(directoryTarget / "child");
  EXPECT_THROW(writeFileAtomically(directoryTarget, "x"), std::system_error);
  EXPECT_EQ(readAll(path), "kept");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2);
}

TEST(AtomicFile, MissingDirectoryIsAnErrorNamingThePath) {
  try {
    writeFileAtomically("/nonexistent-dir-for-clutterplan/out.txt", "x");
    FAIL() << "expected an exception";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find("nonexistent-dir-for-clutterplan"), std::string::npos);
  }
}

TEST(AtomicFile, DevicesAndPipesAreWrittenNotReplaced) {
  // /dev/null stays a character device (renaming over it, as root, would replace the system's).
  writeFileAtomically("/dev/null", "discarded");
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));

  const auto dir = testing::scratchDir("atomic_file_fifo");
  const auto fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = readAll(fifo); });
  writeFileAtomically(fifo, "through the pipe");
  reader.join();
  EXPECT_EQ(received, "through the pipe");
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
}

TEST(AtomicFile, ASymbolicLinkKeepsPointingAtTheReplacedFile) {
  const auto dir = testing::scratchDir("atomic_file_link");
  writeFileAtomically(dir / "real.txt", "old");
  std::filesystem::create_symlink("real.txt", dir / "link.txt");
  writeFileAtomically(dir / "link.txt", "new");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.txt"));
  EXPECT_EQ(readAll(dir / "real.txt"), "new");
}

TEST(AtomicFile, ADirectoryIsRefusedWithItsName) {
  const auto dir = testing::scratchDir("atomic_file_dir");
  try {
    writeFileAtomically(dir, "x");
    FAIL() << "expected an exception";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find("refusing to replace"), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, StaleTemporariesAreRemovedALiveWritersAreKept) {
  const auto dir = testing::scratchDir("atomic_file_stale");
  auto touch = [&](const std::string& name) { std::ofstream(dir / name) << "partial"; };
  touch(".table.cpdb.tmp.999999999.0");                           // no such process
  touch(".table.cpdb.tmp." + std::to_string(::getpid()) + ".3");  // this one: alive
  touch("table.cpdb");                                            // a finished table
  touch(".notes.tmp.12x.1");                                      // not a temporary's name
  EXPECT_EQ(removeStaleTemporaries(dir), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / ".table.cpdb.tmp.999999999.0"));
  EXPECT_TRUE(
      std::filesystem::exists(dir / (".table.cpdb.tmp." + std::to_string(::getpid()) + ".3")));
  EXPECT_TRUE(std::filesystem::exists(dir / "table.cpdb"));
  EXPECT_TRUE(std::filesystem::exists(dir / ".notes.tmp.12x.1"));
  EXPECT_EQ(removeStaleTemporaries(dir / "missing"), 0);
}

}  // namespace
}  // namespace clutterplan
