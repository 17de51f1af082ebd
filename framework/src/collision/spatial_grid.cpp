#include "clutterplan/collision/spatial_grid.hpp"

#include <algorithm>
#include <cmath>

#include "clutterplan/core/error.hpp"

namespace clutterplan {

SpatialGrid::SpatialGrid(double cellSize) : cellSize_(cellSize) {
  if (!(cellSize > 0)) throw InvalidArgument("grid cells must have a positive size");
}

void SpatialGrid::insert(int id, const Aabb& box) {
  if (id < 0) throw InvalidArgument("grid ids must be non-negative");
  if (static_cast<std::size_t>(id) >= boxes_.size()) boxes_.resize(static_cast<std::size_t>(id) + 1);
  boxes_[static_cast<std::size_t>(id)] = box;
  ++count_;
  for (auto ix = cell(box.min.x()); ix <= cell(box.max.x()); ++ix) {
    for (auto iy = cell(box.min.y()); iy <= cell(box.max.y()); ++iy) cells_[key(ix, iy)].push_back(id);
  }
}

void SpatialGrid::query(const Aabb& box, std::vector<int>& out) const {
  out.clear();
  for (auto ix = cell(box.min.x()); ix <= cell(box.max.x()); ++ix) {
    for (auto iy = cell(box.min.y()); iy <= cell(box.max.y()); ++iy) {
      auto it = cells_.find(key(ix, iy));
      if (it == cells_.end()) continue;
      for (int id : it->second) {
        if (boxes_[static_cast<std::size_t>(id)].overlaps(box)) out.push_back(id);
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace clutterplan
