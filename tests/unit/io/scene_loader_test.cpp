#include "clutterplan/io/scene_loader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <random>

#include "clutterplan/io/scene_writer.hpp"

namespace clutterplan {
namespace {

using ::testing::ElementsAre;

// Every diagnostic of loading `yaml` as the file "s.yaml", formatted.
std::vector<std::string> messages(const std::string& yaml) {
  const auto result = loadSceneString(yaml, "s.yaml");
  std::vector<std::string> out;
  for (const auto& d : result.diagnostics.items()) out.push_back(d.format());
  return out;
}

// A valid scene; tests append or replace lines to make one mistake each.
const char* const kValid = R"(name: t
objects:
  - name: box
    shape: {type: box, size: [0.06, 0.09]}
    pose: [0.20, 0.25, 0]
    target: true
  - name: can
    shape: {type: circle, radius: 0.033}
    pose: [0.10, 0.20, 0]
)";

TEST(SceneLoader, LoadsTheIssueExample) {
  const auto result = loadSceneString(R"(name: shelf
hand: pr2
physics:
  hand_object_friction: 0.6
  pressure: [center, periphery]
objects:
  - name: juice
    shape: {type: box, size: [0.06, 0.09]}
    pose: [0.20, 0.25, 0]
    target: true
  - name: can
    shape: {type: circle, radius: 0.033}
    pose: [0.12, 0.20, 0]
    uncertainty: [0.01, 0.01, 5.7]
    friction: 0.5
  - name: cup
    shape: {type: polygon, points: [[0.03, 0], [0, 0.03], [-0.03, 0], [0, -0.03]]}
    pose: [0.30, 0.22, 45]
obstacles:
  - name: left_wall
    shape: {type: box, size: [0.02, 0.50]}
    pose: [0.0, 0.25, 0]
planner:
  approach_deg: {from: 0, to: 350, step: 10}
  lateral_offset: {from: -0.06, to: 0.06, step: 0.01}
  uncertainty_samples: 10
  seed: 1
)",
                                      "shelf.yaml");
  ASSERT_TRUE(result.scene.has_value()) << result.diagnostics.format();
  const Scene& scene = *result.scene;
  EXPECT_EQ(scene.name, "shelf");
  EXPECT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.target().name, "juice");
  EXPECT_NEAR(scene.objects[2].X_WO.yaw(), kPi / 4, 1e-15);
  ASSERT_TRUE(scene.objects[1].uncertainty.has_value());
  EXPECT_NEAR(scene.objects[1].uncertainty->sigmaYaw, degToRad(5.7), 1e-15);
  EXPECT_DOUBLE_EQ(scene.frictionFor(scene.objects[1]), 0.5);
  EXPECT_DOUBLE_EQ(scene.frictionFor(scene.objects[0]), 0.6);
  EXPECT_EQ(scene.obstacles[0].name, "left_wall");
  EXPECT_EQ(scene.physics.pressure.size(), 2u);
  EXPECT_EQ(scene.hand.presetName(), "pr2");
  EXPECT_TRUE(result.diagnostics.items().empty());
}

TEST(SceneLoader, ThreeMistakesGiveThreeLocatedErrors) {
  EXPECT_THAT(messages(R"(name: t
objects:
  - name: box
    shape: {type: box, size: [0.06, -0.09]}
    pose: [0.20, 0.25]
    target: true
    colour: red
)"),
              ElementsAre("s.yaml:4:37: error: objects[0].shape.size[1]: must be from 0.001 to 1, "
                          "got -0.09 (scene lengths are in metres)",
                          "s.yaml:5:11: error: objects[0].pose: expected 3 numbers, got 2",
                          "s.yaml:7:5: error: objects[0].colour: unknown key 'colour' (allowed "
                          "here: friction, name, pose, shape, target, uncertainty)"));
}

TEST(SceneLoader, UnknownTopLevelKey) {
  EXPECT_THAT(messages(std::string(kValid) + "planer: {}\n"),
              ElementsAre("s.yaml:10:1: error: planer: unknown key 'planer' (did you mean "
                          "'planner'? allowed here: hand, name, objects, obstacles, physics, "
                          "planner, support)"));
}

TEST(SceneLoader, AnUnknownShapeTypeIsOneErrorWithAHint) {
  std::string yaml = kValid;
  yaml.replace(yaml.find("{type: circle, radius: 0.033}"), 29, "{type: cylinder, radius: 0.033}");
  EXPECT_THAT(messages(yaml),
              ElementsAre("s.yaml:8:19: error: objects[1].shape.type: unknown shape type "
                          "'cylinder' (expected box, circle or polygon; a footprint that is round "
                          "is a circle: {type: circle, radius: R})"));
  yaml.replace(yaml.find("cylinder"), 8, "cirle");
  EXPECT_THAT(messages(yaml), ElementsAre(::testing::HasSubstr("did you mean 'circle'?")));
}

TEST(SceneLoader, ATabInTheIndentationIsNamedWhereItIs) {
  std::string yaml = kValid;
  yaml.replace(yaml.find("    pose: [0.10"), 4, "\t");
  EXPECT_THAT(messages(yaml),
              ElementsAre(::testing::StartsWith("s.yaml:9:1: error: a tab in the indentation: "
                                                "YAML indents with spaces only")));
}

TEST(SceneLoader, UncertaintyWithoutSamplesIsAWarningWhereItIsWritten) {
  std::string yaml = kValid;
  yaml += "    uncertainty: [0.01, 0.01, 5]\n";
  const auto result = loadSceneString(yaml, "s.yaml");
  ASSERT_TRUE(result.scene.has_value());
  EXPECT_THAT(messages(yaml), ElementsAre(::testing::StartsWith(
                                  "s.yaml:10:18: warning: objects[1].uncertainty: ignored: "
                                  "planner.uncertainty_samples is 0 (the default)")));
  EXPECT_THAT(messages(yaml + "planner: {uncertainty_samples: 4}\n"), ::testing::IsEmpty());
}

TEST(SceneLoader, TheScenePartOfAFileThatExtendsOneLoadsAndNamesItsSection) {
  for (const char* section : {"push", "plan", "task_plan"}) {
    const auto result =
        loadSceneString(std::string(kValid) + section + ": {anything: [1, 2]}\n", "s.yaml");
    EXPECT_TRUE(result.scene.has_value()) << section << "\n" << result.diagnostics.format();
    EXPECT_EQ(result.section, section);
  }
  EXPECT_EQ(loadSceneString(kValid, "s.yaml").section, "");
}

TEST(SceneLoader, DuplicateKey) {
  EXPECT_THAT(messages(std::string(kValid) + "name: again\n"),
              ElementsAre("s.yaml:10:1: error: name: duplicate key 'name' (first given at line 1)"));
}

TEST(SceneLoader, MissingRequiredKeysAreReportedAtTheirMapping) {
  EXPECT_THAT(messages(R"(objects:
  - name: box
    target: true
)"),
              ElementsAre("s.yaml:2:5: error: objects[0].shape: missing required key 'shape' "
                          "({type: box|circle|polygon, ...})",
                          "s.yaml:2:5: error: objects[0].pose: missing required key 'pose' ([x, "
                          "y, yaw_deg] in the world frame)"));
  EXPECT_THAT(messages("name: t\n"),
              ElementsAre("s.yaml:1:1: error: objects: missing required key 'objects' (a list of "
                          "movable objects, one of them the target)"));
}

TEST(SceneLoader, WrongTypes) {
  EXPECT_THAT(messages(R"(objects:
  - name: box
    shape: {type: box, size: 0.06}
    pose: {x: 1}
    target: yes
planner: {seed: 1.5, uncertainty_samples: "3"}
)"),
              ElementsAre("s.yaml:3:30: error: objects[0].shape.size: expected a list of 2 "
                          "numbers, got '0.06'",
                          "s.yaml:4:11: error: objects[0].pose: expected a list of 3 numbers, got "
                          "a mapping",
                          "s.yaml:5:13: error: objects[0].target: expected true or false, got 'yes'",
                          "s.yaml:6:17: error: planner.seed: expected an integer, got '1.5'",
                          "s.yaml:6:43: error: planner.uncertainty_samples: expected an integer, "
                          "got the string \"3\""));
}

TEST(SceneLoader, NonFiniteAndAmbiguousNumbers) {
  EXPECT_THAT(messages(R"(objects:
  - name: box
    shape: {type: circle, radius: .nan}
    pose: [.inf, 012, "0"]
    target: true
)"),
              ElementsAre("s.yaml:3:35: error: objects[0].shape.radius: expected a finite number, "
                          "got '.nan'",
                          "s.yaml:4:12: error: objects[0].pose[0]: expected a finite number, got "
                          "'.inf'",
                          "s.yaml:4:18: error: objects[0].pose[1]: '012' has a leading zero, which "
                          "YAML 1.1 reads as octal; write it without the zero",
                          "s.yaml:4:23: error: objects[0].pose[2]: expected a number, got the "
                          "string \"0\""));
}

TEST(SceneLoader, NonPositiveSizes) {
  EXPECT_THAT(
      messages(R"(objects:
  - {name: a, shape: {type: box, size: [0, 0.1]}, pose: [0, 0, 0], target: true}
  - {name: b, shape: {type: circle, radius: -1}, pose: [1, 0, 0]}
hand: {type: gripper, opening: 0}
)"),
      ElementsAre("s.yaml:2:41: error: objects[0].shape.size[0]: must be from 0.001 to 1, "
                  "got 0 (scene lengths are in metres)",
                  "s.yaml:3:45: error: objects[1].shape.radius: must be from 0.0005 to 0.5, "
                  "got -1 (scene lengths are in metres)",
                  "s.yaml:4:32: error: hand.opening: must be greater than 0 and at most "
                  "0.5, got 0 (scene lengths are in metres)"));
}

TEST(SceneLoader, BadPolygons) {
  EXPECT_THAT(
      messages(R"(objects:
  - {name: a, shape: {type: polygon, points: [[0, 0], [0, 1], [1, 0]]}, pose: [0, 0, 0], target: true}
  - {name: b, shape: {type: polygon, points: [[0, 0], [1, 0], [0.2, 0.2], [0, 1]]}, pose: [3, 0, 0]}
)"),
      ElementsAre("s.yaml:2:46: error: objects[0].shape.points: vertices are clockwise; list them "
                  "counter-clockwise",
                  "s.yaml:3:46: error: objects[1].shape.points: not convex: the boundary turns "
                  "clockwise at vertex 2; footprints must be convex: give the outline's convex "
                  "hull instead (3 of these 4 vertices, counter-clockwise)"));
}

// `n` vertices of an ellipse with semi-axes a and b, counter-clockwise, as YAML.
std::string ellipsePoints(int n, double a, double b) {
  std::string points;
  for (int i = 0; i < n; ++i) {
    points += fmt::format("{}[{:.9f}, {:.9f}]", i ? ", " : "", a * std::cos(2 * kPi * i / n),
                          b * std::sin(2 * kPi * i / n));
  }
  return "[" + points + "]";
}

std::string polygonScene(const std::string& points) {
  return "objects:\n  - {name: a, shape: {type: polygon, points: " + points +
         "}, pose: [0, 0, 0], target: true}\n";
}

TEST(SceneLoader, PolygonsHaveAtMost1024Vertices) {
  const auto out = messages(polygonScene(ellipsePoints(1025, 0.05, 0.05)));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0],
            "s.yaml:2:46: error: objects[0].shape.points: a polygon may have at most 1024 "
            "vertices, got 1025");
}

TEST(SceneLoader, ConcaveOutlinesAreToldToUseTheirHull) {
  // An L of six vertices: its hull has five.
  const auto out = messages(
      polygonScene("[[0, 0], [0.06, 0], [0.06, 0.02], [0.02, 0.02], [0.02, 0.06], [0, 0.06]]"));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0],
            "s.yaml:2:46: error: objects[0].shape.points: not convex: the boundary turns "
            "clockwise at vertex 3; footprints must be convex: give the outline's convex hull "
            "instead (5 of these 6 vertices, counter-clockwise)");
}

TEST(SceneLoader, OutlinesThePlannerHoldsAreKeptAsGiven) {
  // The 61-vertex ellipse of a published pushing dataset (semi-axes 52.5 and 65 mm).
  const auto result = loadSceneString(polygonScene(ellipsePoints(61, 0.0525, 0.065)), "s.yaml");
  ASSERT_TRUE(result.scene) << result.diagnostics.format();
  EXPECT_TRUE(result.diagnostics.items().empty()) << result.diagnostics.format();
  EXPECT_EQ(result.scene->objects[0].shape.vertices().size(), 61u);
  EXPECT_FALSE(result.scene->objects[0].givenShape);
}

TEST(SceneLoader, LargerOutlinesArePlannedEnclosedWithinATenthOfAMillimetre) {
  const auto result = loadSceneString(polygonScene(ellipsePoints(1024, 0.0525, 0.065)), "s.yaml");
  ASSERT_TRUE(result.scene) << result.diagnostics.format();
  EXPECT_TRUE(result.diagnostics.items().empty()) << result.diagnostics.format();
  const SceneObject& object = result.scene->objects[0];
  ASSERT_TRUE(object.givenShape);
  EXPECT_EQ(object.givenShape->vertices().size(), 1024u);
  EXPECT_LE(object.shape.vertices().size(), 64u);
  for (const Vec2& v : object.givenShape->vertices()) EXPECT_TRUE(object.shape.contains(v, 1e-12));
  // Written back as given; loaded again, planned the same.
  const auto again = loadSceneString(sceneToYaml(*result.scene), "again.yaml");
  ASSERT_TRUE(again.scene) << again.diagnostics.format();
  EXPECT_EQ(again.scene->objects[0].givenShape->vertices(), object.givenShape->vertices());
  EXPECT_EQ(again.scene->objects[0].shape.vertices(), object.shape.vertices());
}

TEST(SceneLoader, APusherPolygonIsPlannedAsGivenSoHoldsAtMost64Vertices) {
  const auto out = messages(
      "hand: {type: pusher, shape: {type: polygon, points: " + ellipsePoints(65, 0.01, 0.01) +
      "}}\n" + polygonScene(ellipsePoints(4, 0.03, 0.03)));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0],
            "s.yaml:1:29: error: hand.shape: a pusher polygon may have at most 64 vertices, "
            "got 65");
}

TEST(SceneLoader, AnOutlineTooRoundForTheBudgetIsPlannedWithAWarning) {
  // A 0.4 m round tray of 1024 vertices: 64 cannot enclose it within 0.1 mm.
  const auto result = loadSceneString(polygonScene(ellipsePoints(1024, 0.2, 0.2)), "s.yaml");
  ASSERT_TRUE(result.scene) << result.diagnostics.format();
  ASSERT_EQ(result.diagnostics.items().size(), 1u);
  EXPECT_EQ(result.diagnostics.items()[0].format(),
            "s.yaml:2:22: warning: objects[0].shape: the planner takes at most 64 vertices: this "
            "polygon of 1024 is planned as one of 64 that reaches 0.24 mm outside it, more than "
            "the 0.1 mm aimed at (the planner is that much more cautious; Box2D replays the "
            "polygon as given)");
}

TEST(SceneLoader, TargetCount) {
  EXPECT_THAT(messages(R"(objects:
  - {name: a, shape: {type: circle, radius: 0.1}, pose: [0, 0, 0]}
)"),
              ElementsAre("s.yaml:2:3: error: objects: no object is the target: mark exactly one "
                          "with 'target: true'"));
  EXPECT_THAT(messages(R"(objects:
  - {name: a, shape: {type: circle, radius: 0.1}, pose: [0, 0, 0], target: true}
  - {name: b, shape: {type: circle, radius: 0.1}, pose: [1, 0, 0], target: true}
)"),
              ElementsAre("s.yaml:2:3: error: objects: 2 objects are targets ('a', 'b'); exactly "
                          "one may be"));
}

TEST(SceneLoader, DuplicateNamesAndOverlaps) {
  EXPECT_THAT(messages(R"(objects:
  - {name: a, shape: {type: circle, radius: 0.1}, pose: [0, 0, 0], target: true}
  - {name: a, shape: {type: circle, radius: 0.1}, pose: [0.15, 0, 0]}
obstacles:
  - {name: wall, shape: {type: box, size: [0.1, 1]}, pose: [-0.1, 0, 0]}
)"),
              ElementsAre("s.yaml:2:5: error: objects[0]: footprint overlaps 'wall' (penetration "
                          "50.0 mm)",
                          "s.yaml:3:5: error: objects[1]: footprint overlaps 'a' (penetration "
                          "50.0 mm)",
                          "s.yaml:3:12: error: objects[1].name: duplicate name 'a'"));
}

TEST(SceneLoader, YamlSyntaxError) {
  const auto out = messages("objects: [\n  - a\n");
  ASSERT_EQ(out.size(), 1u);
  EXPECT_THAT(out[0], ::testing::StartsWith("s.yaml:"));
  EXPECT_THAT(out[0], ::testing::HasSubstr("error: YAML syntax error"));
}

TEST(SceneLoader, TopLevelMustBeAMapping) {
  EXPECT_THAT(messages("- 1\n- 2\n"),
              ElementsAre("s.yaml:1:1: error: expected a mapping, got a list of 2"));
  EXPECT_THAT(messages("~\n"), ElementsAre("s.yaml:1:1: error: expected a mapping, got nothing"));
}

TEST(SceneLoader, PressureListErrors) {
  EXPECT_THAT(messages(std::string(kValid) + "physics: {pressure: [center, centre, center]}\n"),
              ElementsAre("s.yaml:10:30: error: physics.pressure[1]: unknown pressure "
                          "distribution 'centre' (expected uniform, periphery or center)",
                          "s.yaml:10:38: error: physics.pressure[2]: 'center' is listed twice"));
}

TEST(SceneLoader, RangeErrors) {
  EXPECT_THAT(messages(std::string(kValid) +
                       "planner: {approach_deg: {from: 10, to: 0, step: 10}, lateral_offset: "
                       "{from: 0, to: 1, step: 0}}\n"),
              ElementsAre("s.yaml:10:25: error: planner.approach_deg: 'to' (0) must not be less "
                          "than 'from' (10)",
                          "s.yaml:10:93: error: planner.lateral_offset.step: must be greater than "
                          "0, got 0"));
}

TEST(SceneLoader, PolygonCentroidFarFromOriginWarnsButLoads) {
  const auto result = loadSceneString(R"(objects:
  - {name: a, shape: {type: polygon, points: [[0, 0], [0.1, 0], [0, 0.1]]}, pose: [0, 0, 0], target: true}
)",
                                      "s.yaml");
  ASSERT_TRUE(result.scene.has_value());
  ASSERT_EQ(result.diagnostics.items().size(), 1u);
  EXPECT_EQ(result.diagnostics.items()[0].severity, Severity::kWarning);
  EXPECT_THAT(result.diagnostics.items()[0].format(),
              ::testing::StartsWith("s.yaml:2:46: warning: objects[0].shape.points: area centroid"));
}

TEST(SceneLoader, CustomHands) {
  auto gripper = loadSceneString(std::string(kValid) +
                                     "hand: {type: gripper, opening: 0.08, finger_length: 0.06}\n",
                                 "s.yaml");
  ASSERT_TRUE(gripper.scene) << gripper.diagnostics.format();
  EXPECT_DOUBLE_EQ(gripper.scene->hand.gripper()->opening, 0.08);
  EXPECT_DOUBLE_EQ(gripper.scene->hand.gripper()->fingerWidth, 0.015);  // from pr2
  auto pusher = loadSceneString(
      std::string(kValid) + "hand: {type: pusher, shape: {type: circle, radius: 0.005}}\n", "s.yaml");
  ASSERT_TRUE(pusher.scene) << pusher.diagnostics.format();
  EXPECT_FALSE(pusher.scene->hand.isGripper());
  EXPECT_THAT(messages(std::string(kValid) + "hand: robotiq\n"),
              ElementsAre("s.yaml:10:7: error: hand: unknown hand preset 'robotiq' (known: pr2)"));
}

TEST(SceneLoader, MissingFileIsADiagnostic) {
  const auto result = loadSceneFile("/nonexistent/scene.yaml");
  EXPECT_FALSE(result.scene.has_value());
  ASSERT_EQ(result.diagnostics.items().size(), 1u);
  EXPECT_EQ(result.diagnostics.items()[0].format(), "/nonexistent/scene.yaml: error: no such file");
}

TEST(SceneLoader, NeverCrashesOnGarbage) {
  // Random byte strings and mutations of a valid file: loading must only ever give diagnostics.
  std::mt19937_64 rng(11);
  const std::string base = kValid;
  const std::string alphabet = "[]{}:,- \n\t\"'#&*!|>%@`0123456789.eE+-abcxyz";
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text = base;
    const int edits = 1 + static_cast<int>(rng() % 6);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % text.size();
      text[at] = alphabet[rng() % alphabet.size()];
    }
    const auto result = loadSceneString(text, "fuzz.yaml");
    EXPECT_EQ(result.scene.has_value(), !result.diagnostics.hasErrors());
  }
}

TEST(SceneWriter, RoundTripsShapesPosesAndEverySection) {
  Scene scene;
  scene.name = "round trip";
  scene.support.friction = 0.37;
  GripperGeometry g;
  g.opening = 0.081;
  scene.hand = Hand("custom", g);
  scene.physics.handObjectFriction = 0.45;
  scene.physics.pressure = {PressureDistribution::kUniform};
  scene.objects.push_back({"box", Box(Vec2(0.0612, 0.0934)), Pose2(0.2, 0.25, 0.1234567), true,
                           PoseUncertainty{0.01, 0.02, 0.1}, 0.5});
  scene.objects.push_back({"disc", Circle(0.0333), Pose2(-0.3, 0.1, -2.5), false, {}, {}});
  scene.objects.push_back(
      {"kite", ConvexPolygon({{0.03, 0}, {0, 0.02}, {-0.01, 0}, {0, -0.02}}),
       Pose2(0.5, -0.4, 3.0), false, {}, {}});
  scene.obstacles.push_back({"wall", Box(Vec2(0.02, 0.5)), Pose2(1.0, 0.0, 0.0)});
  scene.planner.approachDeg = {-30, 30, 7.5};
  scene.planner.lateralOffset = {-0.02, 0.02, 0.005};
  scene.planner.uncertaintySamples = 7;
  scene.planner.seed = 123456789012345ull;

  const std::string yaml = sceneToYaml(scene);
  const auto loaded = loadSceneString(yaml, "round_trip.yaml");
  ASSERT_TRUE(loaded.scene.has_value()) << loaded.diagnostics.format() << "\n" << yaml;
  const Scene& back = *loaded.scene;
  EXPECT_EQ(back.name, scene.name);
  EXPECT_EQ(back.support.friction, scene.support.friction);
  EXPECT_EQ(back.hand.gripper()->opening, 0.081);
  EXPECT_EQ(back.physics.handObjectFriction, 0.45);
  EXPECT_EQ(back.physics.pressure, scene.physics.pressure);
  ASSERT_EQ(back.objects.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.objects[i].name, scene.objects[i].name);
    EXPECT_EQ(back.objects[i].X_WO.x(), scene.objects[i].X_WO.x());
    EXPECT_EQ(back.objects[i].X_WO.y(), scene.objects[i].X_WO.y());
    EXPECT_NEAR(back.objects[i].X_WO.yaw(), scene.objects[i].X_WO.yaw(), 1e-15);
    EXPECT_EQ(back.objects[i].shape.type(), scene.objects[i].shape.type());
    EXPECT_EQ(back.objects[i].shape.vertices(), scene.objects[i].shape.vertices());
    EXPECT_EQ(back.objects[i].shape.area(), scene.objects[i].shape.area());
  }
  EXPECT_TRUE(back.objects[0].target);
  EXPECT_NEAR(back.objects[0].uncertainty->sigmaYaw, 0.1, 1e-15);
  EXPECT_EQ(back.objects[0].friction, 0.5);
  EXPECT_EQ(back.obstacles[0].name, "wall");
  EXPECT_EQ(back.planner.approachDeg.step, 7.5);
  EXPECT_EQ(back.planner.uncertaintySamples, 7);
  EXPECT_EQ(back.planner.seed, 123456789012345ull);
  // Writing the loaded scene again gives the same text.
  EXPECT_EQ(sceneToYaml(back), yaml);
}

}  // namespace
}  // namespace clutterplan

namespace clutterplan {
namespace {

// The hardening issue's inputs: each gets a located error naming the limit, none reaches FCL,
// the engine or the push-table builder.
TEST(SceneLimits, SizesPosesAndCountsOutsideTheDocumentedLimitsAreRefused) {
  EXPECT_THAT(
      messages(R"(objects:
  - {name: a, shape: {type: box, size: [1e300, 1e300]}, pose: [0, 0, 0], target: true}
  - {name: b, shape: {type: box, size: [1e-300, 5e-324]}, pose: [1, 0, 0]}
  - {name: c, shape: {type: polygon, points: [[0, 0], [360, 0], [0, 0.05]]}, pose: [2, 0, 0]}
  - {name: d, shape: {type: circle, radius: 0.03}, pose: [1e9, 0, 1e300]}
obstacles:
  - {name: wall, shape: {type: box, size: [1e9, 0.02]}, pose: [0, 1, 0]}
hand: {type: pusher, shape: {type: circle, radius: 100}}
)"),
      ElementsAre("s.yaml:2:41: error: objects[0].shape.size[0]: must be from 0.001 to 1, "
                  "got 1e300 (scene lengths are in metres)",
                  "s.yaml:2:48: error: objects[0].shape.size[1]: must be from 0.001 to 1, "
                  "got 1e300 (scene lengths are in metres)",
                  "s.yaml:3:41: error: objects[1].shape.size[0]: must be from 0.001 to 1, "
                  "got 1e-300 (scene lengths are in metres)",
                  "s.yaml:3:49: error: objects[1].shape.size[1]: must be from 0.001 to 1, "
                  "got 5e-324 (scene lengths are in metres)",
                  "s.yaml:4:56: error: objects[2].shape.points[1][0]: must be from -1 to 1, "
                  "got 360 (scene lengths are in metres: 360 mm is 0.36)",
                  "s.yaml:5:59: error: objects[3].pose[0]: must be from -10 to 10, got 1e9 "
                  "(scene lengths are in metres)",
                  "s.yaml:5:67: error: objects[3].pose[2]: must be from -3600 to 3600, got "
                  "1e300 (degrees)",
                  "s.yaml:7:44: error: obstacles[0].shape.size[0]: must be from 0.001 to "
                  "5, got 1e9 (scene lengths are in metres)",
                  "s.yaml:8:52: error: hand.shape.radius: must be from 0.0005 to 0.5, got "
                  "100 (scene lengths are in metres: 100 mm is 0.1)"));
}

TEST(SceneLimits, ASceneWrittenInMillimetresIsToldItsUnits) {
  const auto out = messages(R"(objects:
  - {name: a, shape: {type: box, size: [60, 80]}, pose: [300, 250, 0], target: true}
)");
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0],
            "s.yaml:2:41: error: objects[0].shape.size[0]: must be from 0.001 to 1, got 60 "
            "(scene lengths are in metres: 60 mm is 0.06, 60 cm is 0.6)");
  EXPECT_EQ(out[2],
            "s.yaml:2:58: error: objects[0].pose[0]: must be from -10 to 10, got 300 "
            "(scene lengths are in metres: 300 mm is 0.3, 300 cm is 3)");
  // Only a length far out of range is guessed at: 0.1 m of uncertainty is too much, not a unit.
  EXPECT_THAT(messages(R"(objects:
  - {name: a, shape: {type: circle, radius: 0.03}, pose: [0, 0, 0], target: true, uncertainty: [0.1, 0, 0]}
)"),
              ElementsAre(::testing::EndsWith("got 0.1 (scene lengths are in metres)")));
}

TEST(SceneLimits, AYawThatLooksLikeRadiansIsWarnedAboutWithItsAngleInDegrees) {
  const auto out = messages(R"(objects:
  - {name: a, shape: {type: circle, radius: 0.03}, pose: [0, 0, 1.57], target: true}
  - {name: b, shape: {type: circle, radius: 0.03}, pose: [0.1, 0, -0.785]}
  - {name: c, shape: {type: circle, radius: 0.03}, pose: [0.2, 0, 3.14159]}
  - {name: d, shape: {type: circle, radius: 0.03}, pose: [0.3, 0, 1.5]}
  - {name: e, shape: {type: circle, radius: 0.03}, pose: [0.4, 0, 3]}
  - {name: f, shape: {type: circle, radius: 0.03}, pose: [0.5, 0, 1.5707963267948966]}
obstacles:
  - {name: wall, shape: {type: box, size: [0.5, 0.02]}, pose: [0, 0.3, 6.28]}
)");
  // 1.5, 3 (degrees as written) and a full-precision value (a generated scene) are not warned.
  EXPECT_THAT(out, ElementsAre("s.yaml:2:65: warning: objects[0].pose[2]: yaw 1.57 looks like "
                               "radians (π/2); poses take the yaw in degrees: write 90 for that "
                               "angle",
                               "s.yaml:3:67: warning: objects[1].pose[2]: yaw -0.785 looks like "
                               "radians (-π/4); poses take the yaw in degrees: write -45 for that "
                               "angle",
                               "s.yaml:4:67: warning: objects[2].pose[2]: yaw 3.14159 looks like "
                               "radians (π); poses take the yaw in degrees: write 180 for that "
                               "angle",
                               "s.yaml:9:72: warning: obstacles[0].pose[2]: yaw 6.28 looks like "
                               "radians (2π); poses take the yaw in degrees: write 360 for that "
                               "angle"));
}

TEST(SceneLimits, CountsSamplesAndTheCandidateGridAreBounded) {
  std::string many = "objects:\n";
  for (int i = 0; i < 201; ++i) {
    many += fmt::format(
        "  - {{name: o{}, shape: {{type: circle, radius: 0.01}}, pose: [{}, 0, 0]{}}}\n", i,
        0.03 * i - 5.0, i == 0 ? ", target: true" : "");
  }
  EXPECT_THAT(messages(many), ElementsAre("s.yaml:2:3: error: objects: a scene may have at most "
                                          "200 objects, got 201"));
  EXPECT_THAT(messages(std::string(kValid) + R"(planner:
  uncertainty_samples: 101
)"),
              ElementsAre(::testing::HasSubstr("planner.uncertainty_samples: ")));
  EXPECT_THAT(messages(std::string(kValid) + R"(planner:
  approach_deg: {from: 0, to: 359.9, step: 0.01}
  lateral_offset: {from: -0.06, to: 0.06, step: 0.001}
)"),
              ElementsAre("s.yaml:11:3: error: planner: approach_deg × lateral_offset make 4354911 "
                          "candidates, more than the 100000 a plan may search; use larger steps"));
  EXPECT_THAT(
      messages(R"(objects:
  - {name: a, shape: {type: circle, radius: 0.03}, pose: [0, 0, 0], target: true, uncertainty: [0.1, 0, 45], friction: 50}
)"),
      ElementsAre("s.yaml:2:97: error: objects[0].uncertainty[0]: must be from 0 to 0.05, "
                  "got 0.1 (scene lengths are in metres)",
                  "s.yaml:2:105: error: objects[0].uncertainty[2]: must be from 0 to 30, got "
                  "45 (degrees)",
                  "s.yaml:2:120: error: objects[0].friction: must be from 0 to 5, got 50"));
}

}  // namespace
}  // namespace clutterplan

namespace clutterplan {
namespace {

TEST(SceneText, NamesMustBeUtf8WithoutControlCharactersAndErrorsStayOnOneLine) {
  const auto out = messages(
      "objects:\n  - {name: \"\xff\xfe\", shape: {type: circle, radius: 0.03}, "
      "pose: [0, 0, 0], target: true}\n"
      "  - {name: \"a\\rb\", shape: {type: circle, radius: 0.03}, "
      "pose: [1, 0, 0]}\n");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0],
            "s.yaml:2:12: error: objects[0].name: expected UTF-8 text without control "
            "characters: byte 0 is not valid UTF-8");
  EXPECT_EQ(out[1],
            "s.yaml:3:12: error: objects[1].name: expected UTF-8 text without control "
            "characters: a control character (U+000D) at byte 1");
  // A value quoted back in a message is escaped.
  const auto echoed = messages("name: t\nobjects: \"a\\rb\"\n");
  ASSERT_EQ(echoed.size(), 1u);
  EXPECT_EQ(echoed[0].find('\r'), std::string::npos) << echoed[0];
  EXPECT_NE(echoed[0].find("a\\rb"), std::string::npos) << echoed[0];
}

TEST(SceneText, FilesWithoutADocumentGetAPosition) {
  for (const char* text : {"", "   \n\n", "# only a comment\n"}) {
    const auto out = messages(text);
    ASSERT_EQ(out.size(), 1u) << '"' << text << '"';
    EXPECT_EQ(out[0],
              "s.yaml:1:1: error: the file holds no YAML document (it is empty, or only "
              "whitespace and comments): expected a mapping of scene keys (name, objects, "
              "...)");
  }
}

}  // namespace
}  // namespace clutterplan
