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
  /// Takes the rows of a refined-rows file's bytes: all of them, or none and why not (the file is
  /// not one, is for another table, is truncated or corrupt). Rows already held are kept.
  std::optional<std::string> absorb(std::span<const std::byte> bytes, std::uint64_t keyLow,
                                    std::uint64_t keyHigh) const;
  /// Rows held, made or read.
  std::size_t held() const { return held_.load(std::memory_order_relaxed); }
  /// Rows simulated so far (every level), and the time their simulations took (summed over
  /// threads) [s].
  std::size_t made() const { return made_.load(std::memory_order_relaxed); }
  double seconds() const { return 1e-9 * static_cast<double>(nanoseconds_.load()); }

 private:
  struct Row {
    BuiltRow built;
    std::uint64_t serial;
  };
  std::atomic<Row*>* slots(int level) const;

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
  // Installs a row in its slot unless one is there; returns the row held.
  Row* install(std::atomic<Row*>& slot, std::unique_ptr<Row> row) const;

  mutable std::atomic<std::size_t> made_{0};
  mutable std::atomic<std::size_t> held_{0};
  mutable std::atomic<std::int64_t> nanoseconds_{0};
};

}  // namespace clutterplan::pushdb_detail
