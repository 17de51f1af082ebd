#include "clutterplan/collision/spatial_grid.hpp"

#include <algorithm>
#include <cmath>

#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

// Boxes beyond this [m] (scenes stay within 10 m) are kept aside rather than gridded, so that a
// far-out box cannot make the window, or the cell indices, overflow.
constexpr double kReach = 1e4;
// Cells are at least this large [m], so that a cell index within kReach fits easily in 64 bits.
constexpr double kSmallestCell = 1e-6;
// Query cells are clamped to this index, well beyond any cell a filed box covers.
constexpr double kCellClamp = 1e15;

bool withinReach(const Aabb& box) {
  return box.min.x() >= -kReach && box.max.x() <= kReach && box.min.y() >= -kReach &&
         box.max.y() <= kReach && box.min.x() <= box.max.x() && box.min.y() <= box.max.y();
}

}  // namespace

SpatialGrid::SpatialGrid(double cellSize) : cellSize_(cellSize) {
  if (!(cellSize > 0)) throw InvalidArgument("grid cells must have a positive size");
  cellSize_ = std::max(cellSize, kSmallestCell);
}

SpatialGrid::Range SpatialGrid::rangeOf(const Aabb& box) const {
  // By the reciprocal: cells need only be the same for every box and query, not exact.
  const double perCell = 1.0 / cellSize_;
  auto cell = [&](double v) {
    const double c = std::clamp(std::floor(v * perCell), -kCellClamp, kCellClamp);
    return static_cast<std::int64_t>(c);
  };
  return {cell(box.min.x()), cell(box.max.x()), cell(box.min.y()), cell(box.max.y())};
}

void SpatialGrid::file(const Entry& entry, const Range& r) {
  Entry e = entry;
  e.cellX = static_cast<std::int32_t>(r.x0 - originX_);
  e.cellY = static_cast<std::int32_t>(r.y0 - originY_);
  for (std::int64_t y = r.y0 - originY_; y <= r.y1 - originY_; ++y) {
    for (std::int64_t x = r.x0 - originX_; x <= r.x1 - originX_; ++x) {
      cells_[static_cast<std::size_t>(y * width_ + x)].push_back(e);
    }
  }
}

void SpatialGrid::regrid(const Range& needed) {
  // The window grows to hold `needed` and every filed box, with room for as much again where it
  // had to grow (so that a run of inserts regrids a logarithmic number of times), and its cells
  // are made coarser until it has at most kMaxCells.
  Aabb all;
  for (const Entry& e : entries_) all.extend(e.box);
  for (;;) {
    Range r = entries_.empty() ? needed : rangeOf(all);
    r = {std::min(r.x0, needed.x0), std::max(r.x1, needed.x1), std::min(r.y0, needed.y0),
         std::max(r.y1, needed.y1)};
    if (width_ > 0) {
      const std::int64_t w = r.x1 - r.x0 + 1;
      const std::int64_t h = r.y1 - r.y0 + 1;
      Range roomy = r;
      if (r.x0 < originX_) roomy.x0 -= w / 2;
      if (r.x1 > originX_ + width_ - 1) roomy.x1 += w / 2;
      if (r.y0 < originY_) roomy.y0 -= h / 2;
      if (r.y1 > originY_ + height_ - 1) roomy.y1 += h / 2;
      if ((roomy.x1 - roomy.x0 + 1) * (roomy.y1 - roomy.y0 + 1) <= kMaxCells) r = roomy;
    }
    if ((r.x1 - r.x0 + 1) * (r.y1 - r.y0 + 1) <= kMaxCells) {
      originX_ = r.x0;
      originY_ = r.y0;
      width_ = r.x1 - r.x0 + 1;
      height_ = r.y1 - r.y0 + 1;
      break;
    }
    // Coarser cells: `needed` is recomputed from its box by the caller's next insert.
    cellSize_ *= 2.0;
    width_ = 0;
    return;
  }
  cells_.assign(static_cast<std::size_t>(width_ * height_), {});
  for (const Entry& e : entries_) file(e, rangeOf(e.box));
}

void SpatialGrid::insert(int id, const Aabb& box) {
  if (id < 0) throw InvalidArgument("grid ids must be non-negative");
  ++count_;
  Entry entry{box, id, 0, 0};
  if (!withinReach(box)) {
    aside_.push_back(entry);
    return;
  }
  for (;;) {
    const Range r = rangeOf(box);
    const bool inside = width_ > 0 && r.x0 >= originX_ && r.x1 < originX_ + width_ &&
                        r.y0 >= originY_ && r.y1 < originY_ + height_;
    if (inside) {
      file(entry, r);
      entries_.push_back(entry);
      return;
    }
    regrid(r);  // either the window now holds r, or the cells are coarser: try again
  }
}

void SpatialGrid::query(const Aabb& box, std::vector<int>& out) const {
  out.clear();
  if (!(box.min.x() <= box.max.x() && box.min.y() <= box.max.y())) return;
  for (const Entry& e : aside_) {
    if (e.box.overlaps(box)) out.push_back(e.id);
  }
  if (width_ > 0) {
    // Cells relative to the window; each box is reported from one cell only, the first the
    // query and the box share (their lowest cells' maximum along each axis).
    const Range q = rangeOf(box);
    const std::int64_t qx0 = q.x0 - originX_;
    const std::int64_t qy0 = q.y0 - originY_;
    const std::int64_t x0 = std::max<std::int64_t>(qx0, 0);
    const std::int64_t x1 = std::min<std::int64_t>(q.x1 - originX_, width_ - 1);
    const std::int64_t y0 = std::max<std::int64_t>(qy0, 0);
    const std::int64_t y1 = std::min<std::int64_t>(q.y1 - originY_, height_ - 1);
    const bool moreCellsThanBoxes =
        x0 <= x1 && y0 <= y1 &&
        (x1 - x0 + 1) * (y1 - y0 + 1) > static_cast<std::int64_t>(entries_.size());
    if (moreCellsThanBoxes) {
      // Every box that overlaps the query shares a cell with it, so testing each box gives the
      // same answer for less.
      for (const Entry& e : entries_) {
        if (e.box.overlaps(box)) out.push_back(e.id);
      }
    } else {
      for (std::int64_t y = y0; y <= y1; ++y) {
        for (std::int64_t x = x0; x <= x1; ++x) {
          for (const Entry& e : cells_[static_cast<std::size_t>(y * width_ + x)]) {
            if (std::max<std::int64_t>(e.cellX, qx0) == x &&
                std::max<std::int64_t>(e.cellY, qy0) == y && e.box.overlaps(box)) {
              out.push_back(e.id);
            }
          }
        }
      }
    }
  }
  if (out.size() > 1) {
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
}

}  // namespace clutterplan
