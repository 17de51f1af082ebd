// The Box2D checker as the app sees it: a plugin of kind "checker" with declared parameters.
#include <gtest/gtest.h>

#include "clutterplan/planning/plugin.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

std::filesystem::path box2dPlugin() {
  return testing::binaryDir() / "lib" / "clutterplan" / "plugins" / "clutterplan_box2d.so";
}

TEST(CheckerPlugin, LoadsAsACheckerWithDeclaredParameters) {
  PluginRegistry registry;
  ASSERT_TRUE(registry.loadLibrary(box2dPlugin())) << registry.problems().at(0).message;
  const PluginDescriptor* descriptor = registry.find(kCheckerKind, "box2d");
  ASSERT_NE(descriptor, nullptr);
  EXPECT_EQ(registry.find(kPrimitiveKind, "box2d"), nullptr);
  std::vector<std::string> names;
  for (const auto& p : descriptor->parameters) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"rate_hz", "hand_speed", "closing_speed",
                                             "velocity_iterations", "position_iterations",
                                             "settle_time"}));
  ParameterSet parameters(descriptor->parameters);
  EXPECT_TRUE(parameters.set("rate_hz", 100.0).has_value()) << "240–960 Hz only";
  EXPECT_TRUE(parameters.set("hand_speed", 0.05).has_value()) << "at most 2 cm/s";
  EXPECT_FALSE(parameters.set("rate_hz", 960.0).has_value());
}

TEST(CheckerPlugin, CreatedCheckerReplaysAPush) {
  PluginRegistry registry;
  ASSERT_TRUE(registry.loadLibrary(box2dPlugin()));
  const auto checker = registry.createChecker("box2d");
  ASSERT_NE(checker, nullptr);
  EXPECT_EQ(checker->name(), "box2d");
  Scene scene;
  scene.physics.pressure = {PressureDistribution::kUniform};
  scene.objects.push_back({"box", Box(Vec2(0.05, 0.05)), Pose2(0.10, 0.0, 0.0), true, std::nullopt, std::nullopt});
  ReplayRequest request;
  request.distance = 0.1;
  const ReplayResult result = checker->replay(scene, ParameterSet(checker->parameters()), request);
  ASSERT_EQ(result.trajectories_W.size(), 1u);
  EXPECT_NEAR(result.trajectories_W[0].back().X_H0O.x(), 0.125, 5e-4);  // against the palm
  EXPECT_EQ(result.handTouched, std::vector<std::string>{"box"});
  ASSERT_TRUE(result.targetGraspableAt.has_value());
  EXPECT_THROW(registry.createChecker("nonexistent"), PluginError);
  EXPECT_THROW(registry.createPrimitive("box2d"), PluginError);
}

}  // namespace
}  // namespace clutterplan
