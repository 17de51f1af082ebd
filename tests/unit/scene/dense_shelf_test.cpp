// generateDenseShelf: the shelves of `bench --task`, valid and reproducible, the target at the
// back.
#include <gtest/gtest.h>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/scene/scene_generator.hpp"

namespace clutterplan {
namespace {

TEST(DenseShelf, CylindersInsideTheWallsTheTargetAtTheBack) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    DenseShelfOptions options;
    options.cylinders = 25;
    options.seed = seed;
    const Scene scene = generateDenseShelf(options);
    ASSERT_EQ(scene.objects.size(), 25u);
    ASSERT_EQ(scene.obstacles.size(), 3u);
    EXPECT_TRUE(validateScene(scene).empty());
    const SceneObject& target = scene.target();
    EXPECT_GE(target.X_WO.y(), options.depth - options.targetBand - 1e-12);
    for (const auto& o : scene.objects) {
      ASSERT_NE(o.shape.asCircle(), nullptr);
      EXPECT_EQ(o.shape.asCircle()->radius(), 0.03);
      EXPECT_GE(o.X_WO.x(), 0.03 - 1e-12);
      EXPECT_LE(o.X_WO.x(), options.width - 0.03 + 1e-12);
      EXPECT_LE(o.X_WO.y(), options.depth - 0.03 + 1e-12);
    }
    EXPECT_EQ(scene.planner.approachDeg.from, 30.0);
    EXPECT_EQ(scene.planner.approachDeg.to, 150.0);
    EXPECT_EQ(scene.planner.task.maxActions, 8);  // the most the scene format allows
  }
}

// No two cylinders of a shelf overlap, measured from their centres (not through the collision
// library the generator places them with).
TEST(DenseShelf, NoTwoCylindersOverlap) {
  for (int cylinders : {20, 25}) {
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      DenseShelfOptions options;
      options.cylinders = cylinders;
      options.seed = seed;
      const Scene scene = generateDenseShelf(options);
      for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          const double gap =
              (scene.objects[i].X_WO.translation() - scene.objects[j].X_WO.translation()).norm() -
              2 * options.radius;
          ASSERT_GE(gap, -1e-9) << cylinders << " cylinders, seed " << seed << ": "
                                << scene.objects[i].name << " and " << scene.objects[j].name;
        }
      }
    }
  }
}

TEST(DenseShelf, TheSameSeedGivesTheSameShelf) {
  DenseShelfOptions options;
  options.cylinders = 15;
  options.seed = 9;
  const Scene a = generateDenseShelf(options);
  const Scene b = generateDenseShelf(options);
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].X_WO.translation(), b.objects[i].X_WO.translation());
  }
  options.seed = 10;
  EXPECT_NE(generateDenseShelf(options).objects[0].X_WO.translation(),
            a.objects[0].X_WO.translation());
}

TEST(DenseShelf, ImpossibleRequestsAreRefused) {
  DenseShelfOptions options;
  options.cylinders = 0;
  EXPECT_THROW(generateDenseShelf(options), InvalidArgument);
  options.cylinders = 400;  // more than fit
  options.maxAttemptsPerObject = 200;
  EXPECT_THROW(generateDenseShelf(options), InvalidArgument);
}

}  // namespace
}  // namespace clutterplan
