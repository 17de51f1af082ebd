#include "clutterplan/pushdb/push_database.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdlib>
#include <system_error>

#include "clutterplan/core/atomic_file.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/pushdb/push_cache_files.hpp"

namespace clutterplan {
namespace {

std::filesystem::path envPath(const char* name) {
  const char* value = std::getenv(name);
  return (value != nullptr && *value != '\0') ? std::filesystem::path(value)
                                              : std::filesystem::path();
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::filesystem::path defaultPushCacheDir() {
  if (auto dir = envPath("CLUTTERPLAN_CACHE_DIR"); !dir.empty()) return dir;
  if (auto dir = envPath("XDG_CACHE_HOME"); !dir.empty()) return dir / "clutterplan";
  if (auto dir = envPath("HOME"); !dir.empty()) return dir / ".cache" / "clutterplan";
  return std::filesystem::temp_directory_path() / "clutterplan-cache";
}

std::string pushTableFileName(const PushTableInputs& inputs) {
  return fmt::format("{}-{}-{}.cpdb", toString(inputs.object.type()), toString(inputs.pressure),
                     pushTableKey(inputs).hex());
}

std::filesystem::path refinedRowsFile(const std::filesystem::path& tableFile) {
  std::filesystem::path file = tableFile;
  file.replace_extension(".cpdr");
  return file;
}

const char* toString(PushCacheOutcome outcome) {
  switch (outcome) {
    case PushCacheOutcome::kMemory:
      return "in memory";
    case PushCacheOutcome::kLoaded:
      return "reused";
    case PushCacheOutcome::kBuilt:
      return "built";
    case PushCacheOutcome::kRebuilt:
      return "rebuilt";
    case PushCacheOutcome::kStopped:
      return "stopped";
  }
  return "unknown";
}

PushPredictor::PushPredictor(std::shared_ptr<const PushTable> table) : table_(std::move(table)) {
  if (!table_) throw InvalidArgument("PushPredictor needs a table");
}

PushDatabase::PushDatabase(std::filesystem::path cacheDir, PushGridSpec grid,
                           PushBuildOptions build)
    : cacheDir_(std::move(cacheDir)), grid_(grid), build_(std::move(build)) {
  grid_.validate();
  if (build_.threads < 1) {
    throw InvalidArgument(
        fmt::format("push database: threads must be >= 1, got {}", build_.threads));
  }
  // Tables an interrupted run was writing when it died are never read: clear them away.
  if (!cacheDir_.empty()) removeStaleTemporaries(cacheDir_);
}

PushDatabase::~PushDatabase() {
  try {
    saveRefinedRows();
  } catch (const std::exception& e) {
    spdlog::warn("push database: refined rows not saved: {}", e.what());
  } catch (...) {
    spdlog::warn("push database: refined rows not saved");
  }
}

int PushDatabase::saveRefinedRows() {
  std::lock_guard lock(mutex_);
  int written = 0;
  int failed = 0;
  std::string firstFailure;
  for (auto& [key, refined] : refinedFiles_) {
    const PushTable& table = *tables_.at(key);
    // Rows simulated since the file was read or written: new ones, or ones that replace a row
    // of the file that did not decode.
    const std::size_t made = table.refinedRowsMade();
    if (made == refined.savedRows) continue;
    try {
      table.saveRefinedRows(refined.file);
      refined.savedRows = made;
      ++written;
    } catch (const std::exception& e) {
      if (failed++ == 0) firstFailure = fmt::format("'{}': {}", refined.file.string(), e.what());
    }
  }
  // One warning for all of them: a read-only cache would otherwise warn once per table per run.
  if (failed > 0) {
    spdlog::warn(
        "cannot write the refined rows of {} table{} ({}{}); they are simulated again when "
        "needed",
        failed, failed == 1 ? "" : "s", firstFailure, failed > 1 ? ", …" : "");
  }
  return written;
}

PushCacheEntry PushDatabase::entry(const PushTableInputs& inputs) {
  const auto start = std::chrono::steady_clock::now();
  const PushTableKey key = pushTableKey(inputs);
  PushCacheEntry out;
  // One lock for the whole load-or-build: concurrent callers of the same entry wait for it
  // instead of building it twice (a build is parallel inside).
  std::lock_guard lock(mutex_);
  if (auto it = tables_.find({key.low, key.high}); it != tables_.end()) {
    out.table = it->second;
    out.outcome = PushCacheOutcome::kMemory;
    return out;
  }
  bool rebuild = false;
  if (!cacheDir_.empty()) {
    out.file = cacheDir_ / pushTableFileName(inputs);
    PushTable::LoadResult loaded = PushTable::load(out.file, inputs);
    if (loaded.table) {
      out.table = std::move(loaded.table);
      out.outcome = PushCacheOutcome::kLoaded;
      markPushTableUsed(out.file);  // its age, for `clutterplan cache clean --older-than`
    } else if (loaded.problem != PushTable::LoadProblem::kMissing) {
      rebuild = true;
      out.diagnostic = loaded.message + "; rebuilding it";
      spdlog::warn("{}", out.diagnostic);
    }
  }
  if (!out.table) {
    out.table = PushTable::build(inputs, build_);
    if (!out.table) {
      out.outcome = PushCacheOutcome::kStopped;
      out.diagnostic += (out.diagnostic.empty() ? "" : "; ") + std::string("build stopped");
      out.seconds = secondsSince(start);
      return out;
    }
    out.outcome = rebuild ? PushCacheOutcome::kRebuilt : PushCacheOutcome::kBuilt;
    if (!cacheDir_.empty()) {
      try {
        std::filesystem::create_directories(cacheDir_);
        out.table->save(out.file);
      } catch (const std::exception& e) {
        const std::string message =
            fmt::format("cannot write push table '{}': {}", out.file.string(), e.what());
        spdlog::warn("{}", message);
        out.diagnostic += (out.diagnostic.empty() ? "" : "; ") + message;
      }
    }
  }
  if (!cacheDir_.empty()) {
    // The rows between the table's that earlier runs simulated, if they kept any.
    RefinedFile refined{refinedRowsFile(out.file), 0};
    if (auto problem = out.table->loadRefinedRows(refined.file)) spdlog::warn("{}", *problem);
    refined.savedRows = out.table->refinedRowsMade();
    refinedFiles_.emplace(std::make_pair(key.low, key.high), std::move(refined));
  }
  tables_.emplace(std::make_pair(key.low, key.high), out.table);
  out.seconds = secondsSince(start);
  return out;
}

PushCacheEntry PushDatabase::entry(const Hand& hand, const Shape& object,
                                   PressureDistribution pressure, double friction) {
  return entry(PushTableInputs{hand, object, pressure, friction, grid_});
}

PushPredictor PushDatabase::predictor(const Hand& hand, const Shape& object,
                                      PressureDistribution pressure, double friction) {
  PushCacheEntry e = entry(hand, object, pressure, friction);
  if (!e.table) throw InvalidArgument("push database: the build was stopped; no predictor");
  return PushPredictor(std::move(e.table));
}

ScenePushTables pushTablesForScene(const Scene& scene, PushDatabase& database) {
  ScenePushTables out;
  for (const SceneObject& object : scene.objects) {
    for (PressureDistribution pressure : scene.physics.pressure) {
      out.items.push_back(
          {object.name, pressure,
           database.entry(scene.hand, object.shape, pressure, scene.frictionFor(object))});
    }
  }
  return out;
}

}  // namespace clutterplan
