// The push table file and the cache: round trip, every corruption kind detected and rebuilt,
// concurrent builders, cache directory resolution.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <thread>

#include "clutterplan/pushdb/push_database.hpp"
#include "clutterplan/pushdb/push_table.hpp"
#include "pushdb/table_format.hpp"
#include "test_paths.hpp"

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace clutterplan {
namespace {

using LoadProblem = PushTable::LoadProblem;

PushGridSpec tinyGrid() {
  PushGridSpec g;
  g.yStep = 0.02;
  g.yawStep = degToRad(60.0);
  g.distance = 0.06;
  g.sampleSpacing = 0.002;
  g.simulationStep = 0.002;
  return g;
}

PushTableInputs tinyInputs(double friction = 0.6) {
  return PushTableInputs{Hand::pr2(), Box(Vec2(0.05, 0.07)), PressureDistribution::kCenter,
                         friction, tinyGrid()};
}

std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeAll(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

pushdb_detail::FileHeader headerOf(const std::string& bytes) {
  pushdb_detail::FileHeader h;
  std::memcpy(&h, bytes.data(), sizeof h);
  return h;
}

// Replaces the header and re-seals its checksum, as a foreign producer would.
std::string withHeader(std::string bytes, pushdb_detail::FileHeader h) {
  h.headerChecksum = 0;
  h.headerChecksum = XXH3_64bits(&h, sizeof h);
  bytes.replace(0, std::min(bytes.size(), sizeof h), reinterpret_cast<const char*>(&h), sizeof h);
  return bytes;
}

class PushCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::scratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  std::filesystem::path fileFor(const PushTableInputs& in) const {
    return dir_ / pushTableFileName(in);
  }
  std::filesystem::path dir_;
};

TEST_F(PushCache, RoundTripIsByteIdenticalAndPredictsTheSame) {
  const PushTableInputs in = tinyInputs();
  const auto built = PushTable::build(in);
  const auto file = fileFor(in);
  built->save(file);
  const auto loaded = PushTable::load(file, in);
  ASSERT_TRUE(loaded.table) << loaded.message;
  EXPECT_EQ(loaded.problem, LoadProblem::kNone);
  ASSERT_EQ(loaded.table->bytes().size(), built->bytes().size());
  EXPECT_TRUE(
      std::equal(built->bytes().begin(), built->bytes().end(), loaded.table->bytes().begin()));
  EXPECT_EQ(readAll(file).size(), built->bytes().size());
  const Pose2 X(0.06, 0.01, 0.3);
  const auto a = built->predict(X, 0.05);
  const auto b = loaded.table->predict(X, 0.05);
  EXPECT_EQ(a.X_H0O.x(), b.X_H0O.x());
  EXPECT_EQ(a.X_H0O.y(), b.X_H0O.y());
  EXPECT_EQ(a.X_H0O.yaw(), b.X_H0O.yaw());
  // The header says what it is.
  const auto h = headerOf(readAll(file));
  EXPECT_EQ(std::string(h.producer).rfind("clutterplan ", 0), 0u);
  EXPECT_EQ(h.formatVersion, kPushTableFormatVersion);
  EXPECT_EQ(h.rowsOffset % 64, 0u);
  EXPECT_EQ(h.blocksOffset % 64, 0u);
  EXPECT_EQ(h.streamOffset % 64, 0u);
}

TEST_F(PushCache, EveryCorruptionIsDetected) {
  const PushTableInputs in = tinyInputs();
  const auto file = fileFor(in);
  PushTable::build(in)->save(file);
  const std::string good = readAll(file);
  const auto h = headerOf(good);

  auto expectProblem = [&](const std::string& bytes, LoadProblem expected, const char* what) {
    writeAll(file, bytes);
    const auto r = PushTable::load(file, in);
    EXPECT_FALSE(r.table) << what;
    EXPECT_EQ(r.problem, expected) << what << ": " << r.message;
    EXPECT_NE(r.message.find(file.string()), std::string::npos) << r.message;
  };
  expectProblem(good.substr(0, 100), LoadProblem::kTruncated, "cut inside the header");
  expectProblem(good.substr(0, good.size() - 8), LoadProblem::kTruncated, "cut in the payload");
  expectProblem("", LoadProblem::kTruncated, "empty");
  std::string flipped = good;
  flipped[60] = static_cast<char>(flipped[60] ^ 0x10);  // inside yStep
  expectProblem(flipped, LoadProblem::kCorruptHeader, "header byte flipped");
  flipped = good;
  flipped[h.streamOffset + 13] = static_cast<char>(flipped[h.streamOffset + 13] ^ 0x01);
  expectProblem(flipped, LoadProblem::kCorruptPayload, "payload byte flipped");
  // A producer's bug sealed with valid checksums: the structure is checked as well.
  auto sealed = [](std::string bytes) {
    auto sh = headerOf(bytes);
    sh.payloadChecksum = XXH3_64bits(bytes.data() + sh.payloadOffset, sh.payloadSize);
    return withHeader(std::move(bytes), sh);
  };
  EXPECT_TRUE(PushTable::load((writeAll(file, sealed(good)), file), in).table) << "resealed as is";
  flipped = good;
  flipped[h.blocksOffset + sizeof(pushdb_detail::BlockRecord) + 12] ^= 0x01;
  expectProblem(sealed(flipped), LoadProblem::kCorruptPayload, "sealed: a block's offset");
  flipped = good;
  flipped[h.streamOffset] = static_cast<char>(0xF8);  // an escape of 16 nibbles
  expectProblem(sealed(flipped), LoadProblem::kCorruptPayload, "sealed: a long residual");
  flipped = good;
  flipped[h.rowsOffset + 32] ^= 0x01;  // the first row's sample count
  expectProblem(sealed(flipped), LoadProblem::kCorruptPayload, "sealed: a row's sample count");
  flipped = good;
  flipped[h.rowsOffset + 3] = static_cast<char>(flipped[h.rowsOffset + 3] ^ 0x80);
  expectProblem(flipped, LoadProblem::kCorruptPayload, "row byte flipped");
  flipped = good;
  flipped[0] = 'X';
  expectProblem(flipped, LoadProblem::kNotATable, "magic");
  auto other = h;
  other.formatVersion += 1;
  expectProblem(withHeader(good, other), LoadProblem::kWrongVersion, "format version");
  other = h;
  other.engineVersion += 1;
  expectProblem(withHeader(good, other), LoadProblem::kWrongVersion, "engine version");
  other = h;
  other.endianProbe = 0x04030201u;
  expectProblem(withHeader(good, other), LoadProblem::kWrongEndianness, "byte order");
  other = h;
  other.payloadSize += 64;
  expectProblem(withHeader(good, other), LoadProblem::kCorruptHeader, "sealed bad size");
  expectProblem(good + std::string(64, '\0'), LoadProblem::kCorruptPayload, "trailing bytes");
  // A valid table for other inputs.
  writeAll(file, good);
  const auto r = PushTable::load(file, tinyInputs(0.5));
  EXPECT_EQ(r.problem, LoadProblem::kKeyMismatch);
  EXPECT_EQ(PushTable::load(dir_ / "absent.cpdb", in).problem, LoadProblem::kMissing);
  EXPECT_EQ(PushTable::load(dir_, in).problem, LoadProblem::kIoError);
}

TEST_F(PushCache, DatabaseReportsAndRebuildsEveryBadFile) {
  const PushTableInputs in = tinyInputs();
  const auto file = fileFor(in);
  std::string good;
  {
    PushDatabase db(dir_, tinyGrid());
    const auto e = db.entry(in);
    EXPECT_EQ(e.outcome, PushCacheOutcome::kBuilt);
    EXPECT_EQ(e.file, file);
    EXPECT_TRUE(e.diagnostic.empty());
    EXPECT_EQ(db.entry(in).outcome, PushCacheOutcome::kMemory);
    good = readAll(file);
  }
  {
    PushDatabase db(dir_, tinyGrid());
    EXPECT_EQ(db.entry(in).outcome, PushCacheOutcome::kLoaded);
  }
  const auto h = headerOf(good);
  auto version = h;
  version.formatVersion = 99;
  std::string payloadFlip = good;
  payloadFlip[good.size() - 70] = static_cast<char>(payloadFlip[good.size() - 70] ^ 0x04);
  std::string headerFlip = good;
  headerFlip[40] = static_cast<char>(headerFlip[40] ^ 0x01);  // yCount
  // Another entry's valid file under this entry's name.
  PushTableInputs otherInputs = tinyInputs(0.3);
  std::string foreign(reinterpret_cast<const char*>(PushTable::build(otherInputs)->bytes().data()),
                      PushTable::build(otherInputs)->bytes().size());
  const std::pair<std::string, const char*> bad[] = {{good.substr(0, good.size() / 2), "truncated"},
                                                     {headerFlip, "corrupt (header)"},
                                                     {payloadFlip, "corrupt (payload)"},
                                                     {withHeader(good, version), "another format"},
                                                     {foreign, "key mismatch"}};
  for (const auto& [bytes, reason] : bad) {
    writeAll(file, bytes);
    PushDatabase db(dir_, tinyGrid());
    const auto e = db.entry(in);
    EXPECT_EQ(e.outcome, PushCacheOutcome::kRebuilt) << reason;
    EXPECT_NE(e.diagnostic.find(reason), std::string::npos) << e.diagnostic;
    // Reported once: the held entry is not re-checked, and the rewritten file is valid again.
    EXPECT_EQ(db.entry(in).outcome, PushCacheOutcome::kMemory);
    EXPECT_EQ(readAll(file), good) << reason;
    EXPECT_EQ(PushDatabase(dir_, tinyGrid()).entry(in).outcome, PushCacheOutcome::kLoaded);
  }
}

TEST_F(PushCache, ChangedFrictionOrShapeUsesAnotherFile) {
  PushDatabase db(dir_, tinyGrid());
  const auto a = db.entry(tinyInputs(0.6));
  const auto b = db.entry(tinyInputs(0.4));
  PushTableInputs shape = tinyInputs();
  shape.object = Box(Vec2(0.05, 0.071));
  const auto c = db.entry(shape);
  EXPECT_EQ(b.outcome, PushCacheOutcome::kBuilt);
  EXPECT_EQ(c.outcome, PushCacheOutcome::kBuilt);
  EXPECT_NE(a.file, b.file);
  EXPECT_NE(a.file, c.file);
  EXPECT_NE(a.table->key(), b.table->key());
}

TEST_F(PushCache, ConcurrentThreadsBuildingTheSameEntryLeaveAValidFile) {
  const PushTableInputs in = tinyInputs();
  std::vector<std::thread> threads;
  std::vector<PushCacheOutcome> outcomes(4);
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] {
      PushDatabase db(dir_, tinyGrid());  // separate databases: no shared lock
      outcomes[static_cast<std::size_t>(i)] = db.entry(in).outcome;
    });
  }
  for (auto& t : threads) t.join();
  for (auto o : outcomes) EXPECT_NE(o, PushCacheOutcome::kRebuilt);
  const auto r = PushTable::load(fileFor(in), in);
  EXPECT_TRUE(r.table) << r.message;
  // No temporaries left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1);
}

TEST_F(PushCache, ConcurrentProcessesBuildingTheSameEntryLeaveAValidFile) {
  const PushTableInputs in = tinyInputs();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    int code = 0;
    try {
      for (int i = 0; i < 3; ++i) {
        PushDatabase db(dir_, tinyGrid());
        if (db.entry(in).outcome == PushCacheOutcome::kRebuilt) code = 2;
        std::filesystem::remove(fileFor(in));
      }
      PushDatabase db(dir_, tinyGrid());
      if (db.entry(in).outcome == PushCacheOutcome::kRebuilt) code = 2;
    } catch (...) {
      code = 3;
    }
    ::_exit(code);
  }
  for (int i = 0; i < 3; ++i) {
    PushDatabase db(dir_, tinyGrid());
    EXPECT_NE(db.entry(in).outcome, PushCacheOutcome::kRebuilt);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const auto r = PushTable::load(fileFor(in), in);
  EXPECT_TRUE(r.table) << r.message;
}

TEST_F(PushCache, UnwritableDirectoryStillGivesATable) {
  const auto blocker = dir_ / "not_a_dir";
  writeAll(blocker, "x");
  PushDatabase db(blocker / "cache", tinyGrid());
  const auto e = db.entry(tinyInputs());
  ASSERT_TRUE(e.table);
  EXPECT_EQ(e.outcome, PushCacheOutcome::kBuilt);
  EXPECT_NE(e.diagnostic.find("cannot write"), std::string::npos) << e.diagnostic;
}

TEST_F(PushCache, MemoryOnlyDatabaseAndSceneTables) {
  PushDatabase db({}, tinyGrid());
  Scene scene;
  scene.objects.push_back({"a", Box(Vec2(0.05, 0.07)), Pose2(), true, std::nullopt, std::nullopt});
  scene.objects.push_back({"b", Circle(0.03), Pose2(0.2, 0, 0), false, std::nullopt, 0.3});
  const auto tables = pushTablesForScene(scene, db);
  ASSERT_EQ(tables.items.size(), 4u);  // 2 objects × {center, periphery}
  EXPECT_EQ(tables.items[0].object, "a");
  EXPECT_EQ(tables.items[1].pressure, PressureDistribution::kPeriphery);
  EXPECT_EQ(tables.items[2].entry.table->inputs().friction, 0.3);
  for (const auto& item : tables.items) {
    EXPECT_EQ(item.entry.outcome, PushCacheOutcome::kBuilt);
    EXPECT_TRUE(item.entry.file.empty());
  }
  const PushPredictor predictor =
      db.predictor(scene.hand, Circle(0.03), PressureDistribution::kCenter, 0.3);
  EXPECT_EQ(predictor.predict(Pose2(0.1, 0, 0), 0.0).outcome, PushOutcome::kUntouched);
}

TEST(PushCacheDir, ResolvesFromTheEnvironment) {
  auto saved = [](const char* name) {
    const char* v = std::getenv(name);
    return v ? std::optional<std::string>(v) : std::nullopt;
  };
  const auto cache = saved("CLUTTERPLAN_CACHE_DIR");
  const auto xdg = saved("XDG_CACHE_HOME");
  const auto home = saved("HOME");
  ::setenv("CLUTTERPLAN_CACHE_DIR", "/tmp/a", 1);
  ::setenv("XDG_CACHE_HOME", "/tmp/b", 1);
  ::setenv("HOME", "/tmp/c", 1);
  EXPECT_EQ(defaultPushCacheDir(), std::filesystem::path("/tmp/a"));
  ::unsetenv("CLUTTERPLAN_CACHE_DIR");
  EXPECT_EQ(defaultPushCacheDir(), std::filesystem::path("/tmp/b/clutterplan"));
  ::unsetenv("XDG_CACHE_HOME");
  EXPECT_EQ(defaultPushCacheDir(), std::filesystem::path("/tmp/c/.cache/clutterplan"));
  auto restore = [](const char* name, const std::optional<std::string>& v) {
    if (v) {
      ::setenv(name, v->c_str(), 1);
    } else {
      ::unsetenv(name);
    }
  };
  restore("CLUTTERPLAN_CACHE_DIR", cache);
  restore("XDG_CACHE_HOME", xdg);
  restore("HOME", home);
}

}  // namespace
}  // namespace clutterplan

namespace clutterplan {
namespace {

TEST_F(PushCache, AStoppedBuildGivesNoTableAndWritesNothing) {
  int polls = 0;
  PushBuildOptions options;
  options.shouldStop = [&polls] { return ++polls > 5; };
  EXPECT_EQ(PushTable::build(tinyInputs(), options), nullptr);
  PushDatabase db(dir_, tinyGrid(), options);
  const auto e = db.entry(tinyInputs());
  EXPECT_EQ(e.outcome, PushCacheOutcome::kStopped);
  EXPECT_FALSE(e.table);
  EXPECT_FALSE(std::filesystem::exists(fileFor(tinyInputs())));
}

// The example at the top of docs/pushdb.md, with a scratch cache directory and a tiny grid.
TEST_F(PushCache, DocsExampleRuns) {
  Scene scene;
  scene.objects.push_back({"can", Circle(0.033), Pose2(), true, std::nullopt, std::nullopt});
  const SceneObject& object = scene.objects[0];
  const Pose2 X_HO(0.08, 0.01, 0.0);
  PushDatabase db(dir_, tinyGrid(), PushBuildOptions{.threads = 2});
  PushPredictor can = db.predictor(scene.hand, object.shape, PressureDistribution::kCenter,
                                   scene.frictionFor(object));
  PushPrediction p = can.predict(X_HO, 0.05);
  std::vector<PushSample> path = can.trajectory(X_HO, 0.05);
  EXPECT_EQ(p.outcome, PushOutcome::kPushed);
  EXPECT_NEAR(p.contactTravel, 0.08 - 0.033, 1e-12);
  EXPECT_GT(p.X_H0O.x(), X_HO.x());
  ASSERT_EQ(path.size(), 26u);  // every 2 mm of this grid, 0 to 50 mm
  EXPECT_NEAR((path.back().X_H0O.translation() - p.X_H0O.translation()).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace clutterplan
