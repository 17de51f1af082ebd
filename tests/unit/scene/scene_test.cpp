#include "clutterplan/scene/scene.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <random>

#include "clutterplan/collision/collision.hpp"

namespace clutterplan {
namespace {

Scene twoObjects(const Pose2& second) {
  Scene scene;
  scene.name = "t";
  scene.objects.push_back({"a", Box(Vec2(0.1, 0.1)), Pose2(0, 0, 0), true, {}, {}});
  scene.objects.push_back({"b", Circle(0.05), second, false, {}, {}});
  return scene;
}

TEST(ValidateScene, AcceptsSeparatedObjects) {
  EXPECT_TRUE(validateScene(twoObjects(Pose2(0.2, 0, 0))).empty());
}

TEST(ValidateScene, NamesTheOverlappingPair) {
  const auto problems = validateScene(twoObjects(Pose2(0.09, 0, 0)));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].path, "objects[1]");
  EXPECT_EQ(problems[0].message, "footprint overlaps 'a' (penetration 10.0 mm)");
}

// Two cylinders 1.5 mm deep, for which FCL's EPA answers "touching" in this order of the pair.
TEST(ValidateScene, CylindersFclTakesForTouchingOverlap) {
  Scene scene;
  scene.objects.push_back(
      {"a", Circle(0.03), Pose2(0.5229860779498221, 0.30894675687288886, 0), true, {}, {}, {}});
  scene.objects.push_back(
      {"b", Circle(0.03), Pose2(0.532959492010922, 0.25132009436398506, 0), false, {}, {}, {}});
  const auto problems = validateScene(scene);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].message, "footprint overlaps 'a' (penetration 1.5 mm)");
}

TEST(ValidateScene, ObjectInsideObstacle) {
  Scene scene = twoObjects(Pose2(0.5, 0, 0));
  scene.obstacles.push_back({"wall", Box(Vec2(0.02, 1.0)), Pose2(0.05, 0, 0)});  // 1 cm deep
  const auto problems = validateScene(scene);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].path, "objects[0]");
  EXPECT_NE(problems[0].message.find("'wall'"), std::string::npos);
}

TEST(ValidateScene, TargetCountAndDuplicateNames) {
  Scene scene = twoObjects(Pose2(0.5, 0, 0));
  scene.objects[1].target = true;
  scene.objects[1].name = "a";
  const auto problems = validateScene(scene);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].message, "2 objects are targets ('a', 'a'); exactly one may be");
  EXPECT_EQ(problems[1].path, "objects[1].name");
  EXPECT_EQ(problems[1].message, "duplicate name 'a'");
  scene.objects[0].target = scene.objects[1].target = false;
  EXPECT_EQ(validateScene(scene)[0].message,
            "no object is the target: mark exactly one with 'target: true'");
}

TEST(SampleRange, InclusiveValues) {
  EXPECT_EQ((SampleRange{0, 350, 10}.values().size()), 36u);
  const auto offsets = SampleRange{-0.06, 0.06, 0.01}.values();
  ASSERT_EQ(offsets.size(), 13u);
  EXPECT_NEAR(offsets.back(), 0.06, 1e-12);
  EXPECT_EQ((SampleRange{1, 1, 5}.values().size()), 1u);
}

TEST(Hand, Pr2GripperPartsAndFingertips) {
  const Hand hand = Hand::pr2();
  ASSERT_EQ(hand.parts().size(), 3u);
  EXPECT_EQ(hand.parts()[0].name, "palm");
  const auto [left, right] = hand.fingertipLine();
  EXPECT_NEAR(left.x(), 0.05, 1e-15);
  EXPECT_NEAR(left.y(), 0.0525, 1e-15);
  EXPECT_NEAR(right.y(), -0.0525, 1e-15);
  // The left finger's inner face is at y = opening / 2.
  const auto& finger = hand.parts()[1];
  EXPECT_EQ(finger.name, "left_finger");
  EXPECT_NEAR(finger.placed.X_PS.y() - 0.5 * finger.placed.shape.asBox()->size().y(), 0.045, 1e-15);
}

TEST(Pressure, NamesRoundTrip) {
  for (auto p : {PressureDistribution::kUniform, PressureDistribution::kPeriphery,
                 PressureDistribution::kCenter}) {
    EXPECT_EQ(pressureFromString(toString(p)), p);
  }
  EXPECT_FALSE(pressureFromString("centre").has_value());
}

TEST(SimplifyFootprints, PolygonsTooLargeForThePlannerAreEnclosedOnceAndKeptAsGiven) {
  std::vector<Vec2> outline;
  for (int i = 0; i < 400; ++i) {
    outline.emplace_back(0.05 * std::cos(2 * kPi * i / 400), 0.03 * std::sin(2 * kPi * i / 400));
  }
  Scene scene = twoObjects(Pose2(0.3, 0, 0));
  scene.objects.push_back({"oval", ConvexPolygon(outline), Pose2(0.6, 0, 0), false, {}, {}, {}});
  scene.obstacles.push_back({"round_post", ConvexPolygon(outline), Pose2(1.0, 0, 0), std::nullopt});
  const auto done = simplifyFootprints(scene);
  ASSERT_EQ(done.size(), 2u);
  EXPECT_EQ(done[0].path, "objects[2]");
  EXPECT_EQ(done[1].path, "obstacles[0]");
  EXPECT_EQ(done[0].givenVertices, 400u);
  EXPECT_LE(done[0].plannedVertices, 64u);
  EXPECT_LE(done[0].error, 1e-4);
  const SceneObject& oval = scene.objects[2];
  ASSERT_TRUE(oval.givenShape);
  EXPECT_EQ(oval.replayShape().vertices().size(), 400u);
  EXPECT_EQ(oval.shape.vertices().size(), done[0].plannedVertices);
  for (const Vec2& v : outline) EXPECT_TRUE(oval.shape.contains(v, 1e-12));
  // The box and the disc are the planner's already; a second call changes nothing.
  EXPECT_FALSE(scene.objects[0].givenShape);
  EXPECT_FALSE(scene.objects[1].givenShape);
  EXPECT_TRUE(simplifyFootprints(scene).empty());
  EXPECT_EQ(scene.objects[2].shape.vertices().size(), done[0].plannedVertices);
}

}  // namespace
}  // namespace clutterplan

namespace clutterplan {
namespace {

// Every overlapping pair, tested pair by pair: what the broad phase must not miss.
std::size_t bruteForceOverlaps(const Scene& scene) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& a = scene.objects[i];
    for (std::size_t j = 0; j < i; ++j) {
      const auto& b = scene.objects[j];
      count += signedDistance(a.shape, a.X_WO, b.shape, b.X_WO) < -kContactTolerance;
    }
    for (const auto& o : scene.obstacles) {
      count += signedDistance(a.shape, a.X_WO, o.shape, o.X_WO) < -kContactTolerance;
    }
  }
  return count;
}

TEST(ValidateScene, TestsOnlyThePairsWhoseBoxesMeet) {
  // 200 discs on a 5 cm grid with room between them, two walls along the rows: each disc is
  // near its eight neighbours at most, so far fewer than the 19 900 object pairs are tested.
  Scene scene;
  for (int i = 0; i < 200; ++i) {
    scene.objects.push_back({fmt::format("o{}", i),
                             Circle(0.015),
                             Pose2(0.05 * (i % 20), 0.05 * (i / 20), 0.0),
                             i == 0,
                             {},
                             {},
                             {}});
  }
  scene.obstacles.push_back({"low", Box(Vec2(1.0, 0.01)), Pose2(0.475, -0.05, 0.0), std::nullopt});
  scene.obstacles.push_back({"high", Box(Vec2(1.0, 0.01)), Pose2(0.475, 0.5, 0.0), std::nullopt});
  ValidationStats stats;
  EXPECT_TRUE(validateScene(scene, &stats).empty());
  EXPECT_LT(stats.pairTests, 200 * 6);
  EXPECT_GT(stats.pairTests, 0);
}

TEST(ValidateScene, TheBroadPhaseFindsEveryOverlapBruteForceFinds) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> at(0.0, 0.5);
  std::uniform_real_distribution<double> size(0.01, 0.12);
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  for (int trial = 0; trial < 20; ++trial) {
    Scene scene;
    for (int i = 0; i < 40; ++i) {
      Shape shape = i % 2 ? Shape(Circle(0.5 * size(rng))) : Shape(Box(Vec2(size(rng), size(rng))));
      scene.objects.push_back(
          {fmt::format("o{}", i), shape, Pose2(at(rng), at(rng), yaw(rng)), i == 0, {}, {}, {}});
    }
    scene.obstacles.push_back({"wall", Box(Vec2(0.02, 0.6)), Pose2(0.25, 0.25, 0.3), std::nullopt});
    SCOPED_TRACE(trial);
    EXPECT_EQ(validateScene(scene).size(), bruteForceOverlaps(scene));
  }
}

}  // namespace
}  // namespace clutterplan
