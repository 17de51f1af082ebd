// Refined rows (docs/pushdb.md, "Refined rows"): the rows between a table's, simulated when a
// lookup first needs them, are the rows of the grid with halved steps; they are kept beside the
// table and read back to the same answers; a bad file is refused whole, and a row of a good one
// that does not decode is made again when first needed; concurrent lookups make each row once
// and answer as one thread does.
#include <gtest/gtest.h>
// Header-only, as the push database uses it: the test makes checksums fit a file it changes.
#define XXH_INLINE_ALL
#include <xxhash.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <thread>

#include "clutterplan/core/error.hpp"
#include "clutterplan/pushdb/push_cache_files.hpp"
#include "clutterplan/pushdb/push_database.hpp"
#include "clutterplan/pushdb/push_table.hpp"
#include "pushdb/table_format.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

// Two stored samples of the same push agree within a quantisation step (each is the engine's
// rounded; a y that differs in its last bit may round the other way).
constexpr double kQuantum = pushdb_detail::kPositionQuantum + 1e-9;
constexpr double kYawQuantum = pushdb_detail::kYawQuantum + 1e-9;

PushTableInputs coarseInputs(double yStep = 0.01, double yawStepDeg = 30.0) {
  PushTableInputs in;
  in.object = Box(Vec2(0.06, 0.09));
  in.grid.yStep = yStep;
  in.grid.yawStep = degToRad(yawStepDeg);
  in.grid.distance = 0.15;
  in.grid.sampleSpacing = 0.002;
  in.grid.simulationStep = 0.001;
  return in;
}

// The query at grid point (y, yaw) touching the hand, or nullopt where the push misses it.
std::optional<Pose2> touching(const PushTable& table, double y, double yaw) {
  const auto x = table.contactX(y, yaw);
  if (!x) return std::nullopt;
  return Pose2(*x, y, yaw);
}

// Random start poses that the hand reaches, as a planner's lookups are.
std::vector<Pose2> randomStarts(const PushTable& table, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> y(-0.07, 0.07);
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  std::uniform_real_distribution<double> gap(0.0, 0.01);
  std::vector<Pose2> out;
  while (static_cast<int>(out.size()) < n) {
    const double yy = y(rng);
    const double aa = yaw(rng);
    if (const auto X = touching(table, yy, aa)) out.emplace_back(X->x() + gap(rng), yy, aa);
  }
  return out;
}

void expectSameAnswers(const PushQuery& a, const PushQuery& b, double distance) {
  for (double s = 0.0; s <= distance + 1e-12; s += 0.01) {
    const Pose2 pa = a.poseAt(s);
    const Pose2 pb = b.poseAt(s);
    ASSERT_EQ(pa.x(), pb.x()) << "at travel " << s;
    ASSERT_EQ(pa.y(), pb.y()) << "at travel " << s;
    ASSERT_EQ(pa.yaw(), pb.yaw()) << "at travel " << s;
  }
  PushLookupDoubt da{};
  PushLookupDoubt db{};
  EXPECT_EQ(a.graspableTravel(distance, da), b.graspableTravel(distance, db));
  EXPECT_EQ(da, db);
  EXPECT_EQ(a.doubtAt(distance), b.doubtAt(distance));
}

TEST(RefinedRows, AreTheRowsOfTheGridWithHalvedSteps) {
  // A refined query at a point of its level's grid reads that point's row alone; so does a
  // query of a table built with that level's steps, whose row the build simulated.
  const PushTableInputs in = coarseInputs();
  const auto coarse = PushTable::build(in, {2, {}, {}});
  for (int level = 1; level <= PushTable::kMaxRefinement; ++level) {
    const double scale = 1.0 / (1 << level);
    const auto fine = PushTable::build(coarseInputs(0.01 * scale, 30.0 * scale), {2, {}, {}});
    int compared = 0;
    for (int j = -13; j <= 13; j += 3) {
      for (int k = 1; k < 12 << level; k += 5) {
        const double y = j * 0.01 * scale;
        const double yaw = wrapAngle(k * degToRad(30.0) * scale);
        const auto X = touching(*coarse, y, yaw);
        if (!X) continue;
        const PushQuery a = coarse->query(*X, PushLookupMethod::kBilinearBodyOffset, level);
        const PushQuery b = fine->query(*X);
        EXPECT_EQ(a.level(), level);
        for (double s = 0.0; s <= in.grid.distance + 1e-12; s += 0.006) {
          const Pose2 pa = a.poseAt(s);
          const Pose2 pb = b.poseAt(s);
          ASSERT_NEAR(pa.x(), pb.x(), kQuantum)
              << "level " << level << ", y " << y << ", yaw " << yaw << ", travel " << s;
          ASSERT_NEAR(pa.y(), pb.y(), kQuantum);
          ASSERT_NEAR(wrapAngle(pa.yaw() - pb.yaw()), 0.0, kYawQuantum);
        }
        ++compared;
      }
    }
    EXPECT_GT(compared, 20) << "level " << level;
  }
  EXPECT_GT(coarse->refinedRowsMade(), 0u);
  EXPECT_EQ(coarse->refinedRowsHeld(), coarse->refinedRowsMade());
  // Level 0 is the table's own grid, and a level beyond the deepest is refused.
  EXPECT_THROW((void)coarse->query(Pose2(0.1, 0.0, 0.0), PushLookupMethod::kBilinearBodyOffset,
                                   PushTable::kMaxRefinement + 1),
               InvalidArgument);
}

TEST(RefinedRows, AreKeptBesideTheTableAndReadBackToTheSameAnswers) {
  const auto dir = testing::scratchDir("RefinedRowsKept");
  const PushTableInputs in = coarseInputs();
  std::vector<Pose2> starts;
  std::size_t held = 0;
  {
    PushDatabase database(dir, in.grid);
    const auto table = database.entry(in).table;
    starts = randomStarts(*table, 200, 7);
    for (const Pose2& X : starts) {
      (void)table->query(X, PushLookupMethod::kBilinearBodyOffset, 2).poseAt(0.1);
    }
    held = table->refinedRowsHeld();
    ASSERT_GT(held, 100u);
    EXPECT_EQ(database.saveRefinedRows(), 1);
    EXPECT_EQ(database.saveRefinedRows(), 0);  // nothing new
  }
  const auto file = refinedRowsFile(dir / pushTableFileName(in));
  ASSERT_TRUE(std::filesystem::exists(file));
  EXPECT_EQ(inspectPushCache(dir).refinedFiles, 1);

  PushDatabase again(dir, in.grid);
  const auto loaded = again.entry(in).table;
  EXPECT_EQ(loaded->refinedRowsHeld(), held);
  const auto made = PushTable::build(in);  // the same table, its refined rows made anew
  for (const Pose2& X : starts) {
    expectSameAnswers(loaded->query(X, PushLookupMethod::kBilinearBodyOffset, 2),
                      made->query(X, PushLookupMethod::kBilinearBodyOffset, 2), 0.12);
  }
  EXPECT_EQ(loaded->refinedRowsMade(), 0u) << "every row was read back";

  // Cleaning the cache takes the refined rows with their table.
  const PushCacheCleaning done = cleanPushCache(dir, std::chrono::seconds(0));
  EXPECT_EQ(done.removed, 1);
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(RefinedRows, ABadFileIsRefusedWholeAndNamed) {
  const auto dir = testing::scratchDir("RefinedRowsBad");
  const PushTableInputs in = coarseInputs();
  const auto table = PushTable::build(in);
  for (const Pose2& X : randomStarts(*table, 50, 3)) {
    (void)table->query(X, PushLookupMethod::kBilinearBodyOffset, 2).poseAt(0.05);
  }
  const auto good = dir / "good.cpdr";
  table->saveRefinedRows(good);
  std::string bytes;
  {
    std::ifstream f(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  ASSERT_GT(bytes.size(), 1000u);
  PushTableInputs other = in;
  other.friction = 0.5;
  const auto otherTable = PushTable::build(other);
  const auto otherFile = dir / "other.cpdr";
  otherTable->saveRefinedRows(otherFile);

  auto write = [&](const std::string& name, const std::string& content) {
    const auto file = dir / name;
    std::ofstream(file, std::ios::binary | std::ios::trunc)
        .write(content.data(), static_cast<std::streamsize>(content.size()));
    return file;
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x10);
  const std::pair<std::filesystem::path, const char*> cases[] = {
      {write("truncated.cpdr", bytes.substr(0, bytes.size() / 2)), "the header says"},
      {write("short.cpdr", bytes.substr(0, 20)), "shorter than its header"},
      {write("flipped.cpdr", flipped), "payload checksum mismatch"},
      {write("text.cpdr", std::string(200, 'x')), "not a refined-rows file"},
      {otherFile, "for another table"},
  };
  for (const auto& [file, why] : cases) {
    const auto fresh = PushTable::build(in);
    const auto problem = fresh->loadRefinedRows(file);
    ASSERT_TRUE(problem) << file;
    EXPECT_NE(problem->find(file.string()), std::string::npos) << *problem;
    EXPECT_NE(problem->find(why), std::string::npos) << *problem;
    EXPECT_EQ(fresh->refinedRowsHeld(), 0u) << *problem;
  }
  // No file is no problem; the good one is taken whole.
  const auto fresh = PushTable::build(in);
  EXPECT_FALSE(fresh->loadRefinedRows(dir / "missing.cpdr"));
  EXPECT_FALSE(fresh->loadRefinedRows(good));
  EXPECT_EQ(fresh->refinedRowsHeld(), table->refinedRowsHeld());
}

std::string fileBytes(const std::filesystem::path& file) {
  std::ifstream f(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// A file's rows are decoded when first needed. Rows never needed are written back as they were
// read; a row whose samples do not decode (a file whose checksums were made to fit) is simulated
// again when needed, to the same answers, and only that one.
TEST(RefinedRows, RowsAreCheckedWhenFirstNeededAndOneThatDoesNotDecodeIsMadeAgain) {
  const auto dir = testing::scratchDir("RefinedRowsLazy");
  const PushTableInputs in = coarseInputs();
  const auto table = PushTable::build(in);
  const auto starts = randomStarts(*table, 60, 5);
  for (const Pose2& X : starts) {
    (void)table->query(X, PushLookupMethod::kBilinearBodyOffset, 2).poseAt(0.1);
  }
  const auto good = dir / "good.cpdr";
  table->saveRefinedRows(good);
  const std::string bytes = fileBytes(good);

  const auto untouched = PushTable::build(in);
  ASSERT_FALSE(untouched->loadRefinedRows(good));
  untouched->saveRefinedRows(dir / "again.cpdr");
  EXPECT_EQ(fileBytes(dir / "again.cpdr"), bytes);
  EXPECT_EQ(untouched->refinedRowsHeld(), table->refinedRowsHeld());

  // The first row with samples gets a block whose residuals start one byte late.
  constexpr std::size_t kHeader = 64;
  constexpr std::size_t kPlace = 24;
  std::string bad = bytes;
  std::size_t at = kHeader;
  bool corrupted = false;
  while (at < bad.size() && !corrupted) {
    std::uint32_t place[6];
    std::memcpy(place, bad.data() + at, sizeof place);
    const std::size_t blocks = place[3];
    const std::size_t stream = place[4];
    const std::size_t blocksAt = at + kPlace + sizeof(pushdb_detail::RowRecord);
    if (blocks > 1) {
      pushdb_detail::BlockRecord second;
      std::memcpy(&second, bad.data() + blocksAt + sizeof second, sizeof second);
      ++second.streamOffset;
      std::memcpy(bad.data() + blocksAt + sizeof second, &second, sizeof second);
      corrupted = true;
    }
    at = blocksAt + blocks * sizeof(pushdb_detail::BlockRecord) + stream;
    at += (8 - at % 8) % 8;
  }
  ASSERT_TRUE(corrupted);
  // Checksums that fit: the payload's, then the header's (with its own field zero).
  const std::uint64_t payload = XXH3_64bits(bad.data() + kHeader, bad.size() - kHeader);
  std::memcpy(bad.data() + 48, &payload, sizeof payload);
  std::uint64_t header = 0;
  std::memcpy(bad.data() + 56, &header, sizeof header);
  header = XXH3_64bits(bad.data(), kHeader);
  std::memcpy(bad.data() + 56, &header, sizeof header);
  const auto badFile = dir / "bad.cpdr";
  std::ofstream(badFile, std::ios::binary)
      .write(bad.data(), static_cast<std::streamsize>(bad.size()));

  const auto loaded = PushTable::build(in);
  ASSERT_FALSE(loaded->loadRefinedRows(badFile)) << "its places and sizes are all right";
  EXPECT_EQ(loaded->refinedRowsHeld(), table->refinedRowsHeld());
  for (const Pose2& X : starts) {
    expectSameAnswers(loaded->query(X, PushLookupMethod::kBilinearBodyOffset, 2),
                      table->query(X, PushLookupMethod::kBilinearBodyOffset, 2), 0.1);
  }
  EXPECT_EQ(loaded->refinedRowsMade(), 1u);
  EXPECT_EQ(loaded->refinedRowsHeld(), table->refinedRowsHeld());
}

TEST(RefinedRows, ConcurrentLookupsAnswerAsOneThreadDoes) {
  const PushTableInputs in = coarseInputs();
  const auto shared = PushTable::build(in);
  const auto alone = PushTable::build(in);
  const std::vector<Pose2> starts = randomStarts(*shared, 300, 11);
  std::vector<Pose2> answers(starts.size());
  auto work = [&](std::size_t from) {
    for (std::size_t i = from; i < starts.size(); i += 2) {
      answers[i] = shared->query(starts[i], PushLookupMethod::kBilinearBodyOffset, 2).poseAt(0.1);
    }
  };
  std::thread a(work, 0);
  std::thread b(work, 1);
  a.join();
  b.join();
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Pose2 expected =
        alone->query(starts[i], PushLookupMethod::kBilinearBodyOffset, 2).poseAt(0.1);
    ASSERT_EQ(answers[i].x(), expected.x()) << i;
    ASSERT_EQ(answers[i].y(), expected.y()) << i;
    ASSERT_EQ(answers[i].yaw(), expected.yaw()) << i;
  }
  EXPECT_EQ(shared->refinedRowsHeld(), alone->refinedRowsHeld());
}

}  // namespace
}  // namespace clutterplan
