#include "clutterplan/scene/scene_generator.hpp"

#include <fmt/format.h>

#include <random>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

// Uniform in [0, 1) from the top 53 bits: unlike std::uniform_real_distribution, the same on
// every standard library.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

constexpr double kWallThickness = 0.02;

// Walls on the left, right and back of the area [0, x] × [0, y].
void addShelfWalls(Scene& scene, double x, double y) {
  const double t = kWallThickness;
  scene.obstacles.push_back(
      {"left_wall", Box(Vec2(t, y + t)), Pose2(-0.5 * t, 0.5 * (y + t), 0.0), std::nullopt});
  scene.obstacles.push_back(
      {"right_wall", Box(Vec2(t, y + t)), Pose2(x + 0.5 * t, 0.5 * (y + t), 0.0), std::nullopt});
  scene.obstacles.push_back(
      {"back_wall", Box(Vec2(x + 2 * t, t)), Pose2(0.5 * x, y + 0.5 * t, 0.0), std::nullopt});
  scene.planner.approachDeg = {30.0, 150.0, 10.0};  // reach in through the open front
}

bool freeOf(const Scene& scene, const Shape& shape, const Pose2& X_WO) {
  for (const auto& other : scene.objects) {
    if (overlaps(shape, X_WO, other.shape, other.X_WO, 0.0)) return false;
  }
  for (const auto& wall : scene.obstacles) {
    if (overlaps(shape, X_WO, wall.shape, wall.X_WO, 0.0)) return false;
  }
  return true;
}

}  // namespace

const std::vector<CatalogObject>& householdCatalog() {
  static const std::vector<CatalogObject> catalog = {
      {"juice_box", Box(Vec2(0.06, 0.09)), true},
      {"milk_carton", Box(Vec2(0.07, 0.07)), true},
      {"cracker_box", Box(Vec2(0.06, 0.16)), false},  // 16 cm long: see docs/scene-generator.md
      {"cereal_box", Box(Vec2(0.19, 0.07)), false},
      {"soda_can", Circle(0.033), true},
      {"soup_can", Circle(0.034), true},
      {"water_bottle", Circle(0.035), true},
      {"coffee_mug", Circle(0.042), false},
      {"spice_jar", Circle(0.025), true},
      {"cheese_wedge", ConvexPolygon({{0.045, -0.015}, {0.0, 0.03}, {-0.045, -0.015}}), true},
  };
  return catalog;
}

Scene generateScene(const SceneGeneratorOptions& options) {
  if (options.objects < 1) throw InvalidArgument("a scene needs at least one object");
  if (!(options.areaX > 0 && options.areaY > 0)) {
    throw InvalidArgument(
        fmt::format("the area must be positive, got {} x {}", options.areaX, options.areaY));
  }
  std::mt19937_64 rng(options.seed);
  const auto& catalog = householdCatalog();
  Scene scene;
  scene.name = fmt::format("random_{}_objects_seed_{}{}", options.objects, options.seed,
                           options.shelf ? "_shelf" : "");
  scene.planner.seed = options.seed;
  if (options.shelf) addShelfWalls(scene, options.areaX, options.areaY);
  std::vector<std::size_t> targetKinds;
  for (std::size_t k = 0; k < catalog.size(); ++k) {
    if (catalog[k].canBeTarget) targetKinds.push_back(k);
  }
  const int targetSlot = static_cast<int>(rng() % static_cast<std::uint64_t>(options.objects));
  for (int i = 0; i < options.objects; ++i) {
    const bool target = i == targetSlot;
    const std::size_t kind =
        target ? targetKinds[rng() % targetKinds.size()] : rng() % catalog.size();
    const Shape& shape = catalog[kind].shape;
    bool placed = false;
    for (int attempt = 0; attempt < options.maxAttemptsPerObject && !placed; ++attempt) {
      // Drawn one statement at a time: the order of a call's arguments is unspecified (GCC
      // evaluates them last first, clang first first), and scenes must not depend on the
      // compiler. This is the order GCC used, so earlier scenes stay the same.
      const double yaw = (2.0 * unit(rng) - 1.0) * kPi;
      const double y = unit(rng) * options.areaY;
      const double x = unit(rng) * options.areaX;
      const Pose2 X_WO(x, y, yaw);
      if (!freeOf(scene, shape, X_WO)) continue;
      scene.objects.push_back(
          {fmt::format("{}_{}", catalog[kind].name, i), shape, X_WO, target, {}, {}, {}});
      placed = true;
    }
    if (!placed) {
      throw InvalidArgument(
          fmt::format("could not place object {} of {} without overlap in {} "
                      "attempts; use a larger area or fewer objects",
                      i + 1, options.objects, options.maxAttemptsPerObject));
    }
  }
  if (options.uncertainty) {
    for (auto& object : scene.objects) object.uncertainty = options.uncertainty;
    scene.planner.uncertaintySamples = options.uncertaintySamples;
  }
  return scene;
}

Scene generateDenseShelf(const DenseShelfOptions& options) {
  if (options.cylinders < 1) throw InvalidArgument("a shelf needs at least one cylinder");
  const double r = options.radius;
  if (!(r > 0 && options.width > 2 * r && options.depth > 2 * r && options.targetBand > 0)) {
    throw InvalidArgument(fmt::format("a {} x {} m shelf cannot hold cylinders of radius {} m",
                                      options.width, options.depth, r));
  }
  std::mt19937_64 rng(options.seed);
  Scene scene;
  scene.name = fmt::format("dense_shelf_{}_cylinders_seed_{}", options.cylinders, options.seed);
  scene.planner.seed = options.seed;
  scene.planner.task.maxActions = options.maxActions;
  addShelfWalls(scene, options.width, options.depth);
  const Shape cylinder = Circle(r);
  for (int i = 0; i < options.cylinders; ++i) {
    const bool target = i == 0;
    // The target's centre in the back band, the others anywhere, every footprint inside.
    const double yLow = target ? std::max(r, options.depth - options.targetBand) : r;
    bool placed = false;
    for (int attempt = 0; attempt < options.maxAttemptsPerObject && !placed; ++attempt) {
      const double y = yLow + unit(rng) * (options.depth - r - yLow);  // y first, as above
      const double x = r + unit(rng) * (options.width - 2 * r);
      const Pose2 X_WO(x, y, 0.0);
      if (!freeOf(scene, cylinder, X_WO)) continue;
      scene.objects.push_back({target ? std::string("target") : fmt::format("cylinder_{}", i),
                               cylinder,
                               X_WO,
                               target,
                               {},
                               {},
                               {}});
      placed = true;
    }
    if (!placed) {
      throw InvalidArgument(
          fmt::format("could not place cylinder {} of {} without overlap in {} "
                      "attempts",
                      i + 1, options.cylinders, options.maxAttemptsPerObject));
    }
  }
  return scene;
}

}  // namespace clutterplan
