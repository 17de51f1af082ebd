// SpatialGrid against the definition of its answer: the ids whose boxes overlap the query box
// (Aabb::overlaps), each once, ascending, whatever the cells, the order of inserts or how far
// apart the boxes are (the window grows and coarsens as they come).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "clutterplan/collision/spatial_grid.hpp"
#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

std::vector<int> bruteForce(const std::vector<std::pair<int, Aabb>>& boxes, const Aabb& query) {
  std::vector<int> out;
  if (!(query.min.x() <= query.max.x() && query.min.y() <= query.max.y())) return out;
  for (const auto& [id, box] : boxes) {
    if (box.overlaps(query)) out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Aabb randomBox(std::mt19937_64& rng, double spread, double largest) {
  std::uniform_real_distribution<double> at(-spread, spread);
  std::uniform_real_distribution<double> size(0.0, largest);
  const Vec2 lo(at(rng), at(rng));
  return Aabb{lo, lo + Vec2(size(rng), size(rng))};
}

TEST(SpatialGrid, FindsWhatABruteForceSearchFinds) {
  std::mt19937_64 rng(7);
  // Scenes (half a metre, cells of 5 cm), far-apart inserts that grow the window, and a spread
  // that makes it coarsen (100 m at 5 cm is 4·10⁶ cells per side).
  for (const double spread : {0.5, 5.0, 100.0}) {
    for (const double cell : {0.01, 0.05, 0.3}) {
      SpatialGrid grid(cell);
      std::vector<std::pair<int, Aabb>> boxes;
      for (int i = 0; i < 400; ++i) {
        const Aabb box = randomBox(rng, spread, i % 50 == 0 ? spread : 0.1);
        const int id = (i * 37) % 401;  // not in insertion order
        grid.insert(id, box);
        boxes.emplace_back(id, box);
        if (i % 20 != 0) continue;
        std::vector<int> found;
        for (int q = 0; q < 50; ++q) {
          const Aabb query = randomBox(rng, 1.2 * spread, q % 10 == 0 ? 2 * spread : 0.3);
          grid.query(query, found);
          ASSERT_EQ(found, bruteForce(boxes, query))
              << "spread " << spread << ", cell " << cell << ", after " << i + 1 << " inserts";
        }
      }
      EXPECT_EQ(grid.size(), boxes.size());
    }
  }
}

TEST(SpatialGrid, BoxesOutOfReachAndOddQueries) {
  SpatialGrid grid(0.05);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  grid.insert(0, Aabb{Vec2(0.0, 0.0), Vec2(0.1, 0.1)});
  grid.insert(1, Aabb{Vec2(-1e9, -1.0), Vec2(1e9, 1.0)});  // beyond reach: kept aside
  grid.insert(2, Aabb{});                                  // empty: overlaps nothing
  grid.insert(3, Aabb{Vec2(0.05, 0.05), Vec2(0.05, 0.05)});  // a point, on a cell corner
  std::vector<int> found{99};
  grid.query(Aabb{Vec2(0.05, 0.05), Vec2(0.2, 0.2)}, found);
  EXPECT_EQ(found, (std::vector<int>{0, 1, 3}));
  grid.query(Aabb{Vec2(-1e12, -1e12), Vec2(1e12, 1e12)}, found);
  EXPECT_EQ(found, (std::vector<int>{0, 1, 3}));
  grid.query(Aabb{Vec2(5e8, 0.5), Vec2(6e8, 0.6)}, found);
  EXPECT_EQ(found, (std::vector<int>{1}));
  grid.query(Aabb{}, found);  // empty
  EXPECT_TRUE(found.empty());
  grid.query(Aabb{Vec2(nan, 0.0), Vec2(1.0, 1.0)}, found);
  EXPECT_TRUE(found.empty());
  grid.query(Aabb{Vec2(0.09, 0.0), Vec2(0.01, 0.1)}, found);  // min above max along x
  EXPECT_TRUE(found.empty());
  EXPECT_EQ(grid.size(), 4u);
  EXPECT_THROW(grid.insert(-1, Aabb{}), InvalidArgument);
  EXPECT_THROW(SpatialGrid{0.0}, InvalidArgument);
  EXPECT_THROW(SpatialGrid{nan}, InvalidArgument);
}

TEST(SpatialGrid, AnIdInsertedTwiceIsFoundOnce) {
  SpatialGrid grid(0.05);
  grid.insert(4, Aabb{Vec2(0.0, 0.0), Vec2(0.2, 0.2)});
  grid.insert(4, Aabb{Vec2(0.1, 0.1), Vec2(0.3, 0.3)});
  std::vector<int> found;
  grid.query(Aabb{Vec2(0.15, 0.15), Vec2(0.16, 0.16)}, found);
  EXPECT_EQ(found, (std::vector<int>{4}));
  grid.query(Aabb{Vec2(0.25, 0.25), Vec2(0.26, 0.26)}, found);
  EXPECT_EQ(found, (std::vector<int>{4}));
}

}  // namespace
}  // namespace clutterplan
