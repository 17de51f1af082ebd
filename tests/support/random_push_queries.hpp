#pragma once
// Random lookups on the paper's grid, shared by the property tests of the push database: the
// tables (from the test cache), the shapes they cover, and start poses drawn ahead of the hand.
#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "clutterplan/pushdb/push_database.hpp"

namespace clutterplan::testing {

/// The paper's grid for `shape` on the PR2 hand, μ = 0.6, built once into the test cache.
inline std::shared_ptr<const PushTable> paperTable(const Shape& shape,
                                                   PressureDistribution pressure) {
  static PushDatabase database(defaultPushCacheDir(), PushGridSpec{}, PushBuildOptions{2, {}, {}});
  return database.entry(Hand::pr2(), shape, pressure, 0.6).table;
}

/// A box the size of the paper's juice, a can and a hexagon.
inline std::vector<Shape> propertyShapes() {
  std::vector<Vec2> hexagon;
  for (int i = 0; i < 6; ++i) {
    hexagon.emplace_back(0.035 * std::cos(i * kPi / 3), 0.035 * std::sin(i * kPi / 3));
  }
  return {Box(Vec2(0.06, 0.088)), Circle(0.033), ConvexPolygon(hexagon)};
}

/// Start poses up to 5 cm ahead of first contact, anywhere across the hand, at any yaw, and push
/// distances in [minDistance, maxDistance]; seeded, so every run draws the same.
class RandomPushQueries {
 public:
  RandomPushQueries(std::shared_ptr<const PushTable> table, std::uint64_t seed, double minDistance,
                    double maxDistance)
      : table_(std::move(table)), rng_(seed), distanceOf_(minDistance, maxDistance) {}

  struct Query {
    Pose2 X_HO;
    double distance;
  };
  /// The next draw, or nullopt where the hand never touches the drawn (y, yaw).
  std::optional<Query> next() {
    const double y = yOf_(rng_);
    const double yaw = yawOf_(rng_);
    const auto contact = table_->contactX(y, yaw);
    const double offset = ahead_(rng_);
    const double distance = distanceOf_(rng_);
    if (!contact) return std::nullopt;
    return Query{Pose2(*contact + offset, y, yaw), distance};
  }

 private:
  std::shared_ptr<const PushTable> table_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> yOf_{-0.09, 0.09};
  std::uniform_real_distribution<double> yawOf_{-kPi, kPi};
  std::uniform_real_distribution<double> ahead_{0.0, 0.05};
  std::uniform_real_distribution<double> distanceOf_;
};

}  // namespace clutterplan::testing
