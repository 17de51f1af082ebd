#pragma once
// A uniform-grid broad phase over axis-aligned boxes: queries return the ids whose boxes may
// overlap the query box, so narrow-phase tests stay proportional to what is nearby.
#include <cstdint>
#include <vector>

#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// Boxes filed under every square cell they cover, so that a query visits only the cells its
/// box covers instead of every box. The cells are one dense array over the boxes inserted so
/// far (grown as they come, coarsened past kMaxCells); the answer of a query does not depend on
/// the cells, only its cost.
class CLUTTERPLAN_API SpatialGrid {
 public:
  /// The most cells the grid keeps; beyond, its cells are made coarser.
  static constexpr std::int64_t kMaxCells = std::int64_t{1} << 16;

  /// Square cells of side `cellSize` [m] (a hint: coarser where the boxes spread over more than
  /// kMaxCells); throws InvalidArgument unless it is positive.
  explicit SpatialGrid(double cellSize = 0.05);

  /// Ids should be small non-negative integers. Boxes with a coordinate beyond 1e4 m, or none
  /// (the empty Aabb{}), are kept aside and tested by every query.
  void insert(int id, const Aabb& box);
  /// Ids whose boxes overlap `box` (Aabb::overlaps; each once, ascending) appended to `out`
  /// after clearing it. A box whose min exceeds its max along an axis finds nothing.
  void query(const Aabb& box, std::vector<int>& out) const;
  /// How many boxes were inserted (one per insert() call).
  std::size_t size() const { return count_; }

 private:
  struct Entry {
    Aabb box;
    int id = 0;
    std::int32_t cellX = 0;  // the lowest cell the box covers, in the window
    std::int32_t cellY = 0;
  };
  struct Range {  // cells [x0, x1] × [y0, y1], absolute
    std::int64_t x0, x1, y0, y1;
  };
  Range rangeOf(const Aabb& box) const;
  void file(const Entry& entry, const Range& r);
  void regrid(const Range& needed);

  double cellSize_;
  std::int64_t originX_ = 0;  // absolute index of the window's first cell
  std::int64_t originY_ = 0;
  std::int64_t width_ = 0;  // cells in the window along x (0: no window yet)
  std::int64_t height_ = 0;
  std::vector<std::vector<Entry>> cells_;  // width_ × height_, row-major in y
  std::vector<Entry> entries_;             // every filed box, in insertion order (for regrids)
  std::vector<Entry> aside_;               // boxes out of the grid's reach
  std::size_t count_ = 0;
};

}  // namespace clutterplan
