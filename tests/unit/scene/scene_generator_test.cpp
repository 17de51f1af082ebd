#include "clutterplan/scene/scene_generator.hpp"

#include <gtest/gtest.h>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

TEST(SceneGenerator, PaperScenesAreValidAndInsideTheArea) {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    SceneGeneratorOptions options;
    options.seed = seed;
    const Scene scene = generateScene(options);
    ASSERT_EQ(scene.objects.size(), 6u);
    EXPECT_TRUE(validateScene(scene).empty()) << "seed " << seed;
    int targets = 0;
    for (const auto& o : scene.objects) {
      targets += o.target ? 1 : 0;
      EXPECT_GE(o.X_WO.x(), 0.0);
      EXPECT_LT(o.X_WO.x(), 0.4);
      EXPECT_GE(o.X_WO.y(), 0.0);
      EXPECT_LT(o.X_WO.y(), 0.5);
      for (const auto& p : scene.objects) {
        if (&p != &o) EXPECT_FALSE(overlaps(o.shape, o.X_WO, p.shape, p.X_WO, 0.0));
      }
    }
    EXPECT_EQ(targets, 1);
  }
}

TEST(SceneGenerator, SameSeedSameSceneOtherSeedOtherScene) {
  SceneGeneratorOptions options;
  options.seed = 42;
  const Scene a = generateScene(options);
  const Scene b = generateScene(options);
  options.seed = 43;
  const Scene c = generateScene(options);
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].name, b.objects[i].name);
    EXPECT_EQ(a.objects[i].X_WO.x(), b.objects[i].X_WO.x());
    EXPECT_EQ(a.objects[i].X_WO.yaw(), b.objects[i].X_WO.yaw());
  }
  EXPECT_NE(a.objects[0].X_WO.x(), c.objects[0].X_WO.x());
}

// The same seed gives the same scene with any compiler: these are the poses every earlier scene,
// benchmark and tutorial was made with. (Clang once drew them in another order: the arguments of
// a call are evaluated in an unspecified order, so each draw is its own statement.)
TEST(SceneGenerator, PosesDoNotDependOnTheCompiler) {
  SceneGeneratorOptions options;
  options.seed = 1;
  const Scene scene = generateScene(options);
  EXPECT_EQ(scene.objects[0].name, "cracker_box_0");
  EXPECT_DOUBLE_EQ(scene.objects[0].X_WO.x(), 0.14035924551316778);
  EXPECT_DOUBLE_EQ(scene.objects[0].X_WO.y(), 0.01051211420836351);
  EXPECT_DOUBLE_EQ(scene.objects[0].X_WO.yawDegrees(), -17.56263461596628);
  DenseShelfOptions shelf;
  shelf.cylinders = 10;
  shelf.seed = 1;
  const Scene dense = generateDenseShelf(shelf);
  EXPECT_DOUBLE_EQ(dense.objects[0].X_WO.x(), 0.10229572927408453);
  EXPECT_DOUBLE_EQ(dense.objects[0].X_WO.y(), 0.46606519728150386);
}

TEST(SceneGenerator, TargetsFitTheGripperAndShelvesHaveWalls) {
  SceneGeneratorOptions options;
  options.shelf = true;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    options.seed = seed;
    const Scene scene = generateScene(options);
    ASSERT_EQ(scene.obstacles.size(), 3u);
    EXPECT_TRUE(validateScene(scene).empty());
    const Shape& target = scene.target().shape;
    // Its narrowest extent leaves room in the 9 cm opening.
    const auto v = target.polygonApproximation(64);
    double minWidth = 1.0;
    for (double angle = 0; angle < kPi; angle += kPi / 90) {
      const Vec2 u(std::cos(angle), std::sin(angle));
      double lo = 1.0, hi = -1.0;
      for (const auto& p : v) {
        lo = std::min(lo, p.dot(u));
        hi = std::max(hi, p.dot(u));
      }
      minWidth = std::min(minWidth, hi - lo);
    }
    EXPECT_LT(minWidth, 0.08);
  }
}

TEST(SceneGenerator, ImpossibleRequestsSayWhy) {
  SceneGeneratorOptions options;
  options.objects = 200;
  options.areaX = options.areaY = 0.1;
  options.maxAttemptsPerObject = 200;
  EXPECT_THROW(generateScene(options), InvalidArgument);
}

TEST(SceneGenerator, UncertaintyIsGivenToEveryObjectWithoutMovingThem) {
  SceneGeneratorOptions options;
  options.seed = 5;
  const Scene certain = generateScene(options);
  options.uncertainty = PoseUncertainty{0.005, 0.005, degToRad(3.0)};
  options.uncertaintySamples = 10;
  const Scene uncertain = generateScene(options);
  ASSERT_EQ(certain.objects.size(), uncertain.objects.size());
  EXPECT_EQ(uncertain.planner.uncertaintySamples, 10);
  for (std::size_t i = 0; i < certain.objects.size(); ++i) {
    EXPECT_FALSE(certain.objects[i].uncertainty);
    ASSERT_TRUE(uncertain.objects[i].uncertainty);
    EXPECT_DOUBLE_EQ(uncertain.objects[i].uncertainty->sigmaYaw, degToRad(3.0));
    EXPECT_EQ(uncertain.objects[i].X_WO.translation(), certain.objects[i].X_WO.translation());
  }
}

}  // namespace
}  // namespace clutterplan
