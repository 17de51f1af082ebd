#pragma once
// A uniform-grid broad phase over axis-aligned boxes: queries return the ids whose boxes may
// overlap the query box, so narrow-phase tests stay proportional to what is nearby.
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// Boxes filed under every square cell they cover, so that a query visits only the cells its
/// box covers instead of every box.
class CLUTTERPLAN_API SpatialGrid {
 public:
  /// Square cells of side `cellSize` [m]; throws InvalidArgument unless it is positive.
  explicit SpatialGrid(double cellSize = 0.05);

  /// Ids should be small non-negative integers (they index an array).
  void insert(int id, const Aabb& box);
  /// Ids whose boxes overlap `box` (each once, ascending) appended to `out` after clearing it.
  void query(const Aabb& box, std::vector<int>& out) const;
  /// How many boxes were inserted (one per insert() call).
  std::size_t size() const { return count_; }

 private:
  std::int64_t key(std::int64_t ix, std::int64_t iy) const { return (ix << 32) ^ (iy & 0xffffffff); }
  /// Clamped, so that a coordinate far out (or not a number) never overflows the cast.
  std::int64_t cell(double v) const {
    const double c = std::floor(v / cellSize_);
    if (!(c > -1e15)) return c != c ? 0 : -1'000'000'000'000'000;
    if (!(c < 1e15)) return 1'000'000'000'000'000;
    return static_cast<std::int64_t>(c);
  }

  double cellSize_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
  std::vector<Aabb> boxes_;
  std::size_t count_ = 0;
};

}  // namespace clutterplan
