#pragma once
// The push database: one PushTable per (object geometry, hand, pressure, friction, grid, engine
// version), kept as files in a cache directory and in memory. Planners ask it for predictors.
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/pushdb/push_table.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// The cache directory when none is given: $CLUTTERPLAN_CACHE_DIR, else
/// $XDG_CACHE_HOME/clutterplan, else $HOME/.cache/clutterplan, else `<temp>/clutterplan-cache`.
CLUTTERPLAN_API std::filesystem::path defaultPushCacheDir();

/// The file name of a table in a cache directory: "<shape>-<pressure>-<key hex>.cpdb".
CLUTTERPLAN_API std::string pushTableFileName(const PushTableInputs& inputs);
/// The file beside a table that keeps its refined rows: the table's name with ".cpdr".
CLUTTERPLAN_API std::filesystem::path refinedRowsFile(const std::filesystem::path& tableFile);

/// A cheap, copyable handle on one table: the predictor planners hold (one per object × pressure).
class CLUTTERPLAN_API PushPredictor {
 public:
  /// Throws InvalidArgument for a null table.
  explicit PushPredictor(std::shared_ptr<const PushTable> table);

  /// PushTable::predict with the default lookup method.
  PushPrediction predict(const Pose2& X_HO, double distance) const {
    return table_->predict(X_HO, distance);
  }
  /// PushTable::trajectory with the default lookup method.
  std::vector<PushSample> trajectory(const Pose2& X_HO, double distance) const {
    return table_->trajectory(X_HO, distance);
  }
  /// The table it looks up.
  const PushTable& table() const { return *table_; }

 private:
  std::shared_ptr<const PushTable> table_;
};

/// How an entry was obtained.
enum class PushCacheOutcome {
  kMemory,   ///< already held by this database
  kLoaded,   ///< read from a valid file
  kBuilt,    ///< no file: simulated, then written (when the database has a directory and the
             ///< write succeeds; a failed write is in the entry's diagnostic)
  kRebuilt,  ///< the file was unusable (see diagnostic): simulated, then written
  kStopped,  ///< the build's shouldStop fired: no table (nothing is written or held)
};

/// The outcome as a report word: "in memory", "reused", "built", "rebuilt" or "stopped".
CLUTTERPLAN_API const char* toString(PushCacheOutcome outcome);

/// One table as PushDatabase::entry() obtained it.
struct PushCacheEntry {
  std::shared_ptr<const PushTable> table;                ///< null only when outcome is kStopped
  PushCacheOutcome outcome = PushCacheOutcome::kMemory;  ///< how the table was obtained
  std::filesystem::path file;  ///< empty when the database has no directory
  /// Why the file was rebuilt or could not be written, or that the build was stopped; else
  /// empty.
  std::string diagnostic;
  double seconds = 0.0;  ///< wall time of the load or build
};

/// A cache of push tables, built when missing: held in memory, and kept as files in a cache
/// directory if it has one.
class CLUTTERPLAN_API PushDatabase {
 public:
  /// cacheDir empty: tables live in memory only. The directory is created when first written.
  /// Throws InvalidArgument for an invalid grid or fewer than one build thread.
  explicit PushDatabase(std::filesystem::path cacheDir, PushGridSpec grid = {},
                        PushBuildOptions build = {});
  /// Saves the refined rows (saveRefinedRows()); a failure is a warning.
  ~PushDatabase();
  PushDatabase(const PushDatabase&) = delete;
  PushDatabase& operator=(const PushDatabase&) = delete;
  /// Writes, beside each table held, the refined rows its lookups have simulated since it was
  /// loaded or built, with those read then (refinedRowsFile(); atomically, so another process
  /// writing the same file leaves one whole version). A table with nothing new is left alone.
  /// Returns the files written; a file that cannot be written is a warning. Thread-safe.
  int saveRefinedRows();

  /// The table for these inputs: held, loaded, or built (and written). Thread-safe: one lock
  /// covers the whole load or build, so concurrent callers (for this entry or another) wait for
  /// it and a table is never built twice. A bad file is reported once (spdlog warning and the
  /// entry's diagnostic) and rebuilt. A file that cannot be written is a warning.
  PushCacheEntry entry(const PushTableInputs& inputs);
  /// Convenience: inputs from a scene's hand, an object, a pressure and μ with this database's
  /// grid.
  PushCacheEntry entry(const Hand& hand, const Shape& object, PressureDistribution pressure,
                       double friction);
  /// A predictor on the entry for these inputs. Throws InvalidArgument if the build was stopped.
  PushPredictor predictor(const Hand& hand, const Shape& object, PressureDistribution pressure,
                          double friction);

  /// The cache directory; empty for a database in memory only.
  const std::filesystem::path& cacheDir() const { return cacheDir_; }
  /// The grid of every table it builds from a hand, an object, a pressure and μ.
  const PushGridSpec& grid() const { return grid_; }

 private:
  std::filesystem::path cacheDir_;
  PushGridSpec grid_;
  PushBuildOptions build_;
  std::mutex mutex_;
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::shared_ptr<const PushTable>> tables_;
  struct RefinedFile {
    std::filesystem::path file;
    std::size_t savedRows = 0;  // the table's refinedRowsMade() when it was last read or written
  };
  std::map<std::pair<std::uint64_t, std::uint64_t>, RefinedFile> refinedFiles_;
};

/// Every table a scene needs: each object × each listed pressure distribution, with the object's
/// friction. Entries are in scene order (object-major).
struct ScenePushTables {
  /// One object × pressure distribution and its table.
  struct Item {
    std::string object;             ///< the object's name
    PressureDistribution pressure;  ///< the pressure distribution of the table
    PushCacheEntry entry;           ///< the table and how it was obtained
  };
  std::vector<Item> items;  ///< object-major, then the scene's pressure order
};

/// Obtains through `database` the table of every object of `scene` under each of its pressure
/// distributions.
CLUTTERPLAN_API ScenePushTables pushTablesForScene(const Scene& scene, PushDatabase& database);

}  // namespace clutterplan
