// The push cache's key must change whenever the engine or the rules that fill a table change
// (docs/pushdb.md, "Key"): tables on users' disks are found by that key. The key holds
// kPushEngineVersion and a few probe pushes; this test holds the rest to account. It builds
// small tables of a box and a disc under both pressure distributions, reads every row back at
// several travels (poses, outcomes, graspable travels, doubts) and compares a digest of those
// numbers with the one recorded for the current kPushEngineVersion. If the engine or the table
// builder changes what a table holds, the digest changes: bump kPushEngineVersion and record the
// new digest below, so that stale tables are rebuilt instead of trusted.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "clutterplan/pushdb/push_table.hpp"

namespace clutterplan {
namespace {

// kPushEngineVersion, and the digest of this test's tables that it gives.
constexpr std::uint32_t kRecordedEngineVersion = 4;
constexpr std::uint64_t kRecordedDigest = 0xa61759875af345b0;

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// Numbers at 1 µm / 1 µrad: far above floating-point noise, far below any change that matters.
std::string micro(double v) { return fmt::format("{:.0f} ", std::round(v * 1e6)); }

std::string tableDigestText(const Shape& object, PressureDistribution pressure) {
  PushTableInputs in;
  in.object = object;
  in.pressure = pressure;
  in.grid.yStep = 0.02;
  in.grid.yawStep = kPi / 3.0;
  in.grid.distance = 0.12;
  in.grid.sampleSpacing = 0.01;
  const auto table = PushTable::build(in, {2, {}, {}});
  std::string text;
  for (double y = -0.1; y <= 0.1 + 1e-12; y += in.grid.yStep) {
    for (int k = 0; k < in.grid.yawCount(); ++k) {
      const double yaw = wrapAngle(k * in.grid.effectiveYawStep());
      const auto contact = table->contactX(y, yaw);
      if (!contact) {
        text += "none ";
        continue;
      }
      text += micro(*contact);
      // On the grid pose (the row itself) and between rows (the lookup's rules).
      for (const Pose2& X_HO :
           {Pose2(*contact, y, yaw), Pose2(*contact + 0.004, y + 0.007, yaw + 0.3)}) {
        for (double d : {0.03, 0.07, 0.12}) {
          const PushPrediction p = table->predict(X_HO, d);
          text += fmt::format("{} {} ", static_cast<int>(p.outcome), static_cast<int>(p.doubt));
          text += micro(p.X_H0O.x()) + micro(p.X_H0O.y()) + micro(p.X_H0O.yaw());
          text += micro(p.graspableTravel.value_or(-1.0));
        }
      }
    }
  }
  return text;
}

TEST(EngineFingerprint, TablesHoldWhatTheRecordedEngineVersionGave) {
  std::string text;
  for (const Shape& object : {Shape(Box(Vec2(0.06, 0.088))), Shape(Circle(0.033))}) {
    for (auto pressure : {PressureDistribution::kCenter, PressureDistribution::kPeriphery}) {
      text += tableDigestText(object, pressure);
    }
  }
  const std::uint64_t digest = fnv1a(text);
  RecordProperty("digest", fmt::format("{:#018x}", digest));
  ASSERT_EQ(kPushEngineVersion, kRecordedEngineVersion)
      << "kPushEngineVersion changed: record the digest this version gives, "
      << fmt::format("{:#018x}", digest) << ", and the version in engine_fingerprint_test.cpp";
  EXPECT_EQ(digest, kRecordedDigest)
      << "what a push table holds changed (digest " << fmt::format("{:#018x}", digest)
      << "), but kPushEngineVersion did not: bump it in push_table.hpp (so that cached tables are "
         "rebuilt) and record the new version and digest in engine_fingerprint_test.cpp";
}

}  // namespace
}  // namespace clutterplan
