#pragma once
// What each fuzz target does with one input, shared by the libFuzzer programs (fuzz_*.cpp,
// built with CLUTTERPLAN_FUZZ) and by the regression test that replays the inputs kept in
// tests/fuzz/ with the normal build. Loading must never crash, hang or throw: a bad input is
// diagnostics, never an exception (docs/hardening.md, "Fuzzing").
#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <cstdio>
#include <cstdlib>

#include "clutterplan/io/plan_output.hpp"
#include "clutterplan/io/push_file.hpp"
#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/io/scene_writer.hpp"
#include "clutterplan/pushdb/push_table.hpp"
#include "clutterplan/task/task_plan_file.hpp"

namespace clutterplan::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A scene file (clutterplan validate): loaded, and when valid, written (sceneToYaml) and
/// loaded again, which must succeed: what the writer writes, the loader reads.
inline void sceneLoader(const std::uint8_t* data, std::size_t size) {
  const auto loaded = loadSceneString(text(data, size), "fuzz.yaml");
  (void)loaded.diagnostics.format();
  if (!loaded.scene) return;
  const auto again = loadSceneString(sceneToYaml(*loaded.scene), "rewritten.yaml");
  if (!again.scene) {
    std::fprintf(stderr, "a valid scene, written, does not load again:\n%s",
                 again.diagnostics.format().c_str());
    std::abort();
  }
}

/// A push file (clutterplan simulate).
inline void pushFileLoader(const std::uint8_t* data, std::size_t size) {
  const auto loaded = loadPushFileString(text(data, size), "fuzz.yaml");
  (void)loaded.diagnostics.format();
}

/// A plan file and a task-plan file (clutterplan check reads both).
inline void planFileLoaders(const std::uint8_t* data, std::size_t size) {
  const std::string yaml = text(data, size);
  (void)loadPlanFileString(yaml, "fuzz.yaml").diagnostics.format();
  (void)loadTaskPlanFileString(yaml, "fuzz.yaml").diagnostics.format();
}

/// The inputs of the table the push-table target reads: a small box, a coarse grid, a short
/// push, so that building the reference table (the seed) takes milliseconds.
inline PushTableInputs fuzzTableInputs() {
  PushTableInputs inputs;
  inputs.object = Box(Vec2(0.04, 0.05));
  inputs.grid.yStep = 0.02;
  inputs.grid.yawStep = kPi / 3.0;
  inputs.grid.distance = 0.05;
  inputs.grid.sampleSpacing = 5e-3;
  inputs.grid.simulationStep = 1e-3;
  return inputs;
}

/// A file written to a scratch path of this process (removed when it exits).
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("clutterplan_fuzz_" + std::to_string(::getpid()) + "_" + name)) {}
  ~ScratchFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& write(const std::string& content) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    return path_;
  }

 private:
  std::filesystem::path path_;
};

/// A valid file damaged as the input says, so that every input starts near one: byte 0 odd, the
/// rest is the whole file; else bytes 1–4 give a length to cut the file to (when below its size)
/// and each following 5 bytes an offset and a value to write there.
inline std::string damaged(const std::string& valid, const std::uint8_t* data, std::size_t size) {
  if (size > 0 && (data[0] & 1u) != 0) return text(data + 1, size - 1);
  std::string content = valid;
  auto word = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v |= std::uint32_t{data[at + i]} << (8 * i);
    return v;
  };
  if (size >= 5 && word(1) < content.size()) content.resize(word(1));
  for (std::size_t at = 5; at + 5 <= size && !content.empty(); at += 5) {
    content[word(at) % content.size()] = static_cast<char>(data[at + 4]);
  }
  return content;
}

/// A push-table file (the push database's cache), mapped and validated; when it is accepted,
/// lookups over it must not crash either. The input is a damage description (damaged()).
inline void pushTableReader(const std::uint8_t* data, std::size_t size) {
  static const PushTableInputs inputs = fuzzTableInputs();
  static const auto valid = [] {
    const auto table = PushTable::build(inputs);
    const auto bytes = table->bytes();
    return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }();
  static const ScratchFile scratch("table.cpdb");
  const auto loaded = PushTable::load(scratch.write(damaged(valid, data, size)), inputs);
  if (loaded.table) {
    for (double y : {-0.02, 0.0, 0.013}) {
      (void)loaded.table->predict(Pose2(0.05, y, 0.3), 0.04);
    }
  }
}

/// A refined-rows file (kept beside a table, docs/pushdb.md), read into a table; when it is
/// accepted, refined lookups over it must not crash either. The input is a damage description
/// (damaged()) of a file holding rows of every refined level.
inline void refinedRowsReader(const std::uint8_t* data, std::size_t size) {
  static const PushTableInputs inputs = fuzzTableInputs();
  static const ScratchFile tableFile("refined_table.cpdb");
  static const ScratchFile rowsFile("refined_rows.cpdr");
  static const ScratchFile copyFile("refined_rows_copy.cpdr");
  static const auto valid = [] {
    const auto table = PushTable::build(inputs);
    table->save(tableFile.path());
    // Out to where the hand stops touching it, so that some rows have no contact.
    for (double y = -0.1; y <= 0.1; y += 0.0037) {
      for (double yaw = -3.0; yaw <= 3.0; yaw += 0.41) {
        if (const auto x = table->contactX(y, yaw)) {
          (void)table->query(Pose2(*x, y, yaw), PushLookupMethod::kBilinearBodyOffset,
                             PushTable::kMaxRefinement);
        }
      }
    }
    table->saveRefinedRows(rowsFile.path());
    std::ifstream in(rowsFile.path(), std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  const auto table = PushTable::load(tableFile.path(), inputs).table;
  if (!table) std::abort();  // the scratch table is valid
  if (table->loadRefinedRows(rowsFile.write(damaged(valid, data, size)))) return;
  for (double y : {-0.021, 0.0, 0.013}) {
    if (const auto x = table->contactX(y, 0.3)) {
      (void)table
          ->query(Pose2(*x, y, 0.3), PushLookupMethod::kBilinearBodyOffset,
                  PushTable::kMaxRefinement)
          .poseAt(0.04);
    }
  }
  // The rows not needed are written back as they were read.
  table->saveRefinedRows(copyFile.path());
}

}  // namespace clutterplan::fuzz
