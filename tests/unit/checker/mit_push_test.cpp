// Real pushes: the 13 recorded pushes of a 90 mm steel square by a point pusher from the MIT push
// dataset (../shared/data/mit-push; the test skips when it is absent) replayed with the
// quasi-static engine and with Box2D. Both use the ellipsoid with uniform pressure; the
// pusher–object friction is not in the data (docs/validation.md, "Real pushes").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "box2d_replay.hpp"
#include "clutterplan/mechanics/push_simulator.hpp"
#include "test_paths.hpp"

namespace clutterplan::box2d {
namespace {

constexpr double kTipRadius = 0.004745;  // the dataset's probe radius [m]
constexpr double kSquareSide = 0.09;
constexpr double kPusherFriction = 0.25;  // the flat middle of 0.15–0.3 (docs/validation.md)

struct Recording {
  std::string name;
  Vec2 tipStart, tipEnd;
  Pose2 objectStart, objectEnd;
};

std::optional<Recording> readRecording(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line) || line != "t,tip_x,tip_y,tip_yaw,obj_x,obj_y,obj_yaw") return std::nullopt;
  std::vector<std::array<double, 7>> rows;
  while (std::getline(in, line)) {
    std::array<double, 7> row{};
    std::stringstream fields(line);
    std::string field;
    for (double& value : row) {
      if (!std::getline(fields, field, ',')) return std::nullopt;
      value = std::stod(field);
    }
    rows.push_back(row);
  }
  if (rows.size() < 2) return std::nullopt;
  const auto& a = rows.front();
  const auto& b = rows.back();
  return Recording{file.stem().string(), Vec2(a[1], a[2]), Vec2(b[1], b[2]), Pose2(a[4], a[5], a[6]),
                   Pose2(b[4], b[5], b[6])};
}

std::vector<Recording> recordings() {
  std::vector<Recording> out;
  const auto shared = testing::sharedDir();
  if (!shared) return out;
  const auto dir = *shared / "data" / "mit-push";
  if (!std::filesystem::is_directory(dir)) return out;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("rect1_v") && name.ends_with(".csv")) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    if (auto r = readRecording(file)) out.push_back(*r);
  }
  return out;
}

struct Errors {
  double position;  // [m]
  double yawDeg;
};

Errors errorOf(const Pose2& predicted, const Pose2& measured) {
  return {(predicted.translation() - measured.translation()).norm(),
          std::abs(radToDeg(wrapAngle(predicted.yaw() - measured.yaw())))};
}

TEST(MitPush, RecordedPushesAgreeWithBothEngines) {
  const auto pushes = recordings();
  if (pushes.empty()) GTEST_SKIP() << "../shared/data/mit-push is not available";
  ASSERT_EQ(pushes.size(), 13u);
  const Hand tip("probe", PusherGeometry{Circle(kTipRadius)});
  const Shape square = Box(Vec2(kSquareSide, kSquareSide));
  std::vector<double> qsPosition, qsYaw, b2Position, b2Yaw, engineGap;
  for (const auto& push : pushes) {
    const Vec2 travel = push.tipEnd - push.tipStart;
    const Pose2 X_WH0(push.tipStart, std::atan2(travel.y(), travel.x()));
    const Pose2 X_H0O = X_WH0.inverse() * push.objectStart;
    PushOptions options;
    options.distance = travel.norm();
    const PushResult qs = simulatePush(tip, square, PressureDistribution::kUniform, kPusherFriction, X_H0O, options);
    const Pose2 qsFinal = X_WH0 * qs.finalPose();

    Scene scene;
    scene.hand = tip;
    scene.physics.handObjectFriction = kPusherFriction;
    scene.physics.pressure = {PressureDistribution::kUniform};
    scene.objects.push_back({"rect1", square, push.objectStart, true, std::nullopt, std::nullopt});
    ReplayRequest request;
    request.X_WH0 = X_WH0;
    request.distance = travel.norm();
    request.pressure = PressureDistribution::kUniform;
    const Pose2 b2Final = replayInBox2d(scene, request).trajectories_W.at(0).back().X_H0O;

    const Errors q = errorOf(qsFinal, push.objectEnd);
    const Errors b = errorOf(b2Final, push.objectEnd);
    const Errors gap = errorOf(qsFinal, b2Final);
    std::printf("%-28s measured turn %6.1f deg | quasi-static %5.1f mm %5.1f deg | box2d %5.1f mm %5.1f deg | engines %4.2f mm %4.2f deg\n",
                push.name.c_str(), radToDeg(wrapAngle(push.objectEnd.yaw() - push.objectStart.yaw())),
                q.position * 1e3, q.yawDeg, b.position * 1e3, b.yawDeg, gap.position * 1e3, gap.yawDeg);
    qsPosition.push_back(q.position);
    qsYaw.push_back(q.yawDeg);
    b2Position.push_back(b.position);
    b2Yaw.push_back(b.yawDeg);
    engineGap.push_back(gap.position);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("median: quasi-static %.1f mm %.1f deg, box2d %.1f mm %.1f deg\n", median(qsPosition) * 1e3,
              median(qsYaw), median(b2Position) * 1e3, median(b2Yaw));
  // Real motion: a few millimetres and degrees (PHYSICS.md); the model tends to under-rotate.
  EXPECT_LT(median(qsPosition), 5e-3);
  EXPECT_LT(median(qsYaw), 3.0);
  EXPECT_LT(median(b2Position), 5e-3);
  EXPECT_LT(median(b2Yaw), 3.0);
  EXPECT_LT(*std::max_element(qsPosition.begin(), qsPosition.end()), 0.01);
  EXPECT_LT(*std::max_element(qsYaw.begin(), qsYaw.end()), 12.0);
  // The two engines, one model: far closer to each other than to the robot.
  EXPECT_LT(*std::max_element(engineGap.begin(), engineGap.end()), 5e-4);
}

}  // namespace
}  // namespace clutterplan::box2d
