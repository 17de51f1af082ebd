#pragma once
// Grid rows between a table's rows, simulated when a lookup first needs them (docs/pushdb.md,
// "Refined rows"). Where the four rows around a query disagree, the query is answered again from
// a grid with halved steps, whose rows between the stored ones are made here by the engine, as
// the build makes the stored ones. A row is a pure function of the table's inputs and its grid
// point, so an answer does not depend on which query made it or on the thread count. Private to
// pushdb.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "clutterplan/pushdb/push_table.hpp"
#include "pushdb/contact_region.hpp"
#include "pushdb/row_simulation.hpp"
#include "pushdb/table_format.hpp"

namespace clutterplan::pushdb_detail {

/// The rows of the finer levels of one table's grid, made on first use and kept with the table.
/// Level L has steps yStep / 2^L and yawStep / 2^L; its points of even (j, k) are those of level
/// L − 1. Thread-safe; memory is bounded by the finest level's grid (4^L times the table's rows).
class RefinedRows {
 public:
  /// The deepest level made (the grid's steps halved this many times).
  static constexpr int kMaxLevel = PushTable::kMaxRefinement;

  RefinedRows(const PushTableInputs& inputs, const ContactRegion& region, int yCount, int yawCount,
              double yMin, double yStep, double yawStep);
  ~RefinedRows();
  RefinedRows(const RefinedRows&) = delete;
  RefinedRows& operator=(const RefinedRows&) = delete;

  /// Row (j, k) of level 1 ≤ level ≤ kMaxLevel, with j in [0, (yCount − 1)·2^level] and k in
  /// [0, yawCount·2^level), at least one of them odd. Simulated on the first call.
  RowData at(int level, int j, int k) const;
  /// Every row held (made or read), as the bytes of a refined-rows file for the table with this
  /// key (docs/pushdb.md, "Refined rows"). Safe while other threads make rows.
  std::string serialize(std::uint64_t keyLow, std::uint64_t keyHigh) const;
  /// Takes the rows of a refined-rows file's bytes (`size` of them, kept while the rows are
  /// held): all of them, or none and why not (the file is not one, is for another table, is
  /// truncated or corrupt, a record's place or sizes do not fit). A row's samples are decoded
  /// the first time at() needs it; one that does not decode is simulated instead, with one
  /// warning naming `source`. Rows already held are kept. Not concurrent with at() or
  /// serialize() (a table takes its file when it is loaded).
  std::optional<std::string> absorb(std::shared_ptr<const std::byte[]> file, std::size_t size,
                                    std::uint64_t keyLow, std::uint64_t keyHigh,
                                    std::string source) const;
  /// Rows held, made or read.
  std::size_t held() const { return held_.load(std::memory_order_relaxed); }
  /// Rows simulated so far (every level), and the time their simulations took (summed over
  /// threads) [s].
  std::size_t made() const { return made_.load(std::memory_order_relaxed); }
  double seconds() const { return 1e-9 * static_cast<double>(nanoseconds_.load()); }

 private:
  struct Row {
    BuiltRow built;  // a row read from a file: its record only (the rest stays in the file)
    std::uint64_t serial;
    const std::byte* fileRecord = nullptr;  // its record in a file absorb() took, if read
    const BlockRecord* fileBlocks = nullptr;
    const std::uint8_t* fileStream = nullptr;
  };
  std::atomic<Row*>* slots(int level) const;
  // The record of row `index` of `level` in a file taken by absorb(), or null.
  const std::byte* storedRow(int level, std::size_t index) const {
    const auto& stored = stored_[static_cast<std::size_t>(level)];
    return stored.empty() ? nullptr : stored[index];
  }
  // The bytes of a file's record without its padding.
  static std::size_t storedSize(const std::byte* record);
  // The row of a file's record, or null if its samples do not decode.
  std::unique_ptr<Row> rowFromFile(const std::byte* record) const;

  const PushTableInputs& inputs_;
  const ContactRegion& region_;
  int yCount_;
  int yawCount_;
  double yMin_;
  double yStep_;
  double yawStep_;
  double c_;  // the limit surface's radius
  std::optional<GraspRegion> grasp_;
  mutable std::array<std::atomic<std::atomic<Row*>*>, kMaxLevel + 1> levels_{};
  // Installs a row in its slot unless one is there; returns the row held. `count`: a row not
  // counted as held yet (not read from a file).
  Row* install(std::atomic<Row*>& slot, std::unique_ptr<Row> row, bool count) const;
  // Per level: the records of the files absorb() took, per row (empty until one is), and the
  // files' bytes they point into.
  mutable std::array<std::vector<const std::byte*>, kMaxLevel + 1> stored_{};
  mutable std::vector<std::shared_ptr<const std::byte[]>> files_;
  mutable std::string source_;  // the last file taken, for the warning below
  mutable std::atomic<bool> warnedBadRow_{false};

  mutable std::atomic<std::size_t> made_{0};
  mutable std::atomic<std::size_t> held_{0};
  mutable std::atomic<std::int64_t> nanoseconds_{0};
};

}  // namespace clutterplan::pushdb_detail
